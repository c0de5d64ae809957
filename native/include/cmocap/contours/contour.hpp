#pragma once
// Contours: open or closed polylines of points in core image coordinates (pixels, x right, y down).

#include <glm/vec2.hpp>
#include <vector>

namespace cmocap {

using Points = std::vector<glm::dvec2>;

// Smallest number of points a contour may have: 2 for an open polyline, 3 for a closed one.
int min_points(bool closed);

// Throws InvalidArgument naming `what` when there are too few points or a coordinate is NaN/infinite.
void validate_contour(const Points& points, bool closed, const char* what = "contour");

// Length of the polyline (including the closing segment when closed).
double arc_length(const Points& points, bool closed);

// Cumulative arc length at each point (first is 0); with closed, one more entry: the full perimeter.
std::vector<double> cumulative_arc_length(const Points& points, bool closed);

// `count` points spaced evenly by arc length along the polyline. An open contour keeps both ends; a closed
// one starts at its first point. Throws InvalidArgument for too few points or a count below min_points.
Points resample_by_arc_length(const Points& points, bool closed, int count);

// Points at the given shares of the polyline's arc length (each in [0, 1], increasing; for a closed one from
// its first point round to it). Throws InvalidArgument for too few points.
Points resample_at(const Points& points, bool closed, const std::vector<double>& shares);

// Each point's share of the polyline's arc length from its first point: 0 .. 1 (open), 0 .. < 1 (closed);
// all 0 for a polyline of length 0.
std::vector<double> arc_shares(const Points& points, bool closed);

// Unit normals at each point, the direction of the turned tangent (tangent (tx, ty) -> normal (-ty, tx)).
// For a closed contour with positive signed_area (clockwise on screen, y down) the normal points inward.
Points normals(const Points& points, bool closed);

// Shoelace area in image coordinates; positive when the points run clockwise on screen (y down).
double signed_area(const Points& points);

// Whether the closed polygon `points` is simple: no two of its non-adjacent edges cross (touching counts).
bool is_simple(const Points& points);

// The smallest and largest x and y of the points (both (0, 0) for none).
struct Bounds {
  glm::dvec2 lo, hi;
};
Bounds bounding_box(const Points& points);

}  // namespace cmocap
