#include <cstdio>
#include <exception>
#include <string>

#include <CLI/CLI.hpp>

#include "vprbench/cli/allocator.h"
#include "vprbench/cli/commands.h"
#include "vprbench/core/error.h"
#include "vprbench/core/phase_log.h"
#include "vprbench/core/version.h"

namespace {
constexpr int kUsageError = 2;     // a bad command line
constexpr int kInternalError = 3;  // a bug: please report it

bool is_command(CLI::App& app, const std::string& name) {
  try {
    return app.get_subcommand(name) != nullptr;
  } catch (const CLI::OptionNotFound&) {
    return false;
  }
}
}  // namespace

int main(int argc, char** argv) {
  vprbench::cli::tune_allocator();
  if (vprbench::phase_log_enabled()) {
    std::fprintf(stderr, "vprbench allocator: %s\n", vprbench::cli::allocator_description());
    vprbench::log_phase("start-up (exec to main: dynamic loading, static initialisers; 10 ms ticks)",
                        vprbench::seconds_since_process_start());
  }
  CLI::App app{"vprbench: evaluate Visual Place Recognition techniques (VPR-Bench, in C++)"};
  app.set_version_flag("--version", vprbench::kVersion);
  app.require_subcommand(1);
  vprbench::cli::register_commands(app);
  for (int i = 0; i < argc; ++i)
    vprbench::cli::invoked_command_line() += (i ? " " : "") + std::string(i == 0 ? "vprbench" : argv[i]);
  // CLI11 would answer an unknown command with "A subcommand is required": name it instead.
  if (argc > 1 && argv[1][0] != '-' && !is_command(app, argv[1])) {
    std::string names;
    for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; }))
      names += (names.empty() ? "" : ", ") + sub->get_name();
    std::fprintf(stderr, "vprbench: error: unknown command '%s' (commands: %s; see vprbench --help)\n", argv[1],
                 names.c_str());
    return kUsageError;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version exit 0; every usage error exits 2, as most command-line tools do.
    return app.exit(e) == 0 ? 0 : kUsageError;
  }
  try {
    const vprbench::PhaseTimer phase("command (main to return)");
    return vprbench::cli::run_selected();
  } catch (const vprbench::Error& e) {
    std::fprintf(stderr, "vprbench: error: %s\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "vprbench: internal error: %s\n", e.what());
    return kInternalError;
  }
}
