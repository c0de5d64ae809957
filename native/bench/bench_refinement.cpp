// Refining one closed contour per frame onto the object boundary: the boundary search along normals (the
// default) against GrabCut (settings.graph_cut, the baseline, in the same run), per contour-frame at 854x480
// and 1920x1080, for 50 and 200 points. Real footage: DAVIS horsejump-high frame 1 with the contour from the
// frame-0 mask (so that the refinement has a real correction to make) when ../shared is present, else a
// synthetic textured disc.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>

#include "cmocap/tracking/region_growth.hpp"
#include "cmocap/tracking/segment.hpp"

namespace {

using namespace cmocap;

struct Scene {
  cv::Mat key, frame;  // BGR: where the contour is known, where it is refined
  Points outline;      // object outline in `key`
};

std::filesystem::path davis() {
  for (std::filesystem::path d = CMOCAP_SOURCE_DIR; d.has_relative_path(); d = d.parent_path())
    if (std::filesystem::is_directory(d / "shared" / "data" / "davis" / "horsejump-high"))
      return d / "shared" / "data" / "davis" / "horsejump-high";
  return {};
}

Scene make_scene(cv::Size size) {
  Scene s;
  const std::filesystem::path seq = davis();
  cv::Mat mask;
  if (!seq.empty()) {
    s.key = cv::imread((seq / "frames" / "00000.jpg").string());
    s.frame = cv::imread((seq / "frames" / "00001.jpg").string());
    mask = cv::imread((seq / "masks" / "00000.png").string(), cv::IMREAD_GRAYSCALE) > 0;
  } else {
    cv::Mat noise(480, 854, CV_8UC3);
    cv::randu(noise, 0, 255);
    cv::GaussianBlur(noise, s.key, cv::Size(), 3.0);
    mask = cv::Mat::zeros(s.key.size(), CV_8U);
    cv::circle(mask, {427, 240}, 150, 255, cv::FILLED);
    s.key.setTo(cv::Scalar(40, 70, 190), mask);
    s.frame = s.key.clone();
  }
  const double scale = static_cast<double>(size.width) / s.key.cols;
  cv::resize(s.key, s.key, size, 0, 0, cv::INTER_CUBIC);
  cv::resize(s.frame, s.frame, size, 0, 0, cv::INTER_CUBIC);
  std::vector<std::vector<cv::Point>> c;
  cv::findContours(mask, c, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  const auto& best = *std::max_element(c.begin(), c.end(), [](const auto& a, const auto& b) {
    return cv::contourArea(a) < cv::contourArea(b);
  });
  for (const auto& p : best) s.outline.emplace_back(p.x * scale, p.y * scale);
  return s;
}

void refine(benchmark::State& state, bool graph_cut) {
  const cv::Size size = state.range(0) == 1080 ? cv::Size(1920, 1080) : cv::Size(854, 480);
  const Scene scene = make_scene(size);
  const Points points = resample_by_arc_length(scene.outline, true, static_cast<int>(state.range(1)));
  TrackSettings s;
  s.graph_cut = graph_cut;
  const AppearanceModel model = learn_appearance(scene.key, points, s);
  for (auto _ : state) benchmark::DoNotOptimize(refine_by_segmentation(scene.frame, points, model, s));
}

void BM_BoundarySearch(benchmark::State& state) { refine(state, false); }
void BM_GrabCut(benchmark::State& state) { refine(state, true); }

// The region growth that follows the boundary search in each frame (settings.grow_every_frame), on its result.
void BM_RegionGrowth(benchmark::State& state) {
  const cv::Size size = state.range(0) == 1080 ? cv::Size(1920, 1080) : cv::Size(854, 480);
  const Scene scene = make_scene(size);
  const Points points = resample_by_arc_length(scene.outline, true, static_cast<int>(state.range(1)));
  const TrackSettings s;
  const AppearanceModel model = learn_appearance(scene.key, points, s);
  const Points searched = refine_by_segmentation(scene.frame, points, model, s).points;
  for (auto _ : state) benchmark::DoNotOptimize(grow_region(scene.frame, searched, model.colours, s));
}

}  // namespace

BENCHMARK(BM_BoundarySearch)->ArgsProduct({{480, 1080}, {50, 200}})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_GrabCut)->ArgsProduct({{480, 1080}, {50, 200}})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RegionGrowth)->ArgsProduct({{480, 1080}, {50, 200}})->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
