// Python side of the solve area: cameras, anchoring, contour setups, settings, the clip solve and the per-frame
// re-solve, key-frame interpolation, filters and foot contacts. Motions cross as numpy arrays: rotations
// (F, S, 4) [w, x, y, z], root translations (F, 3). Long calls release the GIL.

#include <pybind11/stl.h>

#include <memory>
#include <optional>

#include "bindings.hpp"
#include "cmocap/core/errors.hpp"
#include "cmocap/solve/placement.hpp"
#include "cmocap/solve/pull.hpp"
#include "cmocap/solve/solve.hpp"
#include "ndarray.hpp"

namespace cmocap::py_bind {

namespace py = pybind11;
using namespace cmocap::solve;

namespace {

using RigPtr = std::shared_ptr<RigModel>;

// A contour setup as Python sees it: segment and supersegment references by name, resolved per rig.
struct PyContour {
  ContourSetup setup;
  std::optional<std::string> distal_from;
  std::optional<std::string> ik_supersegment;
};

// Everything a solve needs, kept together so the SolveContext's references stay valid.
struct Solver {
  RigPtr rig;
  Camera camera;
  std::vector<ContourSetup> contours;
  std::unique_ptr<SolveContext> ctx;

  Solver(RigPtr r, Camera cam, const std::vector<PyContour>& setups) : rig(std::move(r)), camera(std::move(cam)) {
    if (!rig) throw InvalidArgument("solver: rig is None");
    for (const PyContour& c : setups) {
      ContourSetup s = c.setup;
      if (c.distal_from) s.distal_from = rig->segment_index(*c.distal_from);
      if (c.ik_supersegment) s.ik_supersegment = rig->supersegment_index(*c.ik_supersegment);
      contours.push_back(std::move(s));
    }
    ctx = std::make_unique<SolveContext>(*rig, camera, contours);
  }
};

std::vector<glm::dmat4> poses_from(const py::handle& obj) {
  const py::array raw = py::array::ensure(obj);
  const bool single = raw && raw.ndim() == 2;
  const auto a = real_array(obj, "poses", single ? std::vector<py::ssize_t>{4, 4} : std::vector<py::ssize_t>{-1, 4, 4});
  const double* d = a.data();
  const size_t n = single ? 1 : static_cast<size_t>(a.shape(0));
  std::vector<glm::dmat4> out(n);
  for (size_t k = 0; k < n; ++k)
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) out[k][c][r] = d[k * 16 + static_cast<size_t>(r * 4 + c)];  // Row-major in numpy.
  return out;
}

Motion motion_from(const py::handle& rotations, const py::handle& translations, int first_frame, const char* what) {
  const auto r = real_array(rotations, what, {-1, -1, 4});
  const auto t = real_array(translations, (std::string(what) + " translations").c_str(), {r.shape(0), 3});
  Motion m(first_frame, static_cast<int>(r.shape(0)), static_cast<int>(r.shape(1)));
  const double* rd = r.data();
  for (size_t i = 0; i < m.rotations.size(); ++i) m.rotations[i] = glm::dquat(rd[4 * i], rd[4 * i + 1], rd[4 * i + 2], rd[4 * i + 3]);
  const double* td = t.data();
  for (size_t f = 0; f < m.root_translations.size(); ++f) m.root_translations[f] = {td[3 * f], td[3 * f + 1], td[3 * f + 2]};
  m.validate_and_normalise(what);
  return m;
}

py::tuple motion_arrays(const Motion& m) {
  py::array_t<double> r({static_cast<py::ssize_t>(m.frame_count), static_cast<py::ssize_t>(m.segment_count), py::ssize_t{4}});
  double* rd = r.mutable_data();
  for (size_t i = 0; i < m.rotations.size(); ++i) {
    rd[4 * i] = m.rotations[i].w, rd[4 * i + 1] = m.rotations[i].x;
    rd[4 * i + 2] = m.rotations[i].y, rd[4 * i + 3] = m.rotations[i].z;
  }
  py::array_t<double> t({static_cast<py::ssize_t>(m.frame_count), py::ssize_t{3}});
  double* td = t.mutable_data();
  for (size_t f = 0; f < m.root_translations.size(); ++f)
    for (int k = 0; k < 3; ++k) td[3 * f + static_cast<size_t>(k)] = m.root_translations[f][k];
  return py::make_tuple(r, t);
}

// Points of one frame: a sequence with one (N_c, 2) array per contour.
FrameContours frame_points_from(const py::handle& obj) {
  FrameContours out;
  const py::sequence seq = py::reinterpret_borrow<py::sequence>(obj);
  for (size_t c = 0; c < seq.size(); ++c) {
    const std::string what = "points[" + std::to_string(c) + "]";
    out.push_back(points_from_array(seq[c], what.c_str()));
  }
  return out;
}

// Points of a clip: a sequence with one (F, N_c, 2) array per contour -> per frame, per contour.
std::vector<FrameContours> clip_points_from(const py::handle& obj) {
  const py::sequence seq = py::reinterpret_borrow<py::sequence>(obj);
  std::vector<FrameContours> frames;
  for (size_t c = 0; c < seq.size(); ++c) {
    const std::string what = "points[" + std::to_string(c) + "]";
    const auto a = real_array(seq[c], what.c_str(), {-1, -1, 2});
    const size_t f_count = static_cast<size_t>(a.shape(0)), n = static_cast<size_t>(a.shape(1));
    if (c == 0) frames.assign(f_count, FrameContours(seq.size()));
    else if (f_count != frames.size())
      throw py::value_error(what + " has " + std::to_string(f_count) + " frames, points[0] has " + std::to_string(frames.size()));
    const double* d = a.data();
    for (size_t f = 0; f < f_count; ++f)
      for (size_t i = 0; i < n; ++i) frames[f][c].push_back({d[(f * n + i) * 2], d[(f * n + i) * 2 + 1]});
  }
  return frames;
}

std::vector<int> candidates_for(const RigModel& rig, const std::optional<std::string>& segment,
                                const std::optional<std::string>& supersegment) {
  if (segment && supersegment) throw InvalidArgument("anchoring: give segment or supersegment, not both");
  if (segment) return anchor_candidates_segment(rig, *segment);
  if (supersegment) return anchor_candidates_supersegment(rig, *supersegment);
  return anchor_candidates_all(rig);
}

py::tuple solve_clip(Solver& s, const std::vector<int>& key_frames, const py::handle& key_rotations,
                     const py::handle& key_translations, int first_frame, const py::handle& points,
                     const SolveSettings& settings) {
  const Motion keys = motion_from(key_rotations, key_translations, 0, "key_rotations");
  const std::vector<FrameContours> frames = clip_points_from(points);
  if (!s.contours.empty() && frames.empty()) throw InvalidArgument("solve: no frames of points");
  Motion out;
  SolveStats stats;
  {
    py::gil_scoped_release release;
    out = solve_motion(*s.ctx, key_frames, keys, first_frame, frames, settings, &stats);
  }
  py::tuple arrays = motion_arrays(out);
  return py::make_tuple(arrays[0], arrays[1], py::array_t<double>(static_cast<py::ssize_t>(stats.rms_px.size()), stats.rms_px.data()));
}

constexpr const char* kSolveDoc = R"doc(
Solves frames [first_frame, first_frame + F) and returns (rotations (F, S, 4) [w, x, y, z], root_translations
(F, 3), rms_px (F,)). key_frames: strictly increasing frame numbers; key_rotations (K, S, 4) and
key_translations (K, 3): the poses set at them (interpolated for the initial motion and the prior; key frames
keep their pose). points: one (F, N_c, 2) array of pixel coordinates per contour, in setup order. Every
returned rotation is within its joint limit. ValueError for bad input (sizes, NaN, unknown names, anchors
made on another rig). Releases the GIL.)doc";

}  // namespace

void bind_solve(py::module_& m) {
  py::enum_<SensorFit>(m, "SensorFit").value("AUTO", SensorFit::Auto).value("HORIZONTAL", SensorFit::Horizontal)
      .value("VERTICAL", SensorFit::Vertical);
  py::enum_<Projection>(m, "Projection").value("PERSPECTIVE", Projection::Perspective)
      .value("ORTHOGRAPHIC", Projection::Orthographic);

  py::class_<Camera>(m, "Camera", R"doc(
A camera matching Blender's: looks down its local -Z with +Y up; poses are camera-to-world 4x4 matrices
(Blender's matrix_world; scale ignored), one for a fixed camera or one per frame (F, 4, 4). Projects world
points to core pixels (x right, y down, (0, 0) the centre of the top-left pixel). resolution is the render size
in pixels after Blender's percentage.)doc")
      .def(py::init([](Projection projection, double focal_length_mm, double ortho_scale, double sensor_width_mm,
                       double sensor_height_mm, SensorFit sensor_fit, double shift_x, double shift_y,
                       std::pair<int, int> resolution, std::pair<double, double> pixel_aspect, const py::handle& poses) {
             CameraIntrinsics c{projection, focal_length_mm, ortho_scale, sensor_width_mm, sensor_height_mm, sensor_fit,
                                shift_x, shift_y, resolution.first, resolution.second, pixel_aspect.first, pixel_aspect.second};
             return Camera(c, poses_from(poses));
           }),
           py::arg("projection") = Projection::Perspective, py::arg("focal_length_mm") = 50.0, py::arg("ortho_scale") = 6.0,
           py::arg("sensor_width_mm") = 36.0, py::arg("sensor_height_mm") = 24.0, py::arg("sensor_fit") = SensorFit::Auto,
           py::arg("shift_x") = 0.0, py::arg("shift_y") = 0.0, py::arg("resolution") = std::pair<int, int>{1920, 1080},
           py::arg("pixel_aspect") = std::pair<double, double>{1.0, 1.0}, py::arg("poses"))
      .def_static("paper_orthographic", &Camera::paper_orthographic, py::arg("width"), py::arg("height"),
                  py::arg("pixels_per_unit"),
                  "The paper's camera: orthographic onto world XY (looking down -Z), world origin at the image centre.")
      .def_property_readonly("pose_count", &Camera::pose_count)
      .def("project", [](const Camera& cam, const py::handle& points, int frame) {
             const auto a = real_array(points, "points", {-1, 3});
             const CameraView v = cam.view(frame);
             std::vector<glm::dvec2> out;
             for (py::ssize_t i = 0; i < a.shape(0); ++i)
               out.push_back(v.project({a.data()[3 * i], a.data()[3 * i + 1], a.data()[3 * i + 2]}));
             return array_from_points(out);
           }, py::arg("points"), py::arg("frame") = 0, "(N, 3) world points -> (N, 2) pixels at `frame`.");

  py::class_<ContourAnchors>(m, "Anchors", R"doc(
The anchors of one contour made in one anchor frame: per vertex, the segment index and the position in that
segment's local frame (paper 5.1); for outline anchors (side +1 or -1, 0 = a fixed anchor) the height `along`
the segment where the anchor follows the segment's outline. Made by anchor_contour, or rebuilt from stored
arrays with the rig.)doc")
      .def(py::init([](const RigPtr& rig, int frame, const py::handle& segments, const py::handle& local,
                       const py::handle& sides, const py::handle& along) {
             const auto seg = real_array(segments, "segments", {-1});
             const auto loc = real_array(local, "local", {seg.shape(0), 3});
             if (sides.is_none() != along.is_none()) throw py::value_error("give both sides and along, or neither");
             std::vector<double> side_of(static_cast<size_t>(seg.shape(0)), 0.0), along_of(side_of);
             if (!sides.is_none()) {
               const auto sd = real_array(sides, "sides", {seg.shape(0)});
               const auto al = real_array(along, "along", {seg.shape(0)});
               side_of.assign(sd.data(), sd.data() + sd.shape(0));
               along_of.assign(al.data(), al.data() + al.shape(0));
             }
             ContourAnchors a;
             a.frame = frame;
             a.rig = rig_signature(*rig);
             for (py::ssize_t i = 0; i < seg.shape(0); ++i) {
               const double s = seg.data()[i];
               if (s != std::floor(s) || s < 0 || s >= rig->segment_count())
                 throw py::value_error("segments[" + std::to_string(i) + "] is not a segment index of the rig");
               Anchor an;
               an.segment = static_cast<int>(s);
               an.local = {loc.data()[3 * i], loc.data()[3 * i + 1], loc.data()[3 * i + 2]};
               const double side = side_of[static_cast<size_t>(i)];
               if (side != 0.0 && side != 1.0 && side != -1.0)
                 throw py::value_error("sides[" + std::to_string(i) + "] must be -1, 0 or +1");
               if (side != 0.0) {
                 an.kind = AnchorKind::Outline;
                 an.side = static_cast<int>(side);
                 an.along = along_of[static_cast<size_t>(i)];
               }
               a.points.push_back(an);
             }
             return a;
           }), py::arg("rig"), py::arg("frame"), py::arg("segments"), py::arg("local"), py::arg("sides") = py::none(),
           py::arg("along") = py::none())
      .def_readonly("frame", &ContourAnchors::frame)
      .def_property_readonly("segments", [](const ContourAnchors& a) {
        std::vector<int> s;
        for (const auto& p : a.points) s.push_back(p.segment);
        return py::array_t<int>(static_cast<py::ssize_t>(s.size()), s.data());
      })
      .def_property_readonly("local", [](const ContourAnchors& a) {
        py::array_t<double> out({static_cast<py::ssize_t>(a.points.size()), py::ssize_t{3}});
        for (size_t i = 0; i < a.points.size(); ++i)
          for (int k = 0; k < 3; ++k) out.mutable_data()[3 * i + static_cast<size_t>(k)] = a.points[i].local[k];
        return out;
      })
      .def_property_readonly("sides", [](const ContourAnchors& a) {
        std::vector<int> s;
        for (const auto& p : a.points) s.push_back(p.kind == AnchorKind::Outline ? p.side : 0);
        return py::array_t<int>(static_cast<py::ssize_t>(s.size()), s.data());
      })
      .def_property_readonly("along", [](const ContourAnchors& a) {
        std::vector<double> s;
        for (const auto& p : a.points) s.push_back(p.kind == AnchorKind::Outline ? p.along : 0.0);
        return py::array_t<double>(static_cast<py::ssize_t>(s.size()), s.data());
      })
      .def("__len__", [](const ContourAnchors& a) { return a.points.size(); });

  py::enum_<AnchorDepth>(m, "AnchorDepth").value("AXIS", AnchorDepth::Axis).value("SURFACE", AnchorDepth::Surface)
      .value("OUTLINE", AnchorDepth::Outline);
  m.def("anchor_contour", [](const RigPtr& rig, const Pose& pose, const Camera& camera, int frame, const py::handle& points,
                             const std::optional<std::string>& segment, const std::optional<std::string>& supersegment,
                             AnchorDepth depth) {
          return anchor_contour(*rig, pose, camera, frame, points_from_array(points, "points"),
                                candidates_for(*rig, segment, supersegment), depth);
        }, py::arg("rig"), py::arg("pose"), py::arg("camera"), py::arg("frame"), py::arg("points"),
        py::arg("segment") = py::none(), py::arg("supersegment") = py::none(), py::arg("depth") = AnchorDepth::Outline, R"doc(
Anchors contour `points` (N, 2) in `frame`, where the rig is aligned in `pose`: each vertex goes to the nearest
projected segment axis among all segments, one supersegment's or one segment's, on its viewing ray at the
depth of that axis (AXIS, the paper's rule) or where the ray meets the segment's body surface (SURFACE); or
(OUTLINE) to the nearest point of that segment's outline, which then follows the outline as the body turns:
the choice for contours that track the body's edge (segments without shape fall back to AXIS).)doc");

  py::enum_<PullType>(m, "PullType").value("TRANSLATION", PullType::Translation).value("IMAGE_PLANE", PullType::ImagePlane)
      .value("EULER_X", PullType::EulerX).value("EULER_Y", PullType::EulerY).value("EULER_Z", PullType::EulerZ)
      .value("OUT_OF_PLANE", PullType::OutOfPlane);
  py::enum_<PullScope>(m, "PullScope").value("OWN", PullScope::Own).value("SUPERSEGMENT", PullScope::Supersegment)
      .value("DISTAL", PullScope::Distal);
  py::class_<PyContour>(m, "ContourSetup", "How one contour pulls the rig, with its anchors (one set per anchor frame).")
      .def(py::init([](const std::vector<ContourAnchors>& anchors, PullType pull, PullScope scope,
                       std::optional<std::string> distal_from, std::optional<std::string> ik_supersegment, double weight,
                       std::string name) {
             PyContour c;
             c.setup.anchors = anchors;
             c.setup.pull = pull;
             c.setup.scope = scope;
             c.setup.weight = weight;
             c.setup.name = std::move(name);
             c.distal_from = std::move(distal_from);
             c.ik_supersegment = std::move(ik_supersegment);
             return c;
           }), py::arg("anchors"), py::arg("pull") = PullType::ImagePlane, py::arg("scope") = PullScope::Own,
           py::arg("distal_from") = py::none(), py::arg("ik_supersegment") = py::none(), py::arg("weight") = 1.0,
           py::arg("name") = "")
      .def_property_readonly("name", [](const PyContour& c) { return c.setup.name; })
      .def_property_readonly("pull", [](const PyContour& c) { return c.setup.pull; })
      .def_property_readonly("scope", [](const PyContour& c) { return c.setup.scope; });

  py::enum_<SolveMethod>(m, "SolveMethod").value("INTERPOLATION", SolveMethod::Interpolation).value("PULL", SolveMethod::Pull)
      .value("LEAST_SQUARES", SolveMethod::LeastSquares);
  py::enum_<RobustLoss>(m, "RobustLoss").value("NONE", RobustLoss::None).value("HUBER", RobustLoss::Huber)
      .value("CAUCHY", RobustLoss::Cauchy);
  py::enum_<KeyInterpolation>(m, "KeyInterpolation").value("LINEAR", KeyInterpolation::Linear)
      .value("SMOOTH", KeyInterpolation::Smooth);
  py::enum_<FilterKind>(m, "FilterKind").value("GAUSSIAN", FilterKind::Gaussian).value("BUTTERWORTH", FilterKind::Butterworth);

  py::class_<PullSettings>(m, "PullSettings").def(py::init<>())
      .def_readwrite("max_sweeps", &PullSettings::max_sweeps).def_readwrite("tolerance_px", &PullSettings::tolerance_px);
  py::class_<LeastSquaresSettings>(m, "LeastSquaresSettings").def(py::init<>())
      .def_readwrite("max_iterations", &LeastSquaresSettings::max_iterations)
      .def_readwrite("prior_weight", &LeastSquaresSettings::prior_weight)
      .def_readwrite("translation_prior_weight", &LeastSquaresSettings::translation_prior_weight)
      .def_readwrite("depth_prior_weight", &LeastSquaresSettings::depth_prior_weight)
      .def_readwrite("smoothness_weight", &LeastSquaresSettings::smoothness_weight)
      .def_readwrite("loss", &LeastSquaresSettings::loss).def_readwrite("loss_scale_px", &LeastSquaresSettings::loss_scale_px)
      .def_readwrite("tolerance", &LeastSquaresSettings::tolerance)
      .def_readwrite("solve_root_translation", &LeastSquaresSettings::solve_root_translation)
      .def_readwrite("distribute_supersegments", &LeastSquaresSettings::distribute_supersegments)
      .def_readwrite("adapt_prior_to_noise", &LeastSquaresSettings::adapt_prior_to_noise)
      .def_readwrite("prior_deviation_rad", &LeastSquaresSettings::prior_deviation_rad)
      .def_readwrite("min_adapted_weight", &LeastSquaresSettings::min_adapted_weight);
  py::class_<FilterSettings>(m, "FilterSettings").def(py::init<>())
      .def_readwrite("kind", &FilterSettings::kind).def_readwrite("sigma_frames", &FilterSettings::sigma_frames)
      .def_readwrite("cutoff", &FilterSettings::cutoff).def_readwrite("rotations", &FilterSettings::rotations)
      .def_readwrite("root_translation", &FilterSettings::root_translation);
  py::class_<FootContactSettings>(m, "FootContactSettings").def(py::init<>())
      .def_readwrite("enabled", &FootContactSettings::enabled).def_readwrite("feet", &FootContactSettings::feet)
      .def_readwrite("ground_height", &FootContactSettings::ground_height)
      .def_readwrite("height_tolerance", &FootContactSettings::height_tolerance)
      .def_readwrite("speed_tolerance", &FootContactSettings::speed_tolerance)
      .def_readwrite("min_frames", &FootContactSettings::min_frames);
  py::class_<SolveSettings>(m, "SolveSettings", "Solve settings; nested settings are copies: assign them back after editing.")
      .def(py::init<>())
      .def_readwrite("method", &SolveSettings::method).def_readwrite("interpolation", &SolveSettings::interpolation)
      .def_readwrite("pull", &SolveSettings::pull).def_readwrite("least_squares", &SolveSettings::least_squares)
      .def_readwrite("filter", &SolveSettings::filter).def_readwrite("filter_settings", &SolveSettings::filter_settings)
      .def_readwrite("foot_contact", &SolveSettings::foot_contact);

  py::class_<Solver>(m, "Solver", R"doc(
A rig, a camera and the contour setups, validated once (ValueError for anchors made on another rig, unknown
names, bad indices); solve_motion solves a clip, solve_frame re-solves one frame from a warm start.)doc")
      .def(py::init([](const RigPtr& rig, const Camera& camera, const std::vector<PyContour>& contours) {
             return std::make_unique<Solver>(rig, camera, contours);
           }), py::arg("rig"), py::arg("camera"), py::arg("contours"))
      .def("solve_motion", &solve_clip, py::arg("key_frames"), py::arg("key_rotations"), py::arg("key_translations"),
           py::arg("first_frame"), py::arg("points"), py::arg("settings") = SolveSettings{}, kSolveDoc)
      .def("solve_frame", [](Solver& s, int frame, const py::handle& points, const Pose& start, const Pose& prior,
                             const std::optional<Pose>& previous, const SolveSettings& settings) {
             const FrameContours p = frame_points_from(points);
             double rms = 0.0;
             Pose out;
             {
               py::gil_scoped_release release;
               out = solve_frame(*s.ctx, frame, p, start, prior, previous ? &*previous : nullptr, settings, &rms);
             }
             return py::make_tuple(out, rms);
           }, py::arg("frame"), py::arg("points"), py::arg("start"), py::arg("prior"), py::arg("previous") = py::none(),
           py::arg("settings") = SolveSettings{}, R"doc(
Re-solves one frame from `start` (its current pose) with `prior` (the key-frame interpolation there) and
`previous` (a neighbouring solved frame, or None); points: one (N_c, 2) array per contour. Returns
(Pose, rms_px). Releases the GIL.)doc")
      .def("anchor_rms", [](Solver& s, int frame, const py::handle& points, const Pose& pose) {
             return anchor_rms_px(*s.ctx, frame, frame_points_from(points), pose);
           }, py::arg("frame"), py::arg("points"), py::arg("pose"), "RMS px between contour points and projected anchors.")
      .def("project_anchors", [](Solver& s, int frame, const Pose& pose) {
             check_pose(*s.rig, pose);
             py::list out;
             for (const auto& pts : project_anchors(*s.ctx, frame, pose)) out.append(array_from_points(pts));
             return out;
           }, py::arg("frame"), py::arg("pose"),
           "The anchors of `frame` projected in `pose`: one (N_c, 2) pixel array per contour (outline anchors on the outline).");

  m.def("solve_motion", [](const RigPtr& rig, const Camera& camera, const std::vector<PyContour>& contours,
                           const std::vector<int>& key_frames, const py::handle& key_rotations, const py::handle& key_translations,
                           int first_frame, const py::handle& points, const SolveSettings& settings) {
          Solver s(rig, camera, contours);
          return solve_clip(s, key_frames, key_rotations, key_translations, first_frame, points, settings);
        }, py::arg("rig"), py::arg("camera"), py::arg("contours"), py::arg("key_frames"), py::arg("key_rotations"),
        py::arg("key_translations"), py::arg("first_frame"), py::arg("points"), py::arg("settings") = SolveSettings{},
        (std::string("The kinematic solve's entry point (Solver(rig, camera, contours).solve_motion).") + kSolveDoc).c_str());

  m.def("interpolate_key_frames", [](const std::vector<int>& key_frames, const py::handle& key_rotations,
                                     const py::handle& key_translations, int first_frame, int frame_count, KeyInterpolation mode) {
          return motion_arrays(interpolate_key_frames(key_frames, motion_from(key_rotations, key_translations, 0, "key_rotations"),
                                                      first_frame, frame_count, mode));
        }, py::arg("key_frames"), py::arg("key_rotations"), py::arg("key_translations"), py::arg("first_frame"),
        py::arg("frame_count"), py::arg("mode") = KeyInterpolation::Smooth,
        "Key poses (K, S, 4), (K, 3) at key_frames -> (rotations (F, S, 4), translations (F, 3)).");
  m.def("filter_motion", [](const py::handle& rotations, const py::handle& translations, const FilterSettings& settings) {
          Motion mo = motion_from(rotations, translations, 0, "rotations");
          filter_motion(mo, settings);
          return motion_arrays(mo);
        }, py::arg("rotations"), py::arg("translations"), py::arg("settings"),
        "Zero-phase filtering of (F, S, 4) rotations and (F, 3) translations; returns filtered copies.");
  m.def("clean_up_foot_contacts", [](const RigPtr& rig, const py::handle& rotations, const py::handle& translations,
                                     const FootContactSettings& settings) {
          Motion mo = motion_from(rotations, translations, 0, "rotations");
          const int contacts = clean_up_foot_contacts(*rig, mo, settings);
          py::tuple arrays = motion_arrays(mo);
          return py::make_tuple(arrays[0], arrays[1], contacts);
        }, py::arg("rig"), py::arg("rotations"), py::arg("translations"), py::arg("settings"),
        "Holds planted feet on the ground plane by IK; returns (rotations, translations, contact_count).");
}

}  // namespace cmocap::py_bind
