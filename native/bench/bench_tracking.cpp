// Where a tracking step's time goes: 10 contours x 50 points on two real 1920x1080 frames (DAVIS
// horsejump-high upscaled, contours = the horse's outline scaled 0.6..1 about its centre, as in
// tools/bench/bench_tracking_speed.py). Stages of the shared per-frame work and of the per-contour steps,
// then whole steps for the 10 contours tracked together and each alone. Baseline in the same run: converting
// the frame to grey (the cheapest thing a tracker must do per frame). One thread.

#include <benchmark/benchmark.h>

#include <filesystem>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/video/tracking.hpp>

#include "cmocap/contours/contour.hpp"
#include "cmocap/tracking/corners.hpp"
#include "cmocap/tracking/frame_tracker.hpp"
#include "cmocap/tracking/motion.hpp"
#include "cmocap/tracking/regions.hpp"
#include "cmocap/tracking/shared_frame.hpp"
#include "cmocap/tracking/snake.hpp"

namespace {

namespace fs = std::filesystem;
using namespace cmocap;

struct Scene {
  std::vector<cv::Mat> frames;
  std::vector<Points> contours;
};

const Scene& scene() {
  static const Scene s = [] {
    Scene out;
    fs::path seq;
    for (fs::path d = CMOCAP_SOURCE_DIR; !d.empty() && d != d.root_path(); d = d.parent_path())
      if (fs::is_directory(d / "shared" / "data" / "davis" / "horsejump-high")) {
        seq = d / "shared" / "data" / "davis" / "horsejump-high";
        break;
      }
    if (seq.empty()) throw std::runtime_error("bench_tracking needs ../shared/data/davis/horsejump-high");
    const cv::Size size(1920, 1080);
    for (const char* name : {"00000.jpg", "00001.jpg", "00002.jpg"}) {
      cv::Mat f;
      cv::resize(cv::imread((seq / "frames" / name).string()), f, size, 0, 0, cv::INTER_CUBIC);
      out.frames.push_back(f);
    }
    cv::Mat mask;
    cv::resize(cv::imread((seq / "masks" / "00000.png").string(), cv::IMREAD_GRAYSCALE) > 0, mask, size, 0, 0, cv::INTER_NEAREST);
    std::vector<std::vector<cv::Point>> blobs;
    cv::findContours(mask, blobs, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
    const auto& outline = *std::max_element(blobs.begin(), blobs.end(), [](const auto& a, const auto& b) {
      return cv::contourArea(a) < cv::contourArea(b);
    });
    Points poly;
    for (const auto& p : outline) poly.emplace_back(p.x, p.y);
    const Points base = resample_by_arc_length(poly, true, 50);
    glm::dvec2 centre(0.0);
    for (const auto& p : base) centre += p / static_cast<double>(base.size());
    for (int k = 0; k < 10; ++k) {
      Points c;
      for (const auto& p : base) c.push_back(centre + (p - centre) * (0.6 + 0.4 * k / 9.0));
      out.contours.push_back(c);
    }
    return out;
  }();
  return s;
}

void BM_GreyConversion(benchmark::State& state) {
  cv::Mat grey;
  for (auto _ : state) cv::cvtColor(scene().frames[0], grey, cv::COLOR_BGR2GRAY);
}

void BM_PyramidRebuiltInPlace(benchmark::State& state) {
  cv::Mat grey;
  cv::cvtColor(scene().frames[0], grey, cv::COLOR_BGR2GRAY);
  std::vector<cv::Mat> pyramid;
  for (auto _ : state) cv::buildOpticalFlowPyramid(grey, pyramid, cv::Size(21, 21), 3);
}

// Old way: cv::goodFeaturesToTrack on each contour's box; new: the frame's tiled map, shared.
void BM_CornersPerContourGoodFeatures(benchmark::State& state) {
  cv::Mat grey;
  cv::cvtColor(scene().frames[0], grey, cv::COLOR_BGR2GRAY);
  for (auto _ : state)
    for (const Points& c : scene().contours) {
      const cv::Rect roi = contour_box(c, 17.0, grey.size());
      cv::Mat mask = contour_region_mask(c, true, 0.0, roi);
      std::vector<cv::Point2f> corners;
      cv::goodFeaturesToTrack(grey(roi), corners, 400, 0.005, 4.0, mask, 5);
      benchmark::DoNotOptimize(corners.data());
    }
}

void BM_CornersSharedTiledMap(benchmark::State& state) {
  InMemoryFrames frames(std::vector<cv::Mat>{scene().frames[0]});
  for (auto _ : state) {
    SharedFrame f;
    f.load(frames, 0);
    for (const Points& c : scene().contours) {
      const cv::Rect roi = contour_box(c, 17.0, f.grey().size());
      cv::Mat mask = contour_region_mask(c, true, 0.0, roi);
      benchmark::DoNotOptimize(select_corners(f.corner_map(5), roi, mask, 400, 0.005, 4.0).data());
    }
  }
}

// Motion prediction of the 10 contours (corners, LK forward and back with the shared flow cache, fits).
void BM_MotionPrediction10(benchmark::State& state) {
  InMemoryFrames frames({scene().frames[0], scene().frames[1]});
  const TrackSettings s;
  for (auto _ : state) {
    SharedFrames shared(frames);
    SharedFrame& a = shared.get(0);
    SharedFrame& b = shared.get(1, 0);
    for (const Points& c : scene().contours) benchmark::DoNotOptimize(predict_motion(a, b, c, true, s).points.data());
  }
}

// The same with every corner's LK already in the frames' cache: corners and fits only.
void BM_MotionPrediction10WithoutLk(benchmark::State& state) {
  InMemoryFrames frames({scene().frames[0], scene().frames[1]});
  const TrackSettings s;
  SharedFrames shared(frames);
  SharedFrame& a = shared.get(0);
  SharedFrame& b = shared.get(1, 0);
  for (const Points& c : scene().contours) predict_motion(a, b, c, true, s);
  for (auto _ : state)
    for (const Points& c : scene().contours) benchmark::DoNotOptimize(predict_motion(a, b, c, true, s).points.data());
}

void BM_Snake10(benchmark::State& state) {
  InMemoryFrames frames(std::vector<cv::Mat>{scene().frames[1]});
  const SnakeSettings s;
  const SnakeSystem system(50, true, s);
  for (auto _ : state) {
    SharedFrame f;
    f.load(frames, 0);
    const TiledMap& edges = f.edge_map(s.edge_sigma, s.edge_contrast);
    for (const Points& c : scene().contours) benchmark::DoNotOptimize(relax_snake(c, true, edges, s, system).data());
  }
}

// Whole steps (frames 0 -> 1 -> 2, per step): the 10 contours together, and each alone.
void BM_Track10(benchmark::State& state) {
  InMemoryFrames frames(scene().frames);
  TrackSettings s;
  s.segment = state.range(0) != 0;
  std::vector<ContourTrack> jobs;
  for (const Points& c : scene().contours) jobs.push_back({0, 2, c, {}, true, s});
  for (auto _ : state) {
    if (state.range(1) != 0) {
      benchmark::DoNotOptimize(track_contours(frames, jobs).data());
    } else {
      for (const auto& j : jobs) benchmark::DoNotOptimize(track_range(frames, 0, 2, j.points, {}, true, s).data());
    }
  }
  state.counters["ms_per_frame"] = benchmark::Counter(2.0 * static_cast<double>(state.iterations()),
                                                      benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

}  // namespace

BENCHMARK(BM_GreyConversion)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PyramidRebuiltInPlace)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CornersPerContourGoodFeatures)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CornersSharedTiledMap)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MotionPrediction10)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MotionPrediction10WithoutLk)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Snake10)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Track10)->ArgNames({"segment", "together"})->Args({0, 1})->Args({0, 0})->Args({1, 1})->Unit(benchmark::kMillisecond);

int main(int argc, char** argv) {
  cv::setNumThreads(1);  // the per-stage figures are for one core
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
