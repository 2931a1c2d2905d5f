// The bench's pictures against their references, once every child has run.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "report/bench_suite.hpp"

namespace catoptric::bench {

// Sets diff (or a note saying why not) on every successful run that has a reference picture.
void compare_with_references(std::vector<BenchRun>& runs);

// POV-Ray's one ray per pixel against the reference method's (rt) at the accuracy size, by scene: the converter's
// exactness.
std::map<std::string, ImageDiff> pov_against_rt(const std::vector<BenchRun>& runs);

}  // namespace catoptric::bench
