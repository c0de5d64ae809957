#include <pybind11/functional.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "cmocap/contours/propagate.hpp"
#include "cmocap/core/errors.hpp"
#include "cmocap/tracking/snake.hpp"
#include "cmocap/tracking/tracker.hpp"
#include "ndarray.hpp"

namespace cmocap::py_bind {

namespace py = pybind11;

namespace {

// A FrameProvider given directly, or a list of numpy images held in memory for the call.
std::shared_ptr<FrameProvider> frames_from(const py::object& frames) {
  if (py::isinstance<FrameProvider>(frames)) return frames.cast<std::shared_ptr<FrameProvider>>();
  if (!py::isinstance<py::sequence>(frames) || py::isinstance<py::str>(frames))
    throw py::type_error("frames must be a cmocap.FrameProvider or a list of numpy images");
  const py::sequence images = frames.cast<py::sequence>();
  std::vector<cv::Mat> mats;
  for (size_t i = 0; i < images.size(); ++i) {
    const std::string what = "frames[" + std::to_string(i) + "]";
    mats.push_back(mat_from_array(images[i], what.c_str()));
  }
  return std::make_shared<InMemoryFrames>(std::move(mats));
}

py::array_t<bool> flags_array(const std::vector<bool>& flags) {
  py::array_t<bool> out(static_cast<py::ssize_t>(flags.size()));
  auto view = out.mutable_unchecked<1>();
  for (size_t i = 0; i < flags.size(); ++i) view(static_cast<py::ssize_t>(i)) = flags[i];
  return out;
}

TrackSettings settings_or_default(const py::object& settings) {
  return settings.is_none() ? TrackSettings{} : settings.cast<TrackSettings>();
}

void bind_settings(py::module_& m) {
  py::class_<SnakeSettings>(m, "SnakeSettings", R"doc(
The paper's snake: internal, external and gravity forces, solved semi-implicitly (Kass-Witkin-Terzopoulos).
Units are pixels and iterations; defaults work on real 480p-1080p footage.)doc")
      .def(py::init<>())
      .def_readwrite("elasticity", &SnakeSettings::elasticity,
                     "Elasticity weight (KWT alpha, dimensionless): resists changes of neighbour spacing. Default 0.02.")
      .def_readwrite("stiffness", &SnakeSettings::stiffness,
                     "Stiffness weight (KWT beta, dimensionless): resists bending. Default 0.05.")
      .def_readwrite("rest_shape", &SnakeSettings::rest_shape,
                     "True: internal energy measures deformation from the step's starting contour (no shrinking). "
                     "False: the classic shrinking snake. Default True.")
      .def_readwrite("edge_weight", &SnakeSettings::edge_weight,
                     "Edge attraction, px^2 per iteration (edge strength is in [0, 1]); 0 disables it. Default 2.0.")
      .def_readwrite("edge_sigma", &SnakeSettings::edge_sigma, "Gaussian smoothing before the gradient, px. Default 1.5.")
      .def_readwrite("edge_contrast", &SnakeSettings::edge_contrast,
                     "Gradient (grey levels per px) that counts as full edge strength. Default 40.")
      .def_readwrite("gradient_vector_flow", &SnakeSettings::gradient_vector_flow,
                     "Use the gradient vector flow of the edge map (wider capture range). Default False.")
      .def_readwrite("gvf_mu", &SnakeSettings::gvf_mu, "GVF smoothness weight, dimensionless (< 0.25). Default 0.2.")
      .def_readwrite("gvf_iterations", &SnakeSettings::gvf_iterations, "GVF diffusion iterations. Default 60.")
      .def_readwrite("normal_external_only", &SnakeSettings::normal_external_only,
                     "Apply only the normal part of the edge force (no creeping along edges). Default True.")
      .def_property(
          "gravity", [](const SnakeSettings& s) { return py::make_tuple(s.gravity.x, s.gravity.y); },
          [](SnakeSettings& s, const py::sequence& g) {
            if (g.size() != 2) throw py::value_error("gravity must be (gx, gy)");
            s.gravity = {g[0].cast<double>(), g[1].cast<double>()};
          },
          "Constant pull (gx, gy), px per iteration, x right, y down. Default (0, 0).")
      .def_readwrite("step", &SnakeSettings::step, "Time step of the semi-implicit scheme (1/gamma). Default 1.0.")
      .def_readwrite("iterations", &SnakeSettings::iterations, "Snake iterations per frame. Default 20.")
      .def_readwrite("fixed_ends", &SnakeSettings::fixed_ends,
                     "Open contours: keep both end points fixed (True) or free (False). Default False.");

  py::class_<TrackSettings>(m, "TrackSettings", R"doc(
Per-contour tracking settings: motion prediction (LK + RANSAC + local residual), appearance refinement of
closed contours (GrabCut in a band, points assigned in order), then the snake (`snake_settings`).)doc")
      .def(py::init<>())
      .def_readwrite("predict_motion", &TrackSettings::predict_motion,
                     "Predict motion from Lucas-Kanade corners inside (closed) or near (open) the contour. Default True.")
      .def_readwrite("lk_window", &TrackSettings::lk_window, "LK window side, px. Default 21.")
      .def_readwrite("lk_levels", &TrackSettings::lk_levels, "LK pyramid levels. Default 3.")
      .def_readwrite("max_corners", &TrackSettings::max_corners, "Corners tracked per contour. Default 400.")
      .def_readwrite("fb_threshold", &TrackSettings::fb_threshold,
                     "Forward-backward error above which a corner is dropped, px. Default 1.0.")
      .def_readwrite("ransac_threshold", &TrackSettings::ransac_threshold, "RANSAC inlier distance, px. Default 2.0.")
      .def_readwrite("feature_band", &TrackSettings::feature_band,
                     "Open contours: corners are taken this far from the polyline, px. Default 15.")
      .def_readwrite("local_radius", &TrackSettings::local_radius,
                     "Radius of the local per-part motion residual as a fraction of the contour's bounding-box "
                     "diagonal; 0 disables it. Default 0.2.")
      .def_readwrite("segment", &TrackSettings::segment,
                     "Closed contours: refine onto the object by GrabCut in a band. Default True.")
      .def_readwrite("segment_band", &TrackSettings::segment_band, "Half-width of the GrabCut band, px. Default 12.")
      .def_readwrite("grabcut_iterations", &TrackSettings::grabcut_iterations, "GrabCut iterations. Default 2.")
      .def_readwrite("segment_max_pixels", &TrackSettings::segment_max_pixels,
                     "Boxes larger than this are segmented downscaled to this many pixels; 0 never. Default 150000.")
      .def_readwrite("spacing_weight", &TrackSettings::spacing_weight,
                     "Keeping predicted spacing vs staying near the prediction when assigning points, "
                     "dimensionless. Default 0.5.")
      .def_readwrite("even_spacing", &TrackSettings::even_spacing,
                     "Neighbour distance target: 0 keeps the predicted distances, 1 spaces points evenly along the "
                     "boundary, dimensionless. Default 1.")
      .def_readwrite("segment_tolerance", &TrackSettings::segment_tolerance,
                     "Segmentation corrections below this are ignored, larger ones shortened by it, px. Default 0.")
      .def_readwrite("min_agreement", &TrackSettings::min_agreement,
                     "Segmentations overlapping the prediction less than this (IoU) are rejected. Default 0.5.")
      .def_readwrite("graph_cut", &TrackSettings::graph_cut,
                     "Refine closed contours by GrabCut (True) or by the boundary search along normals (False). Default False.")
      .def_readwrite("search_range", &TrackSettings::search_range, "Boundary search reach along each normal, px. Default 15.")
      .def_readwrite("search_refine_range", &TrackSettings::search_refine_range,
                     "Reach of the shorter boundary searches along the previous result's normals, +-px; 0: none. Default 5.")
      .def_readwrite("search_refine_passes", &TrackSettings::search_refine_passes,
                     "Number of those shorter boundary searches. Default 2.")
      .def_readwrite("search_edge_weight", &TrackSettings::search_edge_weight,
                     "Weight of edges against colour evidence in the boundary search. Default 3.")
      .def_readwrite("search_edge_contrast", &TrackSettings::search_edge_contrast,
                     "Colour change across the normal counted as a full edge, grey levels per px. Default 40.")
      .def_readwrite("search_prior_weight", &TrackSettings::search_prior_weight,
                     "Cost of moving a point off its prediction, 1/px^2. Default 0.02.")
      .def_readwrite("search_smoothness", &TrackSettings::search_smoothness,
                     "Cost of neighbouring offsets differing, 1/px^2. Default 0.3.")
      .def_readwrite("colour_band", &TrackSettings::colour_band,
                     "Surroundings' colours are learned up to this far outside the contour, px. Default 25.")
      .def_readwrite("background_update", &TrackSettings::background_update,
                     "Weight of each frame's surroundings' colours blended into the key's, [0, 1]. Default 0.5.")
      .def_readwrite("snake", &TrackSettings::snake, "Relax the snake after prediction/refinement. Default True.")
      .def_readwrite("snake_settings", &TrackSettings::snake_settings, "The snake's SnakeSettings.");
}

}  // namespace

void bind_tracking(py::module_& m) {
  bind_settings(m);

  m.def(
      "resample_contour",
      [](const py::object& points, int count, bool closed) {
        return array_from_points(resample_by_arc_length(points_from_array(points, "points"), closed, count));
      },
      py::arg("points"), py::arg("count"), py::arg("closed") = true,
      "`count` points evenly spaced by arc length along the polyline `points` (N, 2). ValueError for too few.");
  m.def(
      "extrapolate_contour",
      [](const py::object& a, int frame_a, const py::object& b, int frame_b, int target) {
        return array_from_points(
            extrapolate_contour(points_from_array(a, "points_a"), frame_a, points_from_array(b, "points_b"), frame_b, target));
      },
      py::arg("points_a"), py::arg("frame_a"), py::arg("points_b"), py::arg("frame_b"), py::arg("target"),
      "Contour at frame `target` by constant velocity through its positions at frames `frame_a` and `frame_b`.");
  m.def(
      "interpolate_contour",
      [](const py::object& a, int frame_a, const py::object& b, int frame_b, int target) {
        return array_from_points(
            interpolate_contour(points_from_array(a, "points_a"), frame_a, points_from_array(b, "points_b"), frame_b, target));
      },
      py::arg("points_a"), py::arg("frame_a"), py::arg("points_b"), py::arg("frame_b"), py::arg("target"),
      "Contour at frame `target` between key frames `frame_a` and `frame_b` (linear per point).");
  m.def(
      "relax_snake",
      [](const py::object& points, const py::object& image, bool closed, const SnakeSettings& settings) {
        const Points p = points_from_array(points, "points");
        cv::Mat grey = mat_from_array(image, "image");
        if (grey.channels() != 1 || grey.depth() != CV_8U) throw py::value_error("image must be (H, W) uint8");
        py::gil_scoped_release release;
        Points out = relax_snake(p, closed, grey, settings);
        py::gil_scoped_acquire acquire;
        return array_from_points(out);
      },
      py::arg("points"), py::arg("image"), py::arg("closed") = true, py::arg("settings") = SnakeSettings{},
      "The snake alone relaxed on a greyscale uint8 image: returns the new (N, 2) points.");

  m.def(
      "track_contour",
      [](const py::object& frames, int start_frame, const py::object& points, int end_frame, const py::object& keys,
         bool closed, const py::object& settings) {
        const std::shared_ptr<FrameProvider> provider = frames_from(frames);
        const Points start = points_from_array(points, "points");
        std::map<int, Points> key_map;
        if (!keys.is_none()) {
          if (!py::isinstance<py::dict>(keys)) throw py::type_error("keys must be a dict {frame: (N, 2) points}");
          for (const auto& [frame, value] : keys.cast<py::dict>()) {
            const std::string what = "keys[" + std::string(py::str(frame)) + "]";
            key_map[frame.cast<int>()] = points_from_array(value, what.c_str());
          }
        }
        const TrackSettings s = settings_or_default(settings);
        std::vector<TrackedFrame> tracked;
        {
          py::gil_scoped_release release;
          tracked = track_range(*provider, start_frame, end_frame, start, key_map, closed, s);
        }
        const auto n_frames = static_cast<py::ssize_t>(tracked.size());
        const auto n = static_cast<py::ssize_t>(start.size());
        py::array_t<double> pts({n_frames, n, py::ssize_t{2}});
        py::array_t<double> conf(n_frames);
        py::array_t<bool> outside({n_frames, n});
        auto p = pts.mutable_unchecked<3>();
        auto c = conf.mutable_unchecked<1>();
        auto o = outside.mutable_unchecked<2>();
        for (py::ssize_t f = 0; f < n_frames; ++f) {
          const TrackedFrame& t = tracked[static_cast<size_t>(f)];
          c(f) = t.confidence;
          for (py::ssize_t i = 0; i < n; ++i) {
            p(f, i, 0) = t.points[static_cast<size_t>(i)].x;
            p(f, i, 1) = t.points[static_cast<size_t>(i)].y;
            o(f, i) = t.outside[static_cast<size_t>(i)];
          }
        }
        return py::make_tuple(pts, conf, outside);
      },
      py::arg("frames"), py::arg("start_frame"), py::arg("points"), py::arg("end_frame"), py::arg("keys") = py::none(),
      py::arg("closed") = true, py::arg("settings") = py::none(), R"doc(
Track a contour from `start_frame` to `end_frame` inclusive (end may be before start: backward tracking).

frames: a cmocap.FrameProvider or a list of numpy images. points: (N, 2) contour at start_frame, pixels.
keys: optional {frame: (N, 2)} user key contours inside the range (returned as given; frames between two
keys blend tracking from both). closed: closed or open polyline. settings: cmocap.TrackSettings or None.
Returns (points, confidence, outside): (F, N, 2) float64 with F = |end - start| + 1 frames in tracking order
(the first is start_frame), (F,) confidence in [0, 1], (F, N) bool for points outside the image.
IndexError for frames outside the clip; ValueError for too few points, NaN, wrong shapes, mismatched keys.
The GIL is released while tracking.)doc");

  m.def(
      "track_step",
      [](const py::object& frames, int from_frame, int to_frame, const py::object& points, const py::object& previous,
         bool closed, const py::object& settings) {
        const std::shared_ptr<FrameProvider> provider = frames_from(frames);
        const Points at_from = points_from_array(points, "points");
        const Points before = previous.is_none() ? Points{} : points_from_array(previous, "previous");
        const TrackSettings s = settings_or_default(settings);
        TrackedFrame t;
        {
          py::gil_scoped_release release;
          t = track_step(*provider, from_frame, to_frame, at_from, before, closed, s);
        }
        return py::make_tuple(array_from_points(t.points), t.confidence, flags_array(t.outside));
      },
      py::arg("frames"), py::arg("from_frame"), py::arg("to_frame"), py::arg("points"), py::arg("previous") = py::none(),
      py::arg("closed") = true, py::arg("settings") = py::none(), R"doc(
Track one step: the contour `points` (N, 2) at `from_frame` to `to_frame`, for interactive tracking with
progress and cancelling. `previous` is the contour at the frame before from_frame (in the tracking
direction) or None; it gives a constant-velocity guess when motion prediction finds nothing.
Returns (points (N, 2), confidence float in [0, 1], outside (N,) bool). Errors as in track_contour.)doc");
}

}  // namespace cmocap::py_bind
