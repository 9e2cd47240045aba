#pragma once
// Helpers for tests only (header-only, not part of the library's API).
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <random>
#include <string>

#include "vprbench/core/error.h"

namespace vprbench::testing {

// The read-only `shared/` folder beside the checkout (real datasets, reference outputs, models), or the
// folder named by $VPRBENCH_SHARED. Empty when absent: tests that need it GTEST_SKIP() with the reason.
inline std::optional<std::filesystem::path> shared_dir() {
  if (const char* env = std::getenv("VPRBENCH_SHARED"); env && *env) {
    if (std::filesystem::is_directory(env)) return std::filesystem::path(env);
    return std::nullopt;
  }
#ifdef VPRBENCH_SOURCE_DIR
  const auto beside = std::filesystem::path(VPRBENCH_SOURCE_DIR) / ".." / "shared";
  if (std::filesystem::is_directory(beside)) return std::filesystem::weakly_canonical(beside);
#endif
  return std::nullopt;
}

// Skips the current test, visibly, when shared/ (or a path inside it) is missing.
#define VPRBENCH_REQUIRE_SHARED(var, relative)                                                 \
  const auto var##_root = ::vprbench::testing::shared_dir();                                   \
  if (!var##_root) GTEST_SKIP() << "shared/ folder not found (set VPRBENCH_SHARED); skipping"; \
  const std::filesystem::path var = *var##_root / (relative);                                  \
  if (!std::filesystem::exists(var)) GTEST_SKIP() << var.string() << " not found; skipping"

// A fresh temporary folder removed at the end of the test.
class TempDir {
 public:
  TempDir() {
    std::random_device rd;
    path_ = std::filesystem::temp_directory_path() / ("vprbench_test_" + std::to_string(rd()) + std::to_string(rd()));
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

// The vprbench binary the tests run (end-to-end CLI tests).
inline std::string vprbench_binary() {
#ifdef VPRBENCH_BINARY
  return VPRBENCH_BINARY;
#else
  return "build/vprbench";
#endif
}

// The message of the vprbench::Error that fn throws ("" when it throws none).
template <class Fn>
std::string error_of(Fn fn) {
  try {
    fn();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

}  // namespace vprbench::testing
