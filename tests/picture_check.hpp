// CLI picture checks: a picture file the catoptric binary wrote, decoded by netpbm (a
// third-party reader), against the independent oracle's picture of the same scene file at the
// same size (8 x 8 samples per pixel).
#pragma once

#include <string>

#include "oracle/oracle_trace.hpp"

namespace catoptric::test {

// The bar check of the decoded picture against the oracle; a failure is recorded (and the
// returned check fails the bar) when the file cannot be decoded as an RGB picture.
oracle::BarCheck picture_against_oracle(const std::string& picture, const std::string& scene_path);

}  // namespace catoptric::test
