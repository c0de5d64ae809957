// The kinematic solve on the 83-segment horse (rigs/horse.json): one frame solved by the paper's pull and by
// least squares, for 20 contours of 30 points (the issue's goal: pull >= 1000 frames/s, least squares >= 100
// on one core), and how the cost grows with points per contour and with the number of contours (segments).
// Baseline in the same run: one forward-kinematics evaluation of the rig.

#include <benchmark/benchmark.h>

#include <random>
#include <string>

#include "cmocap/rig/kinematics.hpp"
#include "cmocap/rig/limits.hpp"
#include "cmocap/rig/rig_io.hpp"
#include "cmocap/solve/least_squares.hpp"
#include "cmocap/solve/placement.hpp"
#include "cmocap/solve/pull.hpp"
#include "cmocap/solve/rotations.hpp"

namespace {

using namespace cmocap;
using namespace cmocap::solve;

const RigModel& horse() {
  static const RigModel rig = load_rig(std::string(CMOCAP_SOURCE_DIR) + "/rigs/horse.json");
  return rig;
}

const char* kContourSegments[] = {"sacrum", "T12", "C5", "C2", "skull", "jaw", "Cd4", "humerus.L", "radius.L",
                                  "metacarpus.L", "humerus.R", "radius.R", "metacarpus.R", "femur.L", "tibia.L",
                                  "metatarsus.L", "femur.R", "tibia.R", "metatarsus.R", "scapula.L",
                                  // 20 more, for the 40-contour case.
                                  "scapula.R", "pelvis.L", "pelvis.R", "C3", "C4", "C6", "T5", "T15", "L3", "Cd2", "Cd6",
                                  "Cd8", "ear.L", "ear.R", "carpus.L", "carpus.R", "tarsus.L", "tarsus.R",
                                  "fore_proximal_phalanx.L", "hind_proximal_phalanx.R"};

// A side view of the horse (camera on +X looking along -X, world +Z up).
Camera side_camera() {
  CameraIntrinsics c;
  c.projection = Projection::Orthographic;
  c.ortho_scale = 4.0;
  c.resolution_x = 1280;
  c.resolution_y = 720;
  glm::dmat4 m(0.0);
  m[0] = glm::dvec4(0, 1, 0, 0);
  m[1] = glm::dvec4(0, 0, 1, 0);
  m[2] = glm::dvec4(1, 0, 0, 0);
  m[3] = glm::dvec4(9, -0.5, 1.2, 1);
  return Camera(c, {m});
}

struct Scene {
  Camera camera = side_camera();
  std::vector<ContourSetup> contours;
  FrameContours points;
  Pose start;
};

// `count` contours of `per_contour` points on the listed segments; the truth is the rest pose with each of
// those segments turned by about 5 degrees, the start (and prior) the rest pose. Anchors are material points,
// or (`outline`) outline anchors at the same heights on alternate sides for segments with a shape.
Scene make_scene(int count, int per_contour, bool outline = false, PullScope scope = PullScope::Own) {
  const RigModel& rig = horse();
  Scene scene;
  std::mt19937 rng(1);
  std::normal_distribution<double> n(0.0, 0.05);
  Pose truth = rest_pose(rig);
  for (int c = 1; c < count; ++c) {
    const size_t s = static_cast<size_t>(rig.segment_index(kContourSegments[c % 40]));
    truth.rotations[s] = project_to_limit(rig.segments[s].limit, quat_exp({n(rng), n(rng), n(rng)}));
  }
  truth.root_translation = {0.0, 0.05, 0.02};
  RigData data;
  forward_kinematics(rig, truth, data);
  const CameraView view = scene.camera.view(0);
  for (int c = 0; c < count; ++c) {
    const int s = rig.segment_index(kContourSegments[c % 40]);
    ContourSetup setup;
    setup.pull = c == 0 ? PullType::Translation : PullType::ImagePlane;
    setup.scope = scope;
    ContourAnchors anchors;
    anchors.rig = rig_signature(rig);
    std::vector<glm::dvec2> pts;
    const double len = rig.segments[static_cast<size_t>(s)].length;
    for (int i = 0; i < per_contour; ++i) {
      Anchor a{s, glm::dvec3((i % 2 ? 0.04 : -0.04), len * (i + 0.5) / per_contour, 0.02)};
      if (outline && !rig.segments[static_cast<size_t>(s)].shape.empty()) {
        a.kind = AnchorKind::Outline;
        a.along = a.local.y;
        a.side = i % 2 ? 1 : -1;
      }
      anchors.points.push_back(a);
      pts.push_back(view.project(place_anchor(rig, data, view, a).world));
    }
    setup.anchors.push_back(anchors);
    scene.contours.push_back(setup);
    scene.points.push_back(pts);
  }
  scene.start = rest_pose(rig);
  return scene;
}

void BM_ForwardKinematics(benchmark::State& state) {
  const Pose pose = rest_pose(horse());
  RigData data;
  for (auto _ : state) {
    forward_kinematics(horse(), pose, data);
    benchmark::DoNotOptimize(data.world.data());
  }
}
BENCHMARK(BM_ForwardKinematics);

void pull(benchmark::State& state, bool outline, PullScope scope = PullScope::Own) {
  const Scene scene = make_scene(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)), outline, scope);
  const SolveContext ctx(horse(), scene.camera, scene.contours);
  double rms = 0.0;
  for (auto _ : state) {
    Pose pose = scene.start;
    rms = pull_frame(ctx, 0, scene.points, pose, PullSettings{}).rms_px;
  }
  state.counters["frames/s"] = benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["rms_px"] = rms;
}
void BM_Pull(benchmark::State& state) { pull(state, false); }
BENCHMARK(BM_Pull)->Args({20, 30})->Args({20, 5})->Args({20, 15})->Args({20, 60})->Args({5, 30})->Args({10, 30})->Args({40, 30})
    ->Unit(benchmark::kMicrosecond);

void least_squares(benchmark::State& state, bool distribute, bool outline = false) {
  const Scene scene = make_scene(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)), outline);
  const SolveContext ctx(horse(), scene.camera, scene.contours);
  LeastSquaresSettings settings;
  settings.distribute_supersegments = distribute;
  double rms = 0.0;
  int iterations = 0;
  for (auto _ : state) {
    Pose pose = scene.start;
    const LeastSquaresReport r = least_squares_frame(ctx, 0, scene.points, scene.start, &scene.start, pose, settings);
    rms = r.rms_px;
    iterations = r.iterations;
  }
  state.counters["frames/s"] = benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["rms_px"] = rms;
  state.counters["lm_iterations"] = iterations;
}

void BM_LeastSquares(benchmark::State& state) { least_squares(state, true); }
BENCHMARK(BM_LeastSquares)->Args({20, 30})->Args({20, 5})->Args({20, 15})->Args({20, 60})->Args({5, 30})->Args({10, 30})
    ->Args({40, 30})->Unit(benchmark::kMicrosecond);

// Every joint its own parameters (no distribute blocks): 3 per active segment.
void BM_LeastSquaresPerJoint(benchmark::State& state) { least_squares(state, false); }
BENCHMARK(BM_LeastSquaresPerJoint)->Args({20, 30})->Unit(benchmark::kMicrosecond);

// Outline anchors (the default anchoring): each anchor's outline point is found again in every evaluation.
void BM_PullOutline(benchmark::State& state) { pull(state, true); }
BENCHMARK(BM_PullOutline)->Args({20, 30})->Args({20, 5})->Args({20, 60})->Args({40, 30})->Unit(benchmark::kMicrosecond);
// Outline anchors, every contour turning all segments from the root down to its own (the accuracy benchmark's
// pull setup).
void BM_PullOutlineDistal(benchmark::State& state) { pull(state, true, PullScope::Distal); }
BENCHMARK(BM_PullOutlineDistal)->Args({20, 30})->Args({20, 5})->Args({20, 60})->Args({40, 30})->Unit(benchmark::kMicrosecond);
void BM_LeastSquaresOutline(benchmark::State& state) { least_squares(state, true, true); }
BENCHMARK(BM_LeastSquaresOutline)->Args({20, 30})->Args({20, 5})->Args({20, 60})->Args({40, 30})
    ->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
