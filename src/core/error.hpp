// Error kinds and the exit codes they map to (docs/cli.md).
#pragma once

#include <stdexcept>
#include <string>

namespace catoptric {

inline constexpr int kExitOk = 0;
inline constexpr int kExitInternal = 1;  // a bug or a resource failure
inline constexpr int kExitBadInput = 2;  // the user's scene, file or options are wrong
inline constexpr int kExitUncertified = 1;  // a region the build could not certify

// Bad input from the user: a scene, a forest file or a command-line option. The message is
// complete ("file: place: reason") and is printed as it is.
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

// A region that no tracer could certify (region/traced_region.hpp): the build stops rather than
// go on without it. The message names the reflection's string and the reason.
class UncertifiedError : public std::runtime_error {
 public:
  explicit UncertifiedError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace catoptric
