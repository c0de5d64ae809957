#pragma once
// Keys drawn the other way round, put back in the contour's direction.

#include "cmocap/contours/contour.hpp"

namespace cmocap {

// `key` (a later version of the contour `reference`, as many points) run the same way as reference: when it
// runs the other way (closed: its area's sign; open: its ends much nearer reference's other ends, the two
// compared centred on their centroids, so that where it moved does not count) its points are numbered
// backwards: open from its last; closed from the point where its shape (centred and scaled like
// reference's) fits reference's first best, since a key drawn the other way was drawn anew. Points are never
// numbered that way between two versions of a contour by tracking or by moving them, and tracking from one
// to the other point by point would cross them all. A key that only starts at another point is left as it
// is: that is also what a user sliding the points along the outline gives, and tracking hands over to it
// gradually.
Points directed_like(const Points& key, const Points& reference, bool closed);

}  // namespace cmocap
