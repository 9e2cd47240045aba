#include <cstdio>
#include <exception>
#include <string>

#include <CLI/CLI.hpp>

#include "vprbench/cli/commands.h"
#include "vprbench/core/error.h"
#include "vprbench/core/version.h"

int main(int argc, char** argv) {
  CLI::App app{"vprbench: evaluate Visual Place Recognition techniques (VPR-Bench, in C++)"};
  app.set_version_flag("--version", vprbench::kVersion);
  app.require_subcommand(1);
  vprbench::cli::register_commands(app);
  for (int i = 0; i < argc; ++i)
    vprbench::cli::invoked_command_line() += (i ? " " : "") + std::string(i == 0 ? "vprbench" : argv[i]);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  try {
    return vprbench::cli::run_selected();
  } catch (const vprbench::Error& e) {
    std::fprintf(stderr, "vprbench: error: %s\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "vprbench: internal error: %s\n", e.what());
    return 2;
  }
}
