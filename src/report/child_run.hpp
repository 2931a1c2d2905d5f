// Runs measurements as child processes, so that each one's peak memory is its own: fork/exec,
// stdout and stderr to files, a wall-clock limit, and wait4's resource usage of that child.
// Several children may run at once (ChildPool); each is still measured alone.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace catoptric::bench {

struct ChildSpec {
  std::vector<std::string> argv;  // argv[0] is the program (a path, or a name looked up in PATH)
  std::string stdout_path = "/dev/null";
  std::string stderr_path = "/dev/null";
  double timeout_s = 0;  // 0: none
};

struct ChildResult {
  bool started = false;    // exec succeeded (false: the program could not be run)
  bool timed_out = false;  // killed at the limit
  int exit_code = -1;      // when it exited normally
  int signal = 0;          // when a signal ended it
  double wall_s = 0;       // from fork to exit
  double cpu_s = 0;        // user + system time of the child
  long max_rss_kb = 0;     // peak resident set of the child (ru_maxrss)
  bool ok() const { return started && !timed_out && signal == 0 && exit_code == 0; }
  std::string status() const;  // "ok", "exit 2", "signal 11", "timeout after 120 s", ...
};

// Runs up to `jobs` children at a time; run() returns the results in the order of `specs`.
// `on_done(index, result)` is called as each finishes (progress reporting).
std::vector<ChildResult> run_children(const std::vector<ChildSpec>& specs, int jobs,
                                      void (*on_done)(void* ctx, size_t index,
                                                      const ChildResult& result) = nullptr,
                                      void* ctx = nullptr);

// From now on SIGINT and SIGTERM make run_children kill its children, reap them and throw
// Interrupted (so the caller's clean-up runs) instead of ending the process at once.
struct Interrupted : std::runtime_error {
  Interrupted() : std::runtime_error("interrupted") {}
};
void stop_children_on_signals();

// Runs one child and waits for it.
ChildResult run_child(const ChildSpec& spec);

// Whether `program` is found in PATH (or is an executable path).
bool program_available(const std::string& program);

// The path of the running executable (/proc/self/exe).
std::string self_executable();

}  // namespace catoptric::bench
