#pragma once
// A folder written whole or not at all: the writer fills the hidden folder ".<OUT>.partial-<pid>" beside OUT
// and moves it into place when complete; if it never gets there (an error, a signal), the folder is removed.
// The folder counterpart of atomic_file.h, for `vprbench make-dataset` and `vprbench convert`.
#include <filesystem>
#include <string>

namespace vprbench {

// `p` without a trailing separator ("out/" -> "out"), so that the partial folder lands beside it, not in it.
std::filesystem::path folder_without_trailing_slash(std::filesystem::path p);

// Refuses an OUT that would mix or lose something: a file, or a folder with anything in it, unless `force` and
// it holds `marker` (the file an earlier run of the same command wrote there). The messages after "OUT: " are the
// caller's: `not_empty` when it is not empty and not forced, `no_marker` when forced but the marker is missing.
void check_replaceable_out(const std::filesystem::path& out, bool force, const std::string& marker,
                           const std::string& not_empty, const std::string& no_marker);

class PartialFolder {
 public:
  // `what` names the contents in errors ("set", "conversion"). Throws vprbench::Error when the folder cannot
  // be created.
  PartialFolder(const std::filesystem::path& out, std::string what);
  ~PartialFolder();
  PartialFolder(const PartialFolder&) = delete;
  PartialFolder& operator=(const PartialFolder&) = delete;

  const std::filesystem::path& path() const { return path_; }
  // Replaces whatever `out` holds with the finished folder. Throws vprbench::Error naming `out`.
  void move_to(const std::filesystem::path& out);

 private:
  std::filesystem::path path_;
  std::string what_;
  bool moved_ = false;
};

}  // namespace vprbench
