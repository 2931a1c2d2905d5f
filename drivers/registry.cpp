// The one table of drivers: name, extensions, capabilities, entry point. To add a driver,
// write drivers/<name>/driver_<name>.{hpp,cpp} and add its row here (docs/driver-writers.md).
#include <sstream>

#include "driver.hpp"
#include "io/output_file.hpp"

namespace catoptric::drivers {

const std::vector<DriverInfo>& driver_registry() {
  static const std::vector<DriverInfo> table = {
      // Rows are added by each driver's issue work; see docs/driver-writers.md.
  };
  return table;
}

const DriverInfo* find_driver(const std::string& name) {
  for (const DriverInfo& d : driver_registry())
    if (name == d.name) return &d;
  return nullptr;
}

const DriverInfo* driver_for_path(const std::string& path) {
  const std::string ext = file_extension(path);
  if (ext.empty()) return nullptr;
  for (const DriverInfo& d : driver_registry()) {
    std::istringstream exts(d.extensions);
    for (std::string e; exts >> e;)
      if (e == ext) return &d;  // the first row with the extension is its default driver
  }
  return nullptr;
}

}  // namespace catoptric::drivers
