#pragma once
// Keys drawn the other way round, put back in the contour's direction.

#include "cmocap/contours/contour.hpp"

namespace cmocap {

// `key` (a later version of the contour `reference`, as many points: the contour tracked into the key's frame)
// numbered as reference is. When it runs the other way (closed: its area's sign differs, and where either is
// tangled its shape, centred and scaled like reference's, also fits clearly better numbered backwards; open:
// its ends, centred, much nearer reference's other ends) its points are numbered backwards: open from its
// last; closed from the point that fits reference's first best, since a key drawn the other way was drawn
// anew. Tracking never numbers a contour that way, and tracking from one to the other point by point would
// cross every point over. A closed key running reference's way but clearly fitting better numbered from a
// point at least an eighth of the way round (drawn anew from another start) is numbered from there too:
// tracked as given, every point would slide round the outline to another part of the subject. Points slid a
// little along the outline (a user's correction) are left as they are.
Points directed_like(const Points& key, const Points& reference, bool closed);

}  // namespace cmocap
