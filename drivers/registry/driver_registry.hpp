// The one table of output drivers (name, extensions, capabilities, summary, draw): adding a
// driver is its own folder plus one row in driver_registry.cpp (docs/driver-writers.md).
#pragma once

#include <string>
#include <vector>

#include "driver.hpp"

namespace catoptric::drivers {

const std::vector<DriverInfo>& driver_registry();
const DriverInfo* find_driver(const std::string& name);
// The default driver for an output path's extension, or nullptr.
const DriverInfo* driver_for_path(const std::string& path);

}  // namespace catoptric::drivers
