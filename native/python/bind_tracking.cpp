#include <pybind11/functional.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <exception>
#include <mutex>
#include <opencv2/core/utility.hpp>

#include "bindings.hpp"
#include "cmocap/contours/propagate.hpp"
#include "cmocap/core/errors.hpp"
#include "cmocap/tracking/frame_tracker.hpp"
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

// A Python progress callable as TrackProgress: called with the GIL held; None (or no return value) goes on.
// Without one, Ctrl-C is still looked for after every frame, so that a long call stops with
// KeyboardInterrupt instead of when it is done.
TrackProgress progress_from(const py::object& progress) {
  if (progress.is_none())
    return [](long, long) {
      py::gil_scoped_acquire gil;
      if (PyErr_CheckSignals() != 0) throw py::error_already_set();
      return true;
    };
  if (!PyCallable_Check(progress.ptr())) throw py::type_error("progress must be callable: progress(done, total)");
  return [progress](long done, long total) {
    py::gil_scoped_acquire gil;
    const py::object go_on = progress(done, total);
    return go_on.is_none() || go_on.cast<bool>();
  };
}

std::map<int, Points> keys_from(const py::object& keys, const std::string& prefix) {
  std::map<int, Points> key_map;
  if (keys.is_none()) return key_map;
  if (!py::isinstance<py::dict>(keys)) throw py::type_error(prefix + "keys must be a dict {frame: (N, 2) points}");
  for (const auto& [frame, value] : keys.cast<py::dict>()) {
    const std::string what = prefix + "keys[" + std::string(py::str(frame)) + "]";
    key_map[frame.cast<int>()] = points_from_array(value, what.c_str());
  }
  return key_map;
}

// Raises `unread`, the error of a frame that could not be read while tracking, as the binding maps it
// (IndexError, OSError), with what was tracked by then as the exception's `results` attribute.
[[noreturn]] void raise_keeping(const std::exception_ptr& unread, const py::object& results) {
  PyObject* type = PyExc_RuntimeError;
  std::string message;
  try {
    std::rethrow_exception(unread);
  } catch (const OutOfRange& e) {
    type = PyExc_IndexError, message = e.what();
  } catch (const IoError& e) {
    type = PyExc_OSError, message = e.what();
  } catch (const std::exception& e) {
    message = e.what();
  }
  const py::object error = py::reinterpret_borrow<py::object>(type)(message);
  error.attr("results") = results;
  PyErr_SetObject(type, error.ptr());
  throw py::error_already_set();
}

// (points (F, N, 2), confidence (F,), outside (F, N)) of one contour's tracked frames.
py::tuple result_arrays(const std::vector<TrackedFrame>& tracked) {
  const auto n_frames = static_cast<py::ssize_t>(tracked.size());
  const auto n = static_cast<py::ssize_t>(tracked.empty() ? 0 : tracked.front().points.size());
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
}

py::tuple frame_result(const TrackedFrame& t) {
  return py::make_tuple(array_from_points(t.points), t.confidence, flags_array(t.outside));
}

// A contour given as a dict: its fields are checked by name so that a typo is an error, not a default.
py::dict contour_dict(const py::handle& item, size_t k, std::initializer_list<const char*> allowed) {
  const std::string where = "contours[" + std::to_string(k) + "]";
  if (!py::isinstance<py::dict>(item)) throw py::type_error(where + " must be a dict");
  py::dict d = py::reinterpret_borrow<py::dict>(item);
  for (const auto& [name, value] : d) {
    const std::string key = py::str(name);
    if (std::none_of(allowed.begin(), allowed.end(), [&](const char* a) { return key == a; }))
      throw py::value_error(where + ": unknown field '" + key + "'");
  }
  if (!d.contains("points")) throw py::value_error(where + ": needs 'points'");
  return d;
}

template <typename T>
T field_or(const py::dict& d, const char* name, T fallback) {
  return d.contains(name) ? d[name].cast<T>() : fallback;
}

// A contour's "follow": the index of another contour in the list, or None / absent (-1).
int follow_from(const py::dict& d, size_t k) {
  if (!d.contains("follow") || d["follow"].is_none()) return -1;
  const py::object value = d["follow"];
  if (!py::isinstance<py::int_>(value) || py::isinstance<py::bool_>(value))
    throw py::type_error("contours[" + std::to_string(k) + "].follow must be a contour index (int) or None");
  const long index = value.cast<long>();
  if (index < 0) throw py::value_error("contours[" + std::to_string(k) + "].follow must be >= 0 or None");
  return static_cast<int>(index);
}

// The Python FrameTracker: keeps the frames alive and lets one thread at a time use the tracker.
struct PyFrameTracker {
  std::shared_ptr<FrameProvider> frames;
  std::unique_ptr<FrameTracker> tracker;
  std::mutex mutex;
};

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
closed contours (boundary search, or GrabCut in a band), then the snake (`snake_settings`). A value outside what
its field can be (NaN, a negative size, a share above 1) raises ValueError naming it when tracking starts.)doc")
      .def(py::init<>())
      .def_readwrite("working_size", &TrackSettings::working_size,
                     "Longer side of the image the contour is tracked on, px: larger frames are scaled down to it "
                     "and every px setting is in its pixels (0: none scaled down). Default 960.")
      .def_readwrite("min_working_size", &TrackSettings::min_working_size,
                     "Frames whose longer side is shorter are scaled up to it (bilinear) for the tracking, px (0: "
                     "never; their motion prediction works on their own pixels). Default 854, the size the "
                     "defaults were tuned at.")
      .def_readwrite("max_spacing", &TrackSettings::max_spacing,
                     "The farthest apart neighbouring points are tracked, px: farther apart, points are added "
                     "between them for the tracking and the contour's own are returned (0: no limit). Default 0; 8 "
                     "for contours drawn with a few points.")
      .def_readwrite("predict_motion", &TrackSettings::predict_motion,
                     "Predict motion from Lucas-Kanade corners inside (closed) or near (open) the contour. Default True.")
      .def_readwrite("lk_window", &TrackSettings::lk_window, "LK window side, px. Default 11.")
      .def_readwrite("lk_levels", &TrackSettings::lk_levels, "LK pyramid levels. Default 3.")
      .def_readwrite("lk_iterations", &TrackSettings::lk_iterations, "LK iterations per pyramid level at most. Default 10.")
      .def_readwrite("lk_epsilon", &TrackSettings::lk_epsilon,
                     "LK stops on a level once an update moves a corner less than this, px. Default 0.01.")
      .def_readwrite("max_corners", &TrackSettings::max_corners, "Corners tracked per contour. Default 200.")
      .def_readwrite("fb_threshold", &TrackSettings::fb_threshold,
                     "Forward-backward error above which a corner is dropped, px. Default 1.0.")
      .def_readwrite("coarse_match_below", &TrackSettings::coarse_match_below,
                     "Share of the corners checking back below which LK is run again from a coarse match of the "
                     "contour's inside (fast motion). Default 0.3.")
      .def_readwrite("coarse_match_reach", &TrackSettings::coarse_match_reach,
                     "How far that match looks each way, px (0: never). Default 128.")
      .def_readwrite("ransac_threshold", &TrackSettings::ransac_threshold, "RANSAC inlier distance, px. Default 2.0.")
      .def_readwrite("feature_band", &TrackSettings::feature_band,
                     "Open contours: corners are taken this far from the polyline, px. Default 15.")
      .def_readwrite("local_radius", &TrackSettings::local_radius,
                     "Radius of the local per-part motion residual as a fraction of the contour's bounding-box "
                     "diagonal; 0 disables it. Default 0.2.")
      .def_readwrite("local_colours", &TrackSettings::local_colours,
                     "Boundary search: judge each point's colours by the object's colours near its own part of the "
                     "contour (learned at the start or key frame, mixed with the whole object's) instead of the whole "
                     "object's, so that parts of rare colour (a white sock, a dark lower leg) are kept. Default True.")
      .def_readwrite("stretch_colours", &TrackSettings::stretch_colours,
                     "Faded colours: when most pixels near the contour at the start or key frame are within 30 grey "
                     "levels of grey, put every colour up to 8 times further from its grey before it is binned, so "
                     "that object and surroundings do not share the cells along the grey axis. Default True.")
      .def_readwrite("grow_reach", &TrackSettings::grow_reach,
                     "At start and key frames the region grows into neighbouring clearly object-coloured pixels up "
                     "to this far beyond the contour, as a fraction of its bounding-box diagonal; 0 turns it off. "
                     "Default 0.1.")
      .def_readwrite("grow_threshold", &TrackSettings::grow_threshold,
                     "Log-likelihood ratio (nats) by which a pixel's colour must favour the object to be grown into. "
                     "Default 1.0.")
      .def_readwrite("grow_min_area", &TrackSettings::grow_min_area,
                     "Growth smaller than this fraction of the enclosed area leaves the contour as it is. Default 0.01.")
      .def_readwrite("grow_every_frame", &TrackSettings::grow_every_frame,
                     "Grow the same way after every frame's boundary search (with the key's colours). Default True.")
      .def_readwrite("reacquire_ratio", &TrackSettings::reacquire_ratio,
                     "Occluders: when a frame's region keeps less than this share of the area of the contour as it "
                     "was when last as large (moved on by the global motion), the clearly object-coloured parts "
                     "inside that contour are joined back; 0 turns it off. Default 0.8.")
      .def_readwrite("reacquire_frames", &TrackSettings::reacquire_frames,
                     "Frames the remembered contour is kept without a region as large to renew it (moved on by the "
                     "global motion only, it drifts); then the current contour replaces it. 0: no limit. Default 30.")
      .def_readwrite("follow_brightness", &TrackSettings::follow_brightness,
                     "Closed contours with segment: follow each frame's brightness and colour balance, one gain per "
                     "channel against the start or key frame (median ratio of consecutive frames' values, shrunk to "
                     "160 px), and undo them before colours are compared with the key's. Default True.")
      .def_readwrite("segment", &TrackSettings::segment,
                     "Closed contours: refine onto the object by GrabCut in a band. Default True.")
      .def_readwrite("segment_band", &TrackSettings::segment_band, "Half-width of the GrabCut band, px. Default 12.")
      .def_readwrite("grabcut_iterations", &TrackSettings::grabcut_iterations, "GrabCut iterations. Default 2.")
      .def_readwrite("segment_max_pixels", &TrackSettings::segment_max_pixels,
                     "Boxes larger than this are segmented (GrabCut) and grown downscaled to this many pixels; 0 never. "
                     "Default 150000.")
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
      .def_readwrite("search_depth", &TrackSettings::search_depth,
                     "Colour evidence is read up to this far beyond the prediction (and not past the predicted "
                     "region's far side), px; 0: the whole search range. Default 12.")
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
         bool closed, const py::object& settings, const py::object& progress) {
        const std::shared_ptr<FrameProvider> provider = frames_from(frames);
        const Points start = points_from_array(points, "points");
        const std::map<int, Points> key_map = keys_from(keys, "");
        const TrackSettings s = settings_or_default(settings);
        const TrackProgress told = progress_from(progress);
        std::vector<TrackedFrame> tracked;
        std::exception_ptr unread;
        {
          py::gil_scoped_release release;
          tracked = track_range(*provider, start_frame, end_frame, start, key_map, closed, s, told, &unread);
        }
        if (unread) raise_keeping(unread, result_arrays(tracked));
        return result_arrays(tracked);
      },
      py::arg("frames"), py::arg("start_frame"), py::arg("points"), py::arg("end_frame"), py::arg("keys") = py::none(),
      py::arg("closed") = true, py::arg("settings") = py::none(), py::arg("progress") = py::none(), R"doc(
Track a contour from `start_frame` to `end_frame` inclusive (end may be before start: backward tracking).

frames: a cmocap.FrameProvider or a list of numpy images. points: (N, 2) contour at start_frame, pixels.
keys: optional {frame: (N, 2)} user key contours inside the range (returned as given; between two keys the
contour is tracked back from the later one, then forward drawn towards that by closeness in time).
closed: closed or open polyline. settings: cmocap.TrackSettings or None.
progress: optional callable progress(done, total), called after every frame with the contour-frames tracked
so far and in all (frames between keys count twice: tracked back, then forward); returning False stops
tracking there (None or True goes on), and what is returned is what was final by then (while a key that
looks drawn the other way round is checked, by tracking into its frame first, done is 0).
Returns (points, confidence, outside): (F, N, 2) float64 with F = |end - start| + 1 frames in tracking order
(the first is start_frame; fewer when progress stopped it: the start frame and the frames reached),
(F,) confidence in [0, 1], (F, N) bool for points outside the image (tracked ones are returned on its border).
IndexError for frames outside the clip; ValueError for too few points, NaN, wrong shapes, mismatched keys.
A frame that cannot be read while tracking (a movie cut short: IndexError; an unreadable image: OSError)
stops it there: the error is raised with what was tracked by then as its `results` attribute (the tuple
this returns, the frames reached).
The GIL is released while tracking; Ctrl-C raises KeyboardInterrupt after the frame being tracked.)doc");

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
        return frame_result(t);
      },
      py::arg("frames"), py::arg("from_frame"), py::arg("to_frame"), py::arg("points"), py::arg("previous") = py::none(),
      py::arg("closed") = true, py::arg("settings") = py::none(), R"doc(
Track one step: the contour `points` (N, 2) at `from_frame` to `to_frame`, for interactive tracking with
progress and cancelling. `previous` is the contour at the frame before from_frame (in the tracking
direction) or None; it gives a constant-velocity guess when motion prediction finds nothing.
Returns (points (N, 2), confidence float in [0, 1], outside (N,) bool). Errors as in track_contour.)doc");

  m.def(
      "track_contours",
      [](const py::object& frames, const py::sequence& contours, const py::object& progress) {
        const std::shared_ptr<FrameProvider> provider = frames_from(frames);
        if (py::isinstance<py::str>(contours)) throw py::type_error("contours must be a list of dicts");
        std::vector<ContourTrack> jobs;
        for (size_t k = 0; k < contours.size(); ++k) {
          const py::dict d = contour_dict(contours[k], k, {"points", "start_frame", "end_frame", "keys", "closed", "settings", "follow"});
          const std::string prefix = "contours[" + std::to_string(k) + "].";
          if (!d.contains("start_frame") || !d.contains("end_frame"))
            throw py::value_error("contours[" + std::to_string(k) + "]: needs 'start_frame' and 'end_frame'");
          ContourTrack c;
          c.start = d["start_frame"].cast<int>();
          c.end = d["end_frame"].cast<int>();
          c.points = points_from_array(d["points"], (prefix + "points").c_str());
          c.keys = keys_from(d.contains("keys") ? py::object(d["keys"]) : py::none(), prefix);
          c.closed = field_or<bool>(d, "closed", true);
          c.settings = settings_or_default(d.contains("settings") ? py::object(d["settings"]) : py::none());
          c.follow = follow_from(d, k);
          jobs.push_back(std::move(c));
        }
        const TrackProgress told = progress_from(progress);
        std::vector<std::vector<TrackedFrame>> tracked;
        std::exception_ptr unread;
        {
          py::gil_scoped_release release;
          tracked = track_contours(*provider, jobs, told, &unread);
        }
        py::list out;
        for (const auto& t : tracked) out.append(result_arrays(t));
        if (unread) raise_keeping(unread, out);
        return out;
      },
      py::arg("frames"), py::arg("contours"), py::arg("progress") = py::none(), R"doc(
Track several contours of one clip together (the per-frame work is shared, contours run in parallel on
cmocap.get_num_threads() threads). `contours` is a list of dicts with the arguments of track_contour:
{"points": (N, 2), "start_frame": int, "end_frame": int, "keys": {frame: (N, 2)} (optional),
"closed": bool (default True), "settings": TrackSettings (optional), "follow": int (optional)}; each may
have its own range, keys and settings. Returns a list with one (points, confidence, outside) tuple per
contour, exactly what track_contour returns for it alone, except for a follower: "follow": k makes the
contour's motion prediction the motion of contour k (its points carried along by the nearest of k's points),
in every frame k is tracked through, before its own refinement (docs/api.md, "Followers"). Give a piece of an outline (a
leg, the back) the whole outline to follow: the outline's colour models hold it where the piece's own
motion fit slips. Contour k must not follow another. progress: as track_contour's, done and total counting
every contour's frames. Errors as track_contour (raised before any work; a frame not read while tracking
raises with the list this returns, each contour's frames reached, as `results`), ValueError for a missing or
unknown dict field or a bad "follow" (out of range, itself, a follower). The GIL is released while
tracking.)doc");

  py::class_<PyFrameTracker>(m, "FrameTracker", R"doc(
Interactive tracking of several contours, one frame per advance(): results can be shown as they come,
tracking stops when the caller stops calling, and a contour can be corrected (set_points) in between.
Per-frame work is shared by the contours as in track_contours.)doc")
      .def(py::init([](const py::object& frames, int start_frame, int end_frame, const py::sequence& contours) {
             auto t = std::make_unique<PyFrameTracker>();
             t->frames = frames_from(frames);
             if (py::isinstance<py::str>(contours)) throw py::type_error("contours must be a list of dicts");
             std::vector<FrameTracker::Contour> list;
             for (size_t k = 0; k < contours.size(); ++k) {
               const py::dict d = contour_dict(contours[k], k, {"points", "closed", "settings", "follow"});
               const std::string what = "contours[" + std::to_string(k) + "].points";
               list.push_back({points_from_array(d["points"], what.c_str()), field_or<bool>(d, "closed", true),
                               settings_or_default(d.contains("settings") ? py::object(d["settings"]) : py::none()),
                               follow_from(d, k)});
             }
             py::gil_scoped_release release;  // learning the colour models at the start frame takes a while
             t->tracker = std::make_unique<FrameTracker>(*t->frames, start_frame, end_frame, std::move(list));
             return t;
           }),
           py::arg("frames"), py::arg("start_frame"), py::arg("end_frame"), py::arg("contours"), R"doc(
frames: a cmocap.FrameProvider or a list of numpy images. contours: a list of dicts {"points": (N, 2) at
start_frame, "closed": bool (default True), "settings": TrackSettings (optional), "follow": int (optional,
the index of the contour whose motion carries this one, as in track_contours)}. Tracks from start_frame
towards end_frame (before it: backward). IndexError for frames outside the clip, ValueError for bad contours.)doc")
      .def_property_readonly("start_frame", [](const PyFrameTracker& t) { return t.tracker->start(); })
      .def_property_readonly("end_frame", [](const PyFrameTracker& t) { return t.tracker->end(); })
      .def_property_readonly("frame", [](PyFrameTracker& t) {
        const std::lock_guard<std::mutex> lock(t.mutex);
        return t.tracker->frame();
      }, "The frame the contours are at: start_frame, then each frame advanced to.")
      .def_property_readonly("done", [](PyFrameTracker& t) {
        const std::lock_guard<std::mutex> lock(t.mutex);
        return t.tracker->done();
      }, "True once frame == end_frame.")
      .def("__len__", [](const PyFrameTracker& t) { return t.tracker->size(); })
      .def(
          "advance",
          [](PyFrameTracker& t) {
            std::vector<TrackedFrame> step;
            {
              py::gil_scoped_release release;
              const std::lock_guard<std::mutex> lock(t.mutex);
              step = t.tracker->advance();
            }
            py::list out;
            for (const auto& f : step) out.append(frame_result(f));
            return out;
          },
          R"doc(Track every contour into the next frame. Returns one (points (N, 2), confidence, outside (N,))
tuple per contour, in order; the new frame is `frame`. IndexError when done. Releases the GIL.)doc")
      .def(
          "set_points",
          [](PyFrameTracker& t, size_t i, const py::object& points) {
            const Points p = points_from_array(points, "points");
            py::gil_scoped_release release;
            const std::lock_guard<std::mutex> lock(t.mutex);
            t.tracker->set_points(i, p);
          },
          py::arg("index"), py::arg("points"),
          "Replace contour `index` at the current frame (a correction): tracking goes on from it. IndexError for "
          "a bad index, ValueError for bad points or another point count.")
      .def(
          "points",
          [](PyFrameTracker& t, size_t i) {
            const std::lock_guard<std::mutex> lock(t.mutex);
            return array_from_points(t.tracker->points(i));
          },
          py::arg("index"), "Contour `index` at the current frame, (N, 2): where tracking goes on from (points that left the "
          "image where the motion took them, not on its border as advance() returns them).");

  m.def(
      "set_num_threads", [](int n) { cv::setNumThreads(n); }, py::arg("count"),
      "Threads OpenCV (and so the tracker's per-contour parallelism) may use; 0 or 1 runs everything on the "
      "calling thread, a negative count restores the default (all cores). Process-wide.");
  m.def(
      "get_num_threads", [] { return cv::getNumThreads(); }, "Threads OpenCV and the tracker use (see set_num_threads).");
}

}  // namespace cmocap::py_bind
