#pragma once
// Keys drawn the other way round, put back in the contour's direction.

#include "cmocap/contours/contour.hpp"

namespace cmocap {

// `key` (a later version of the contour `reference`, as many points: the contour tracked into the key's frame)
// run the same way as reference: when it runs the other way (closed: its area's sign differs, and where
// either is tangled its shape, centred and scaled like reference's, also fits clearly better numbered
// backwards; open: its ends, centred, much nearer reference's other ends) its points are numbered backwards: open from its last; closed from the
// point that fits reference's first best, since a key drawn the other way was drawn anew. Tracking never
// numbers a contour that way, and tracking from one to the other point by point would cross every point
// over. A key that only starts at another point is left as it is: that is also what a user sliding the points
// along the outline gives, and tracking hands over to it gradually.
Points directed_like(const Points& key, const Points& reference, bool closed);

}  // namespace cmocap
