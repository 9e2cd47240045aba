#pragma once
// What `vprbench invariance` asks for (pipeline/invariance.h runs it).
#include <filesystem>
#include <string>
#include <vector>

#include "vprbench/io/image_io.h"

namespace vprbench {

struct InvarianceCommandOptions {
  std::vector<std::filesystem::path> datasets;  // variation-set folders
  std::string layout;                           // forced layout name; empty = detected per folder
  std::vector<std::string> techniques;          // spec strings; image techniques only
  std::string protocol = "standard";            // "standard" | "vprbench" (core/protocol.h)
  int threads = 0;                              // 0 = all cores
  std::filesystem::path out;
  bool force = false;        // replace an earlier invariance.json / invariance.csv in `out`
  bool write_report = true;  // the report's invariance section (report/invariance_report.h)
  bool show_progress = false;
  ImageReadOptions images;          // --max-image-pixels, --allow-damaged-images
  std::filesystem::path cache_dir;  // --cache DIR: descriptors reused and written (docs/cache.md); empty = none
  std::string command_line;         // recorded as "command"

  // Throws vprbench::Error naming the first bad option (no technique, no set, an unknown protocol, a set
  // folder that is not there, a bad thread count or pixel cap).
  void check() const;
};

}  // namespace vprbench
