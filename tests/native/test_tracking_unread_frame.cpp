// A frame that cannot be read while tracking (a movie cut short, an unreadable image) stops the tracking there
// when the caller asks for it: what was tracked up to it is returned, equal to tracking only that far, and
// the error is handed back. Without the request it is thrown, as before.
#include <gtest/gtest.h>

#include <exception>

#include "cmocap/core/errors.hpp"
#include "cmocap/images/frames.hpp"
#include "cmocap/tracking/frame_tracker.hpp"
#include "cmocap/tracking/tracker.hpp"
#include "tracking_scenes.hpp"

using cmocap::Points;

namespace {

constexpr int kFrames = 8, kUnreadable = 5;

std::vector<cv::Mat> disc_frames() {
  return tracking_scenes::moving_disc_frames({200, 160}, 30.0, [](int t) { return glm::dvec2(80.0 + 2.0 * t, 80.0 + t); }, kFrames);
}

// The frames of a clip whose image `unreadable` and those after it cannot be read (a disk error, a clip
// still being copied).
class BrokenFrames : public cmocap::FrameProvider {
 public:
  BrokenFrames(std::vector<cv::Mat> frames, int unreadable) : frames_(std::move(frames)), unreadable_(unreadable) {}
  int frame_count() const override { return frames_.frame_count(); }
  cv::Size frame_size() const override { return frames_.frame_size(); }
  cv::Mat frame(int index) override {
    if (index >= unreadable_) throw cmocap::IoError("cannot read image 'f" + std::to_string(index) + ".png'");
    return frames_.frame(index);
  }

 private:
  cmocap::InMemoryFrames frames_;
  int unreadable_;
};

Points start_disc() { return tracking_scenes::circle({80.0, 80.0}, 30.0, 40); }

void expect_same(const std::vector<cmocap::TrackedFrame>& a, const std::vector<cmocap::TrackedFrame>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (size_t f = 0; f < a.size(); ++f) {
    EXPECT_EQ(a[f].frame, b[f].frame);
    EXPECT_EQ(a[f].confidence, b[f].confidence);
    EXPECT_EQ(a[f].points, b[f].points) << "frame " << a[f].frame;
  }
}

}  // namespace

TEST(TrackingUnreadFrame, WithoutBeingAskedToKeepWhatWasTrackedTheErrorIsThrown) {
  BrokenFrames broken(disc_frames(), kUnreadable);
  EXPECT_THROW(cmocap::track_range(broken, 0, kFrames - 1, start_disc(), {}, true, {}), cmocap::IoError);
}

TEST(TrackingUnreadFrame, TrackingStopsBeforeTheFrameAndKeepsWhatItTracked) {
  BrokenFrames broken(disc_frames(), kUnreadable);
  std::exception_ptr unread;
  const auto kept = cmocap::track_range(broken, 0, kFrames - 1, start_disc(), {}, true, {}, {}, &unread);
  ASSERT_TRUE(unread);
  EXPECT_THROW(std::rethrow_exception(unread), cmocap::IoError);
  // Frames 0..4: what tracking only that far gives.
  cmocap::InMemoryFrames whole(disc_frames());
  expect_same(kept, cmocap::track_range(whole, 0, kUnreadable - 1, start_disc(), {}, true, {}));
  // Every frame read: nothing is kept back.
  std::exception_ptr none;
  EXPECT_EQ(cmocap::track_range(whole, 0, kFrames - 1, start_disc(), {}, true, {}, {}, &none).size(),
            static_cast<size_t>(kFrames));
  EXPECT_FALSE(none);
}

TEST(TrackingUnreadFrame, EveryContourStopsThereAndAKeyBeyondItLeavesTheStartAlone) {
  BrokenFrames broken(disc_frames(), kUnreadable);
  cmocap::ContourTrack plain, keyed;
  plain.start = keyed.start = 0;
  plain.end = keyed.end = kFrames - 1;
  plain.points = keyed.points = start_disc();
  plain.closed = keyed.closed = true;
  // Tracked back from this key first, which reads the unreadable frames before any forward step.
  keyed.keys = {{kFrames - 1, tracking_scenes::circle({80.0 + 2.0 * (kFrames - 1), 80.0 + kFrames - 1}, 30.0, 40)}};
  std::exception_ptr unread;
  const auto out = cmocap::track_contours(broken, {plain, keyed}, {}, &unread);
  ASSERT_TRUE(unread);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[1].size(), 1u);  // its start
  EXPECT_EQ(out[1].front().points, keyed.points);
  // Tracking stopped in the sweep back, before the sweep forward: the contour without keys keeps its start too.
  EXPECT_EQ(out[0].size(), 1u);
}
