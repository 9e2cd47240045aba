// InvarianceCommandOptions::check: one clear line for each option that cannot work, before anything runs.
#include "vprbench/pipeline/invariance_options.h"

#include <gtest/gtest.h>

#include "vprbench/core/error.h"
#include "vprbench/testing/cli_support.h"
#include "vprbench/testing/test_support.h"

namespace vprbench {
namespace {

class InvarianceOptionsCheck : public ::testing::Test {
 protected:
  testing::TempDir dir;
  InvarianceCommandOptions good() const {
    InvarianceCommandOptions o;
    o.datasets = {dir.path()};
    o.techniques = {"hog"};
    o.out = dir.path() / "out";
    return o;
  }
  static void expect_error(const InvarianceCommandOptions& o, const std::string& must_contain) {
    try {
      o.check();
      ADD_FAILURE() << "no error; expected: " << must_contain;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(must_contain), std::string::npos) << e.what();
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
    }
  }
};

TEST_F(InvarianceOptionsCheck, GoodOptionsPass) { EXPECT_NO_THROW(good().check()); }

TEST_F(InvarianceOptionsCheck, EachBadOptionIsNamed) {
  auto o = good();
  o.techniques.clear();
  expect_error(o, "give at least one --technique");
  o = good();
  o.datasets.clear();
  expect_error(o, "give at least one --dataset");
  o = good();
  o.out.clear();
  expect_error(o, "give an output folder with --out");
  o = good();
  o.threads = -1;
  expect_error(o, "invariance: --threads must be 0 (all cores) or a positive count, got -1");
  o = good();
  o.images.max_pixels = 0;
  expect_error(o, "--max-image-pixels must be a positive number");
}

TEST_F(InvarianceOptionsCheck, SetFolderMustExist) {
  auto o = good();
  o.datasets.push_back(dir.path() / "absent");
  expect_error(o, (dir.path() / "absent").string() + ": no such variation-set folder");
  o = good();
  testing::write_text(dir.path() / "a-file", "x");
  o.datasets = {dir.path() / "a-file"};
  expect_error(o, "a-file: --dataset is a file, not a variation-set folder");
}

}  // namespace
}  // namespace vprbench
