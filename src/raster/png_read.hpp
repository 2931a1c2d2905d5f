// Reads a PNG (8 or 16 bits, grey or RGB, with or without alpha; alpha is dropped) into an
// Image of values / maxval, with no gamma curve: the inverse of the raster writer, and the way
// the bench reads the pictures of child renders and of POV-Ray.
#pragma once

#include <string>

#include "raster/pixel_render.hpp"

namespace catoptric {

// Throws InputError naming the file if it cannot be read or is not a PNG.
Image read_png(const std::string& path);

}  // namespace catoptric
