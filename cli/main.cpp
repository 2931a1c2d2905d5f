// Entry point: dispatches to subcommands and maps errors to exit codes (docs/cli.md).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <iostream>
#include <new>

#include "cli/commands.hpp"
#include "core/error.hpp"

// jemalloc's options, read at its start (MALLOC_CONF in the environment still overrides them).
// thp:always asks the kernel for transparent huge pages (madvise) for the heap: where THP is
// left to madvise and first touching a page is dear (on the 2-core CI machine, 8.6 us per 4 KiB
// page, 0.25 us per 4 KiB within a huge page), the kaleidoscope's render --method ctm took
// 6 900 page faults and 0.274 s, and takes 2 500 and 0.243 s (rt --spp 4: 0.230 -> 0.206 s;
// mzm at 4096 px 1.45 -> 0.78 s), for about 10 MB more resident memory. docs/cli.md.
extern "C" {
const char* malloc_conf = "thp:always";
}

int main(int argc, char** argv) {
  using namespace catoptric;
  CLI::App app{"catoptric: mirror reflections between spheres, computed directly.\n"
               "Reads scenes in the catoptric-scene/1 format; see docs/ for the methods."};
  app.require_subcommand(1);
  app.set_version_flag("--version", "catoptric 0.1.0");
  std::vector<std::pair<CLI::App*, cli::Action>> commands;
  auto add = [&](cli::Action (*fn)(CLI::App&)) {
    const size_t before = app.get_subcommands({}).size();
    cli::Action act = fn(app);
    commands.emplace_back(app.get_subcommands({})[before], std::move(act));
  };
  add(cli::add_render);
  add(cli::add_validate);
  add(cli::add_build);
  add(cli::add_draw);
  add(cli::add_drivers);
  add(cli::add_info);
  add(cli::add_dump);
  add(cli::add_accuracy);
  add(cli::add_contour);
  add(cli::add_export_pov);
  add(cli::add_bench);
  add(cli::add_import);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kExitOk : kExitBadInput;
  }
  try {
    for (auto& [sub, action] : commands)
      if (sub->parsed()) return action();
    return kExitBadInput;
  } catch (const InputError& e) {
    std::fprintf(stderr, "catoptric: %s\n", e.what());
    return kExitBadInput;
  } catch (const UncertifiedError& e) {
    std::fprintf(stderr, "catoptric: %s\n", e.what());
    return kExitUncertified;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "catoptric: out of memory\n");
    return kExitInternal;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "catoptric: internal error: %s\n", e.what());
    return kExitInternal;
  }
}
