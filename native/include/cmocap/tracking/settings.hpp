#pragma once
// Per-contour tracking settings. Every field has a unit and a default that works on real footage
// (tuned on DAVIS horsejump-high at 854x480, but expressed in general terms, not for that clip).

#include <string>

#include <glm/vec2.hpp>

namespace cmocap {

// The paper's snake (section 4.1): internal, external and gravity forces, solved semi-implicitly
// (Kass-Witkin-Terzopoulos): (A + I/step) x_new = x/step + forces, A the pentadiagonal internal matrix.
struct SnakeSettings {
  // Elasticity (KWT alpha), 1/px^2 scale-free weight: resists changes of the vectors between neighbours,
  // which keeps the spacing. With rest_shape the spacing kept is the predicted one, otherwise it shrinks.
  double elasticity = 0.02;
  // Stiffness (KWT beta), dimensionless weight: resists bending (second differences).
  double stiffness = 0.05;
  // true: the internal energy measures deformation away from the contour the step started from (no
  // shrinking, no creeping); false: the classic snake whose elasticity shrinks it to a point.
  bool rest_shape = true;
  // Weight of the edge attraction, px^2 per iteration: the step along the gradient of edge strength (which
  // is in [0, 1], its gradient in 1/px). 0 turns the external force off.
  double edge_weight = 2.0;
  // Gaussian smoothing of the frame before the gradient, px (standard deviation).
  double edge_sigma = 1.5;
  // Gradient magnitude (grey levels per px) that counts as full edge strength 1; weaker edges scale linearly.
  double edge_contrast = 40.0;
  // Wider capture: replace the edge-strength gradient by its gradient vector flow (Xu & Prince), which
  // reaches `gvf_iterations` px or so away from edges. Costs a few ms per contour.
  bool gradient_vector_flow = false;
  double gvf_mu = 0.2;        // GVF smoothness weight, dimensionless (stable below 0.25)
  int gvf_iterations = 60;    // GVF diffusion iterations, count
  // Keep only the normal component of the external force so points do not creep along edges.
  bool normal_external_only = true;
  // Gravity, px per iteration, image directions (x right, y down): a constant pull on every point.
  glm::dvec2 gravity{0.0, 0.0};
  // Time step of the semi-implicit scheme (1/gamma), iterations are unconditionally stable.
  double step = 1.0;
  // Number of semi-implicit iterations per frame, count.
  int iterations = 20;
  // Open contours only: true keeps the two end points where they are (fixed ends), false lets them move.
  bool fixed_ends = false;
};

// What is done per frame: motion prediction, appearance refinement (closed contours), then the snake.
struct TrackSettings {
  // The longer side of the image the contour is tracked on, px: larger frames are scaled down to it (by area
  // averaging), smaller ones are used as they are down to min_working_size; 0 scales nothing down (with
  // min_working_size 0 too: always the clip's own pixels). Every px setting
  // below is in pixels of that image, so they mean the same share of the subject at any resolution (the
  // defaults were tuned at 854x480); it also bounds the per-pixel work. Results come in clip pixels.
  int working_size = 960;
  // Frames whose longer side is shorter than this are scaled up to it (bilinear) for the tracking, px (0:
  // never): the px settings then mean the share of the subject they were tuned for in a small clip too (the
  // motion prediction's mean the clip's own pixels: it works on them, SharedFrame::motion_grey). With 854
  // (the size the defaults were tuned at), DAVIS resampled to 214 x 120 px scores 0.839 / 0.853 against
  // 0.757 / 0.775 in its own pixels (docs/benchmarks.md, "Small clips").
  int min_working_size = 854;
  // The farthest apart two neighbouring points are tracked, px (0: no limit): where a contour's own points
  // are farther apart, points are added between them for the tracking (the same for its keys) and its own
  // are returned. A contour drawn with a few points then follows the boundary between them too; 8 measured
  // best on DAVIS with 50 points, at 2.1 times the cost (docs/benchmarks.md, "Contours with few points").
  double max_spacing = 0.0;
  // Predict motion from pyramidal Lucas-Kanade on corners inside a closed contour (near an open one),
  // forward-backward checked, fitted with a robust homography (RHO; similarity when few corners) plus a
  // local per-part residual.
  // The LK settings are cheap ones (an 11 px window, 10 iterations, 200 corners: a quarter of the cost of
  // 21 / 30 / 400): the boundary search then restores precision; measured as accurate on DAVIS forwards,
  // backwards and subsampled (docs/benchmarks.md).
  bool predict_motion = true;
  int lk_window = 11;            // LK window side, px
  int lk_levels = 3;             // LK pyramid levels above the frame, count
  int lk_iterations = 10;        // LK iterations per pyramid level at most, count
  double lk_epsilon = 0.01;      // LK stops on a level once an update moves the corner less than this, px
  int max_corners = 200;         // corners tracked per contour, count
  double fb_threshold = 1.0;     // forward-backward error above which a corner is rejected, px
  // Fast motion: where fewer than coarse_match_below of the corners check back (LK from rest lost them: the
  // contour moved beyond its pyramid's reach), LK is run again from the contour's shift found by matching
  // its inside, shrunk 4x, up to coarse_match_reach px each way; each corner keeps the track that checks back
  // better (0: never). DAVIS every fourth frame 0.706 / 0.695 without, 0.836 / 0.846 with it
  // (docs/benchmarks.md, "Fast motion").
  double coarse_match_below = 0.3;  // share of the corners
  int coarse_match_reach = 128;     // px
  double ransac_threshold = 2.0; // RANSAC inlier distance for the global motion, px
  // Open contours: corners are taken up to this far from the polyline on both sides, px. (Closed contours
  // use their inside only: outside is background moving its own way, measured worse on DAVIS.)
  double feature_band = 15.0;
  // Local motion: each point also moves by the Gaussian-weighted mean residual (corner motion minus the
  // global fit) of corners within about local_radius of it. The radius is a fraction of the contour's
  // bounding-box diagonal, dimensionless (parts scale with the animal); 0 turns it off.
  double local_radius = 0.2;
  // Closed contours: refine onto the object boundary by appearance (object colours learned at the start/key
  // frame and kept, the surroundings' learned again in each frame), the way graph_cut below chooses.
  bool segment = true;
  // How closed contours are refined when segment is on. false (default): boundary search along the normals
  // (object/surroundings colour histograms plus edges, dynamic programming along the contour; a few ms per
  // contour, measured better on DAVIS forwards, backwards and subsampled); true: GrabCut in a band of
  // +-segment_band px around the prediction, then the points assigned to the segmented boundary in order
  // (dynamic programming) so that they keep their spacing (grabcut_iterations only matters without a
  // learned model).
  bool graph_cut = false;
  // Boundary search: each point looks up to +-search_range px along its normal, px.
  double search_range = 15.0;
  // Then search_refine_passes shorter searches of +-search_refine_range px, each along the normals of what the
  // previous found (they follow the found boundary, the prediction's may not), px and count; 0 turns them off.
  // Measured better on DAVIS forwards, backwards and subsampled (docs/benchmarks.md).
  double search_refine_range = 5.0;
  int search_refine_passes = 2;
  // Weight of an edge (colour change across the normal, full strength at search_edge_contrast grey levels per
  // px) against the colour evidence (clipped log-likelihood ratio, up to 3 per px sampled), dimensionless.
  double search_edge_weight = 3.0;
  double search_edge_contrast = 40.0;  // grey levels per px
  // Cost of moving a point off its prediction, per px^2 of its offset, 1/px^2.
  double search_prior_weight = 0.02;
  // Cost of neighbouring points' offsets differing, per px^2 of difference, 1/px^2.
  double search_smoothness = 0.3;
  // How far the colour evidence is read beyond the prediction, px: a candidate boundary is judged by the
  // samples between it and the prediction plus search_depth px on either side, and each normal's samples stop
  // where it leaves the predicted region inwards (a thin part's far side) or enters it outwards (a
  // neighbouring part); 0: the whole +-range on every normal. Thin parts whose far side looks like the
  // surroundings are then kept (a synthetic leg). Default 12: with local_colours, measured better on DAVIS,
  // the rendered subjects and the perturbed clips (docs/benchmarks.md, "Local colours"); without them it
  // gained only within noise.
  double search_depth = 12.0;
  // Surroundings' colours: learned up to colour_band px outside the key contour, then blended in each frame
  // with those around the prediction by this weight (background the object moves onto), px and in [0, 1].
  double colour_band = 25.0;
  double background_update = 0.5;
  // Boundary search: each point judges colours by the object's colours near its own part of the contour
  // (the inside within 30 px of each window of about 60 px of outline at the start or key frame, mixed with
  // the whole inside's counted as 4000 px) instead of the whole object's. A part whose colours are rare in
  // the whole object (a white sock, a dark lower leg) is then not cut off as surroundings. Measured better
  // on DAVIS and on the rendered subjects (docs/benchmarks.md, "Local colours"). Default true.
  bool local_colours = true;
  // Faded colours (haze, dusk, old film, a grey animal on grey ground): at the start or key frame, when 3 in 4
  // of the pixels of the contour's box have a chroma (largest minus smallest channel) under 30 grey levels,
  // every colour is put up to 8 times further from its grey before it is binned (colour_model.hpp,
  // chroma_stretch), so that object and surroundings do not share the cells along the grey axis. Footage as
  // coloured as the DAVIS clip is left as it is (docs/benchmarks.md, "Faded colours"). Default true.
  bool stretch_colours = true;
  // With the boundary search (graph_cut off): at a start or key frame, the contour's region grows into
  // neighbouring pixels whose colour is much more the object's than the surroundings' (log ratio below
  // -grow_threshold, nats), up to grow_reach (fraction
  // of the contour's bounding-box diagonal, dimensionless) beyond it: parts a key left out (a leg lost
  // before it) are tracked again. Only when that adds at least grow_min_area of the enclosed area
  // (dimensionless) do the points next to each grown part spread along it (the others stay); at a start or key
  // frame the colours are then learned again from the grown contour.
  // grow_reach 0 turns it off. The key itself is returned as given. grow_every_frame: the same after each
  // frame's boundary search (with the key's colours), so that a part the search cut off comes back.
  double grow_reach = 0.1;
  double grow_threshold = 1.0;
  double grow_min_area = 0.01;
  bool grow_every_frame = true;
  // Occluders (a post, a tree, a passer-by in front of the animal): the contour is remembered whenever its
  // region is at least as large as the remembered one's (within 2 %) and moved on by each frame's global
  // motion. When a frame's refined region keeps less than this share of the remembered area, the clearly
  // object-coloured parts inside the remembered contour and outside the region are joined back to it (the
  // refinement kept one side of an occluder that split the object; parts re-emerging behind it are found
  // again). Dimensionless in (0, 1); 0 turns it off.
  double reacquire_ratio = 0.8;
  // How many frames the remembered contour is kept without a region as large to renew it (frames; 0 or less:
  // as long as the run lasts). Moved on only by the global motion, it drifts from the object and, stale, takes
  // in look-alike things far from it; then it is replaced by the current contour. A post crossing the DAVIS
  // horse keeps it unrenewed for over 20 frames (docs/benchmarks.md, "A stale occluder memory").
  int reacquire_frames = 30;
  // Brightness and colour balance changes (clouds, auto exposure, flicker, auto white balance): each frame's
  // gain per colour channel against the frame the colours were learned in (the start or key frame) is
  // followed from frame to frame (per channel, the median ratio of the two frames' values, shrunk to 160 px;
  // brightness.hpp) and undone before colours are compared with the key's; while all three are within 2.5 %
  // of 1 (the estimate's drift in steady light) they are left as they are. Closed contours with segment only.
  // Default true.
  bool follow_brightness = true;
  double segment_band = 12.0;    // px (GrabCut)
  int grabcut_iterations = 2;    // count
  // Boxes larger than this are segmented (GrabCut) and grown (region growth) downscaled to this many pixels
  // (bounds the cost at high resolution); 0 never downscales. Pixels.
  double segment_max_pixels = 150000.0;
  // Weight of keeping the target neighbour distance against staying near the predicted point when assigning
  // points to the segmented boundary, dimensionless (1: a px of stretch costs as much as a px of distance).
  double spacing_weight = 5.0;
  // Target distance between neighbours: 0 keeps the predicted distances, 1 spaces the points evenly along
  // the segmented boundary (undoes bunching, e.g. after points were snapped to a key), dimensionless.
  double even_spacing = 1.0;
  // Corrections by the segmentation smaller than this are ignored and larger ones shortened by it, px:
  // the segmented boundary is only pixel-accurate, the motion prediction can be better.
  double segment_tolerance = 0.0;
  // GrabCut (graph_cut): segmentations overlapping the prediction less than this (intersection over union)
  // are rejected and the prediction kept, dimensionless in [0, 1].
  double min_agreement = 0.5;
  // Refine with the snake afterwards (or alone when segment is off or the contour is open).
  bool snake = true;
  SnakeSettings snake_settings;
};

// Throw InvalidArgument naming the first field outside what it can be (NaN, a negative size, a share above
// 1, a value that would overflow a raster), `what` before its name (e.g. "contour 2: settings."). Every
// tracking entry point checks its settings before any work.
void validate_settings(const TrackSettings& settings, const std::string& what = "settings.");
void validate_snake_settings(const SnakeSettings& settings, const std::string& what = "snake_settings.");

}  // namespace cmocap
