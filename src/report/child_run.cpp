#include "report/child_run.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <thread>

namespace catoptric::bench {
namespace {

using Clock = std::chrono::steady_clock;

volatile std::sig_atomic_t g_interrupted = 0;
void on_signal(int) {
  g_interrupted = 1;
}

// Exit code the child uses when exec fails (after fork, before the program runs).
constexpr int kExecFailed = 127;

struct Running {
  size_t index;
  pid_t pid;
  Clock::time_point start;
  double timeout_s;
  bool killed = false;
};

pid_t spawn(const ChildSpec& spec) {
  if (spec.argv.empty()) throw std::invalid_argument("run_child: empty argv");
  std::vector<char*> argv;
  for (const std::string& a : spec.argv) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
  if (pid == 0) {
    // Child: only async-signal-safe calls from here to exec.
    const int out = open(spec.stdout_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int err = open(spec.stderr_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int in = open("/dev/null", O_RDONLY);
    if (out < 0 || err < 0 || in < 0) _exit(kExecFailed);
    dup2(in, 0);
    dup2(out, 1);
    dup2(err, 2);
    setpgid(0, 0);  // its own group: a timeout kills its helpers too
    execvp(argv[0], argv.data());
    _exit(kExecFailed);
  }
  setpgid(pid, pid);
  return pid;
}

ChildResult finish(const Running& r, int status, const rusage& ru) {
  ChildResult res;
  res.wall_s = std::chrono::duration<double>(Clock::now() - r.start).count();
  res.cpu_s = ru.ru_utime.tv_sec + ru.ru_utime.tv_usec * 1e-6 + ru.ru_stime.tv_sec +
              ru.ru_stime.tv_usec * 1e-6;
  res.max_rss_kb = ru.ru_maxrss;
  res.timed_out = r.killed;
  res.started = true;
  if (WIFEXITED(status)) {
    res.exit_code = WEXITSTATUS(status);
    if (res.exit_code == kExecFailed && res.cpu_s < 0.05) res.started = false;
  } else if (WIFSIGNALED(status)) {
    res.signal = WTERMSIG(status);
  }
  return res;
}

}  // namespace

std::string ChildResult::status() const {
  if (!started) return "could not run";
  if (timed_out) return "timeout after " + std::to_string(int(wall_s + 0.5)) + " s";
  if (signal) return "signal " + std::to_string(signal) + (signal == SIGKILL ? " (killed)" : "");
  if (exit_code != 0) return "exit " + std::to_string(exit_code);
  return "ok";
}

std::vector<ChildResult> run_children(const std::vector<ChildSpec>& specs, int jobs,
                                      void (*on_done)(void*, size_t, const ChildResult&),
                                      void* ctx) {
  std::vector<ChildResult> results(specs.size());
  std::vector<Running> running;
  size_t next = 0;
  if (jobs < 1) jobs = 1;
  while (next < specs.size() || !running.empty()) {
    if (g_interrupted) {
      for (const Running& r : running) {
        kill(-r.pid, SIGKILL);
        kill(r.pid, SIGKILL);
        int status = 0;
        waitpid(r.pid, &status, 0);
      }
      throw Interrupted();
    }
    while (next < specs.size() && int(running.size()) < jobs) {
      running.push_back({next, spawn(specs[next]), Clock::now(), specs[next].timeout_s});
      ++next;
    }
    bool reaped = false;
    for (size_t k = 0; k < running.size();) {
      Running& r = running[k];
      int status = 0;
      rusage ru{};
      const pid_t got = wait4(r.pid, &status, WNOHANG, &ru);
      if (got == r.pid) {
        results[r.index] = finish(r, status, ru);
        if (on_done) on_done(ctx, r.index, results[r.index]);
        running.erase(running.begin() + long(k));
        reaped = true;
        continue;
      }
      const double age = std::chrono::duration<double>(Clock::now() - r.start).count();
      if (r.timeout_s > 0 && age > r.timeout_s && !r.killed) {
        kill(-r.pid, SIGKILL);  // the child's own process group
        kill(r.pid, SIGKILL);
        r.killed = true;
      }
      ++k;
    }
    if (!reaped) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return results;
}

ChildResult run_child(const ChildSpec& spec) {
  return run_children({spec}, 1).at(0);
}

void stop_children_on_signals() {
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

bool program_available(const std::string& program) {
  if (program.find('/') != std::string::npos) return access(program.c_str(), X_OK) == 0;
  const char* path = std::getenv("PATH");
  std::string p = path ? path : "/usr/bin:/bin";
  size_t start = 0;
  while (start <= p.size()) {
    const size_t end = p.find(':', start);
    const std::string dir =
        p.substr(start, end == std::string::npos ? std::string::npos : end - start);
    const std::string full = (dir.empty() ? "." : dir) + "/" + program;
    struct stat st;
    if (stat(full.c_str(), &st) == 0 && S_ISREG(st.st_mode) && access(full.c_str(), X_OK) == 0)
      return true;
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return false;
}

std::string self_executable() {
  char buf[4096];
  const ssize_t n = readlink("/proc/self/exe", buf, sizeof buf - 1);
  if (n <= 0) throw std::runtime_error("cannot read /proc/self/exe");
  buf[n] = 0;
  return buf;
}

}  // namespace catoptric::bench
