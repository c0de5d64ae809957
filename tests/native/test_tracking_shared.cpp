// Tracking several contours together shares per-frame work: the shared pieces (tiled edge and corner maps,
// corner selection) equal their whole-frame counterparts, and every contour tracked with others, in
// parallel or not, one frame at a time or as a range, gets exactly the result it gets alone.
#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>

#include "cmocap/core/errors.hpp"
#include "cmocap/tracking/corners.hpp"
#include "cmocap/tracking/edge_forces.hpp"
#include "cmocap/tracking/frame_tracker.hpp"
#include "cmocap/tracking/shared_frame.hpp"
#include "tracking_scenes.hpp"

using cmocap::Points;

namespace {

// A textured square and a textured disc moving their own ways over a textured background.
std::vector<cv::Mat> two_objects(int count) {
  const cv::Size size(240, 200);
  const cv::Mat background = tracking_scenes::texture(size, {150, 140, 60}, 50.0, 3);
  const cv::Mat skin = tracking_scenes::texture(size, {40, 70, 190}, 60.0, 4);
  const cv::Mat fur = tracking_scenes::texture(size, {200, 60, 90}, 60.0, 5);
  std::vector<cv::Mat> frames;
  for (int t = 0; t < count; ++t) {
    cv::Mat f = background.clone();
    const cv::Rect square(30 + 2 * t, 40 + t, 60, 60);
    skin(cv::Rect(30, 40, 60, 60)).copyTo(f(square));
    cv::Mat mask = cv::Mat::zeros(size, CV_8U);
    cv::circle(mask, cv::Point(160 - t, 120 + t), 35, 255, cv::FILLED);
    cv::Mat shifted;
    const cv::Mat m = (cv::Mat_<double>(2, 3) << 1, 0, -t, 0, 1, t);
    cv::warpAffine(fur, shifted, m, size, cv::INTER_LINEAR, cv::BORDER_REFLECT);
    shifted.copyTo(f, mask);
    frames.push_back(f);
  }
  return frames;
}

Points square(int t, int n) {
  const double x = 30 + 2 * t, y = 40 + t;
  return cmocap::resample_by_arc_length({{x, y}, {x + 59, y}, {x + 59, y + 59}, {x, y + 59}}, true, n);
}

void expect_same(const std::vector<cmocap::TrackedFrame>& a, const std::vector<cmocap::TrackedFrame>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (size_t f = 0; f < a.size(); ++f) {
    EXPECT_EQ(a[f].frame, b[f].frame);
    EXPECT_EQ(a[f].confidence, b[f].confidence) << "frame " << a[f].frame;
    EXPECT_EQ(a[f].outside, b[f].outside);
    ASSERT_EQ(a[f].points.size(), b[f].points.size());
    for (size_t i = 0; i < a[f].points.size(); ++i) {
      EXPECT_EQ(a[f].points[i].x, b[f].points[i].x) << "frame " << a[f].frame << " point " << i;
      EXPECT_EQ(a[f].points[i].y, b[f].points[i].y) << "frame " << a[f].frame << " point " << i;
    }
  }
}

// Three contours with their own ranges, keys and settings: the square with a key, the disc backward,
// an open contour along the square's top edge without segmentation.
std::vector<cmocap::ContourTrack> three_contours() {
  cmocap::ContourTrack sq{0, 7, square(0, 24), {{4, square(4, 24)}}, true, {}};
  cmocap::ContourTrack disc{7, 1, tracking_scenes::circle({153, 127}, 35, 30), {}, true, {}};
  disc.settings.lk_window = 15;
  cmocap::ContourTrack edge{1, 7, cmocap::resample_by_arc_length({{40, 41}, {80, 41}}, false, 12), {}, false, {}};
  edge.settings.snake_settings.iterations = 5;
  return {sq, disc, edge};
}

}  // namespace

TEST(TrackingShared, TiledEdgeMapEqualsTheWholeFrameComputation) {
  cv::Mat grey;
  cv::cvtColor(two_objects(1)[0], grey, cv::COLOR_BGR2GRAY);
  const cv::Mat strength = cmocap::edge_strength(grey, 1.5, 40.0);
  const cmocap::ForceField field = cmocap::gradient_field(strength, {});
  const cmocap::TiledMap map(grey, 3, cmocap::edge_map_margin(1.5), [](const cv::Mat& p, cv::Rect r, cv::Mat& out) {
    cmocap::compute_edge_tile(p, r, 1.5, 40.0, out);
  });
  for (int y = 0; y < grey.rows; y += 3)
    for (int x = 0; x < grey.cols; x += 3) {  // every tile, frame borders and tile seams included
      ASSERT_NEAR(map.at(x, y, 0), strength.at<float>(y, x), 1e-5f) << x << "," << y;
      ASSERT_NEAR(map.at(x, y, 1), field.fx.at<float>(y, x), 1e-5f) << x << "," << y;
      ASSERT_NEAR(map.at(x, y, 2), field.fy.at<float>(y, x), 1e-5f) << x << "," << y;
    }
  // Bilinear sampling between pixel centres, across a tile seam.
  const double x = 31.25, y = 40.5;
  const double expect = 0.5 * (0.75 * strength.at<float>(40, 31) + 0.25 * strength.at<float>(40, 32)) +
                        0.5 * (0.75 * strength.at<float>(41, 31) + 0.25 * strength.at<float>(41, 32));
  EXPECT_NEAR(map.bilinear(x, y, 0), expect, 1e-5);
  // All channels at once equal each channel alone: at the seam, inside a tile, and clamped past the border.
  for (const auto& [px, py] : {std::pair{x, y}, std::pair{10.3, 12.9}, std::pair{-3.0, grey.rows + 2.5}}) {
    float all[3];
    map.bilinear(px, py, all);
    for (int c = 0; c < 3; ++c) EXPECT_EQ(all[c], map.bilinear(px, py, c)) << px << "," << py << " channel " << c;
  }
}

TEST(TrackingShared, CornerSelectionEqualsGoodFeaturesToTrackAndTilesAreOnlyComputedWhereAsked) {
  cv::Mat grey;
  cv::cvtColor(two_objects(1)[0], grey, cv::COLOR_BGR2GRAY);
  cv::Mat mask = cv::Mat::zeros(grey.size(), CV_8U);
  cv::circle(mask, cv::Point(120, 100), 70, 255, cv::FILLED);  // well inside: no border effects
  std::vector<cv::Point2f> expected;
  cv::goodFeaturesToTrack(grey, expected, 150, 0.005, 4.0, mask, 5);
  const cmocap::TiledMap map(grey, 2, cmocap::corner_map_margin(5), [](const cv::Mat& p, cv::Rect r, cv::Mat& out) {
    cmocap::compute_corner_tile(p, r, 5, out);
  }, 64);
  const cv::Rect box(40, 20, 161, 161);
  const std::vector<cv::Point2f> got = cmocap::select_corners(map, box, mask(box), 150, 0.005, 4.0);
  ASSERT_EQ(got.size(), expected.size());
  EXPECT_EQ(got.size(), 150u);
  for (size_t k = 0; k < got.size(); ++k) EXPECT_EQ(got[k], expected[k]) << k;
  EXPECT_LE(map.computed_tiles(), 16);  // the box's tiles, not the frame's 4 x 4 = 16 at most anyway
  EXPECT_GE(map.computed_tiles(), 9);
}

TEST(TrackingShared, ContoursTrackedTogetherGetExactlyTheirResultsAlone) {
  cmocap::InMemoryFrames frames(two_objects(8));
  const std::vector<cmocap::ContourTrack> contours = three_contours();
  const int threads = cv::getNumThreads();
  for (int n : {1, 2}) {
    cv::setNumThreads(n);
    const auto together = cmocap::track_contours(frames, contours);
    ASSERT_EQ(together.size(), 3u);
    for (size_t k = 0; k < contours.size(); ++k) {
      const cmocap::ContourTrack& c = contours[k];
      SCOPED_TRACE("contour " + std::to_string(k) + ", threads " + std::to_string(n));
      expect_same(together[k], cmocap::track_range(frames, c.start, c.end, c.points, c.keys, c.closed, c.settings));
    }
  }
  cv::setNumThreads(threads);
  // And they actually track: the square ends on its true outline.
  const auto square_track = cmocap::track_contours(frames, {contours[0]})[0];
  const Points truth = square(7, 24);
  for (size_t i = 0; i < truth.size(); ++i) EXPECT_LT(glm::distance(square_track.back().points[i], truth[i]), 2.0);
}

TEST(TrackingShared, ProgressCountsEveryContourFrameAndStoppingKeepsWhatIsFinal) {
  cmocap::InMemoryFrames frames(two_objects(8));
  const std::vector<cmocap::ContourTrack> contours = three_contours();
  // The square back from its key at 4 to 0 (4 frames), then forward 0..7 (7); the disc 7..1 (6); the edge 1..7 (6).
  const long total = 4 + 7 + 6 + 6;
  std::vector<std::pair<long, long>> calls;
  const auto full = cmocap::track_contours(frames, contours, [&](long done, long all) {
    calls.emplace_back(done, all);
    return true;
  });
  ASSERT_FALSE(calls.empty());
  for (size_t k = 0; k < calls.size(); ++k) {
    EXPECT_EQ(calls[k].second, total);
    if (k > 0) {
      EXPECT_GT(calls[k].first, calls[k - 1].first);
    }
  }
  EXPECT_EQ(calls.back().first, total);
  expect_same(full[0], cmocap::track_contours(frames, contours)[0]);  // progress changes nothing

  // Stopped while the square is tracked back from its key (nothing is final yet), and later: each result is
  // the start frame and the frames reached, exactly as in the full run.
  for (const long stop : {2L, 4L, 10L, 22L}) {
    SCOPED_TRACE("stopped after " + std::to_string(stop));
    long stopped_at = 0;  // several contours may step in one frame: the count passes `stop` by up to their number
    const auto part = cmocap::track_contours(frames, contours, [&](long done, long) {
      stopped_at = done;
      return done < stop;
    });
    size_t frames_kept = 0;
    for (size_t k = 0; k < contours.size(); ++k) {
      ASSERT_GE(part[k].size(), 1u);
      ASSERT_LE(part[k].size(), full[k].size());
      expect_same(part[k], {full[k].begin(), full[k].begin() + static_cast<long>(part[k].size())});
      frames_kept += part[k].size() - 1;
    }
    // Nothing is final while the square is tracked back; then every contour-frame of the pass forward so far.
    EXPECT_EQ(static_cast<long>(frames_kept), std::max(0L, stopped_at - 4));
    EXPECT_LT(stopped_at, stop + 3);
  }
  // Keys in both directions (the disc, tracked backward, gets one too): stopped in the first sweep back, the
  // other contour's leg back never ran.
  std::vector<cmocap::ContourTrack> keyed = contours;
  keyed[1].keys[4] = tracking_scenes::circle({153, 127}, 35, 30);
  const auto stopped = cmocap::track_contours(frames, keyed, [](long, long) { return false; });
  for (const auto& result : stopped) EXPECT_EQ(result.size(), 1u);
}

TEST(TrackingShared, FrameTrackerAdvancesAsTrackRangeAndRestartsFromCorrections) {
  cmocap::InMemoryFrames frames(two_objects(8));
  // The clip's own pixels: scaled up, the colours a correction learns (blended with the start's) differ from
  // the start's in their last bits, and tracking on from it is no longer exactly a new track from there.
  cmocap::TrackSettings own, fast;
  own.min_working_size = fast.min_working_size = 0;
  fast.segment = false;
  const std::vector<cmocap::FrameTracker::Contour> contours{{square(0, 20), true, own}, {tracking_scenes::circle({160, 120}, 35, 24), true, fast}};
  cmocap::FrameTracker tracker(frames, 0, 6, contours);
  EXPECT_EQ(tracker.frame(), 0);
  EXPECT_EQ(tracker.size(), 2u);
  std::vector<std::vector<cmocap::TrackedFrame>> got(2);
  for (size_t k = 0; k < 2; ++k) got[k].push_back({0, contours[k].points, 1.0, std::vector<bool>(contours[k].points.size())});
  while (!tracker.done()) {
    const auto step = tracker.advance();
    ASSERT_EQ(step.size(), 2u);
    for (size_t k = 0; k < 2; ++k) {
      EXPECT_EQ(step[k].frame, tracker.frame());
      got[k].push_back(step[k]);
    }
  }
  EXPECT_EQ(tracker.frame(), 6);
  EXPECT_THROW(tracker.advance(), cmocap::OutOfRange);
  for (size_t k = 0; k < 2; ++k)
    expect_same(got[k], cmocap::track_range(frames, 0, 6, contours[k].points, {}, true, contours[k].settings));

  // A correction at frame 3 is tracking restarted there.
  cmocap::FrameTracker corrected(frames, 0, 6, contours);
  for (int f = 0; f < 3; ++f) corrected.advance();
  corrected.set_points(0, square(3, 20));
  EXPECT_EQ(corrected.points(0), square(3, 20));
  std::vector<cmocap::TrackedFrame> rest;
  while (!corrected.done()) rest.push_back(corrected.advance()[0]);
  auto expected = cmocap::track_range(frames, 3, 6, square(3, 20), {}, true, own);
  expected.erase(expected.begin());
  expect_same(rest, expected);
}

TEST(TrackingShared, BadInputRaisesBeforeAnyWork) {
  cmocap::InMemoryFrames frames(two_objects(3));
  EXPECT_THROW(cmocap::FrameTracker(frames, 0, 3, {{square(0, 8), true, {}}}), cmocap::OutOfRange);
  EXPECT_THROW(cmocap::FrameTracker(frames, 0, 2, {}), cmocap::InvalidArgument);
  EXPECT_THROW(cmocap::FrameTracker(frames, 0, 2, {{{{1.0, 2.0}, {3.0, 4.0}}, true, {}}}), cmocap::InvalidArgument);
  Points nan = square(0, 8);
  nan[3].x = std::nan("");
  EXPECT_THROW(cmocap::FrameTracker(frames, 0, 2, {{nan, true, {}}}), cmocap::InvalidArgument);
  cmocap::FrameTracker tracker(frames, 2, 0, {{square(2, 8), true, {}}});
  EXPECT_THROW(tracker.set_points(1, square(2, 8)), cmocap::OutOfRange);
  EXPECT_THROW(tracker.set_points(0, square(2, 9)), cmocap::InvalidArgument);
  EXPECT_THROW(tracker.points(3), cmocap::OutOfRange);
  EXPECT_EQ(tracker.points(0), square(2, 8));  // unchanged by the refused corrections

  std::vector<cmocap::ContourTrack> contours = three_contours();
  contours[2].keys[9] = contours[2].points;  // outside the clip
  EXPECT_THROW(cmocap::track_contours(frames, contours), cmocap::OutOfRange);
  contours = {cmocap::ContourTrack{0, 2, square(0, 8), {{1, square(1, 9)}}, true, {}}};
  EXPECT_THROW(cmocap::track_contours(frames, contours), cmocap::InvalidArgument);
  EXPECT_TRUE(cmocap::track_contours(frames, {}).empty());
}

namespace {

// Frames of which one cannot be read.
class BrokenFrames : public cmocap::FrameProvider {
 public:
  BrokenFrames(std::vector<cv::Mat> frames, int broken) : frames_(std::move(frames)), broken_(broken) {}
  int frame_count() const override { return static_cast<int>(frames_.size()); }
  cv::Size frame_size() const override { return frames_.front().size(); }
  cv::Mat frame(int index) override {
    cmocap::check_frame_index(index, frame_count());
    if (index == broken_) throw cmocap::IoError("frame " + std::to_string(index) + " cannot be decoded");
    return frames_[static_cast<size_t>(index)];
  }

 private:
  std::vector<cv::Mat> frames_;
  int broken_;
};

}  // namespace

TEST(TrackingShared, AFrameThatFailsToLoadLeavesNoStaleFrameBehind) {
  const std::vector<cv::Mat> images = two_objects(3);
  BrokenFrames frames(images, 2);
  cmocap::SharedFrames shared(frames);
  shared.get(0);
  shared.get(1, 0);
  EXPECT_THROW(shared.get(2, 1), cmocap::IoError);  // evicts frame 0's slot, then fails
  // Frame 0 again (a correction there after the error): loaded afresh, not an emptied slot.
  const cmocap::SharedFrame& again = shared.get(0, 1);
  EXPECT_EQ(again.index(), 0);
  ASSERT_FALSE(again.bgr().empty());
  EXPECT_EQ(cv::norm(again.bgr(), images[0], cv::NORM_INF), 0.0);
}

TEST(TrackingShared, AContourAloneGetsTheSameResultOnOneThreadAsOnTwo) {
  // On two threads a lone contour's step runs beside the task that loads the next frame, and that task first
  // computes the edge tiles where the contour is expected: who computes a tile must change nothing.
  cmocap::InMemoryFrames frames(two_objects(8));
  const int threads = cv::getNumThreads();
  std::vector<std::vector<cmocap::TrackedFrame>> runs;
  for (int n : {1, 2}) {
    cv::setNumThreads(n);
    runs.push_back(cmocap::track_range(frames, 0, 7, square(0, 24), {}, true, {}));
  }
  cv::setNumThreads(threads);
  expect_same(runs[0], runs[1]);
  const Points truth = square(7, 24);
  for (size_t i = 0; i < truth.size(); ++i) EXPECT_LT(glm::distance(runs[1].back().points[i], truth[i]), 2.0);
}

TEST(TrackingShared, TheNextFrameLoadedAheadFailsOnlyWhenTrackingReachesIt) {
  // While a step runs, the sweep loads the frame after it: frame 4 cannot be read, so tracking to frame 3
  // must give what it gives on a clip that ends there, and only tracking into frame 4 raises.
  const std::vector<cv::Mat> images = two_objects(6);
  BrokenFrames broken(images, 4);
  cmocap::InMemoryFrames first_four({images.begin(), images.begin() + 4});
  const int threads = cv::getNumThreads();
  for (int n : {1, 2}) {
    cv::setNumThreads(n);
    SCOPED_TRACE("threads " + std::to_string(n));
    expect_same(cmocap::track_range(broken, 0, 3, square(0, 20), {}, true, {}),
                cmocap::track_range(first_four, 0, 3, square(0, 20), {}, true, {}));
    cmocap::FrameTracker tracker(broken, 0, 5, {{square(0, 20), true, {}}});
    for (int f = 0; f < 3; ++f) tracker.advance();
    EXPECT_THROW(tracker.advance(), cmocap::IoError);
    EXPECT_EQ(tracker.frame(), 3);  // the failed step moved nothing
  }
  cv::setNumThreads(threads);
}
