// The projection of a lat-long probe onto SH at frame rate, by separating rows from columns.
//
// With d' = (d.z, d.x, d.y), a cyclic turn of the probe frame, latitude becomes the polar angle and
// longitude the azimuth, so the basis in d' factors into a Legendre part per row and cos/sin(m lon)
// per column: each row is reduced to 2 bands - 1 weighted column sums (float lanes over blocks of
// columns, each block's sum added in double), the rows are combined with their Legendre terms and
// solid angles in double, and the coefficients are turned back into the probe frame exactly
// (rotation.h). The same pixels and solid angles as forEachTexel, so it agrees with projectTexels.
#pragma once

#include "engine/sh/probe.h"

namespace phantom::sh {

// Throws std::invalid_argument for a layout other than lat-long, a probe under 2x2 or bands
// outside 1..kMaxBands.
ShRgb projectLatLong(const Probe& probe, int bands);

}  // namespace phantom::sh
