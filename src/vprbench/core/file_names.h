#pragma once
// Names of datasets and techniques become file names and HTML anchors: one safe alphabet, one place.
#include <set>
#include <string>
#include <vector>

namespace vprbench {

// Keeps [A-Za-z0-9_-] and turns every other byte into '_' (so "." and ".." can never name a folder);
// "unnamed" for an empty name.
std::string file_safe_name(const std::string& name);

// Hands out file-safe names that are unique after sanitising: "x y" and "x_y" become "x_y" and "x_y_2".
class UniqueFileNames {
 public:
  std::string claim(const std::string& name);

 private:
  std::set<std::string> used_;
};

// Display names unique within a run, in order: a repeated name gets "-2", "-3", ... ("HOG", "HOG-2").
std::vector<std::string> unique_display_names(const std::vector<std::string>& names);

}  // namespace vprbench
