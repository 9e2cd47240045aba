// `vprbench formats` through the real binary: every dataset layout, ground-truth format and variation-set
// layout of the tables, in table order, with its description and what it looks for.
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "vprbench/dataset/dataset_layouts.h"
#include "vprbench/dataset/ground_truth_formats.h"
#include "vprbench/dataset/variations/variation_layouts.h"
#include "vprbench/testing/test_support.h"

namespace vprbench {
namespace {

// What `command` prints on stdout; its exit status in `status`.
std::string stdout_of(const std::string& command, int& status) {
  std::string text;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return text;
  char buffer[4096];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof(buffer), pipe)) > 0;) text.append(buffer, n);
  status = pclose(pipe);
  return text;
}

TEST(FormatsCommand, ListsEveryLayoutAndGroundTruthFormatInTableOrder) {
  int status = -1;
  const std::string text = stdout_of(testing::vprbench_binary() + " formats", status);
  ASSERT_EQ(status, 0) << text;

  std::size_t at = text.find("Dataset layouts");
  ASSERT_NE(at, std::string::npos) << text;
  for (const auto& layout : dataset_layouts()) {
    at = text.find(layout.name + "\n    " + layout.description + "\n    looks for: " + layout.looks_for + "\n", at);
    ASSERT_NE(at, std::string::npos) << layout.name << " missing or out of order in:\n" << text;
  }
  at = text.find("Ground-truth formats", at);
  ASSERT_NE(at, std::string::npos) << text;
  EXPECT_NE(text.find("ground_truth_new.npy, ground_truth.csv", at), std::string::npos) << text;
  for (const auto& format : ground_truth_formats()) {
    at = text.find(format.name + "\n    " + format.description + "\n    files: " + format.file_names.front(), at);
    ASSERT_NE(at, std::string::npos) << format.name << " missing or out of order in:\n" << text;
  }
  at = text.find("Variation-set layouts", at);
  ASSERT_NE(at, std::string::npos) << text;
  for (const auto& layout : variation_layouts()) {
    at = text.find(layout.name + "\n    " + layout.description + "\n    looks for: " + layout.looks_for + "\n", at);
    ASSERT_NE(at, std::string::npos) << layout.name << " missing or out of order in:\n" << text;
  }
}

}  // namespace
}  // namespace vprbench
