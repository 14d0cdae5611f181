// The light-count debug view as a picture: counts mapped to colours, for PNG output and the viewer.
#pragma once

#include "lightpack/image_io.hpp"

namespace lightpack {

/// Maps channel R of `counts` (lights evaluated per pixel) to a ramp from black (0) through
/// blue, green and yellow to red (`maxCount` or more). Linear values: a PNG shows them as sRGB.
Image heatMap(const Image& counts, float maxCount);

/// The largest R value in `counts`.
float maxCount(const Image& counts);

}  // namespace lightpack
