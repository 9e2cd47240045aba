#pragma once
// What `vprbench invariance` asks for (pipeline/invariance.h runs it).
#include <filesystem>
#include <string>
#include <vector>

#include "vprbench/pipeline/run_options.h"

namespace vprbench {

struct InvarianceCommandOptions : RunOptions {
  std::vector<std::filesystem::path> datasets;  // variation-set folders
  std::string layout;                           // forced layout name; empty = detected per folder
  std::vector<std::string> techniques;          // spec strings; image techniques only

  // Throws vprbench::Error naming the first bad option (no technique, no set, a set folder that is not there, a
  // bad thread count or pixel cap).
  void check() const;
};

}  // namespace vprbench
