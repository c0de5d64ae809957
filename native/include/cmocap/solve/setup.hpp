#pragma once
// What the solve is told: how each contour pulls the rig, and the solve settings.

#include <string>
#include <vector>

#include <glm/vec2.hpp>

#include "cmocap/solve/anchoring.hpp"
#include "cmocap/solve/key_frames.hpp"
#include "cmocap/solve/motion_filter.hpp"

namespace cmocap::solve {

// The geometric adjustment a contour applies (paper section 5.2).
enum class PullType {
  Translation,  // The root moves parallel to the image plane by the mean contour-anchor displacement.
  ImagePlane,   // Rotation about the viewing direction through the segment's head.
  EulerX,       // Rotation about the segment's own local X, Y or Z axis.
  EulerY,
  EulerZ,
  OutOfPlane,   // Rotation about the image-plane axis perpendicular to the projected segment (foreshortening).
};

// Which segments a contour's vertices move (paper section 5.2, "Any segment may be affected by").
enum class PullScope {
  Own,           // Only the segment each vertex is anchored to.
  Supersegment,  // The anchor's segment and the segments proximal to it in its supersegment.
  Distal,        // Every segment from `distal_from` (default the root) down to the anchor's segment.
};

struct ContourSetup {
  std::string name;
  PullType pull = PullType::ImagePlane;
  PullScope scope = PullScope::Own;
  int distal_from = -1;      // Distal scope: most proximal segment moved; -1 = the root.
  int ik_supersegment = -1;  // >= 0: the contour drives this chain by IK (a foot contour pulling a leg).
  double weight = 1.0;       // Least squares: weight of its reprojection residuals.
  // Anchors made in one or more anchor frames (all with the same point count); a frame uses those of the
  // nearest anchor frame.
  std::vector<ContourAnchors> anchors;
};

// The tracked contour points of one frame: one (N_c, 2) list per contour, in ContourSetup order.
using FrameContours = std::vector<std::vector<glm::dvec2>>;

enum class SolveMethod { Interpolation, Pull, LeastSquares };
enum class RobustLoss { None, Huber, Cauchy };

struct PullSettings {
  int max_sweeps = 30;
  double tolerance_px = 1e-4;  // Stop when the RMS anchor error changes less than this in a sweep.
};

struct LeastSquaresSettings {
  int max_iterations = 10;
  double prior_weight = 10.0;              // px per radian of deviation from the key-frame interpolation.
  double translation_prior_weight = 10.0;  // px per rig unit of root deviation from the interpolation.
  // Perspective cameras: px per rig unit of root deviation along the viewing direction (replaces the weight
  // above along it). Depth shows only as image scale, which limbs turning out of the image plane mimic.
  double depth_prior_weight = 1000.0;
  double smoothness_weight = 10.0;         // px per radian of change from the previous solved frame.
  RobustLoss loss = RobustLoss::Cauchy;
  double loss_scale_px = 3.0;
  double tolerance = 1e-4;                 // Relative cost decrease under which iterations stop.
  bool solve_root_translation = true;
  // Supersegments in "distribute" mode (back, neck, tail) move as one: a single rotation shared among their
  // joints by weight (paper section 3), 3 parameters instead of 3 per joint.
  bool distribute_supersegments = true;
  // Clip solve only: solve once, estimate the contours' noise from the residuals (robust: the median point
  // error), then solve again with prior and smoothness weights set to noise / prior_deviation_rad (the weights
  // of a Gaussian prior whose rotations deviate by prior_deviation_rad from the interpolation), at least
  // min_adapted_weight (and at least prior_weight when any anchor is fixed: their depth error is invisible in
  // the residuals). The translation and depth priors keep their ratios to the prior weight. Perfect contours then lean on
  // the contours, noisy ones on the key frames.
  bool adapt_prior_to_noise = true;
  double prior_deviation_rad = 0.04;
  double min_adapted_weight = 1.0;
};

struct FootContactSettings {
  bool enabled = false;
  std::vector<int> feet;           // Segments whose tail touches the ground; each must end an IK supersegment.
  double ground_height = 0.0;      // World Z of the ground plane.
  double height_tolerance = 0.03;  // Tail within this of the ground ...
  double speed_tolerance = 0.01;   // ... and moving less than this per frame counts as planted.
  int min_frames = 3;              // Shorter contacts are ignored.
};

struct SolveSettings {
  SolveMethod method = SolveMethod::LeastSquares;
  KeyInterpolation interpolation = KeyInterpolation::Smooth;
  PullSettings pull;
  LeastSquaresSettings least_squares;
  bool filter = false;
  FilterSettings filter_settings;
  FootContactSettings foot_contact;
};

}  // namespace cmocap::solve
