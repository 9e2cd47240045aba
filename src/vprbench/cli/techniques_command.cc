#include <cstdio>

#include "vprbench/cli/commands.h"
#include "vprbench/technique/registry.h"

namespace vprbench::cli {

void add_techniques_command(CLI::App& app, std::vector<std::pair<CLI::App*, Action>>& actions) {
  auto* sub = app.add_subcommand("techniques", "List the techniques, their parameters and defaults");
  actions.emplace_back(sub, [] {
    for (const auto& entry : technique_registry()) {
      std::printf("%s\n    %s\n", entry.name.c_str(), entry.summary.c_str());
      for (const auto& p : technique_parameters(entry))
        std::printf("    %-14s default %-10s %s\n", p.key.c_str(),
                    p.default_value.empty() ? "-" : p.default_value.c_str(), p.help.c_str());
    }
    return 0;
  });
}

}  // namespace vprbench::cli
