// The console lines and tables of `vprbench invariance`, on the made-up record of testing/invariance_sample.h,
// whose curves are same_i = 1 - fall * i and different_i = 0.2 + 0.01 i (the sums below are worked by hand).
#include "vprbench/pipeline/invariance_console.h"

#include <algorithm>

#include <gtest/gtest.h>

#include "vprbench/testing/invariance_sample.h"

namespace vprbench::pipeline {
namespace {

TEST(InvarianceConsole, LimitText) {
  const auto d = testing::sample_invariance_document();
  // yaw: same 1 - 0.1 i first at or below the top different 0.29 at i = 8, the step of 20 deg.
  EXPECT_EQ(limit_text(d.runs[1].axes[0]), "at yaw_8 (20 deg)");
  EXPECT_EQ(limit_text(d.runs[1].axes[1]), "none");
  auto unlabelled = d.runs[1].axes[0];
  unlabelled.points[8].label.clear();
  EXPECT_EQ(limit_text(unlabelled), "at 20 deg");
}

TEST(InvarianceConsole, RunLine) {
  const auto d = testing::sample_invariance_document();
  // CoHOG on the first set: yaw 10 x 0.8 - 0.11 x 45 = 3.05; exposure 5 x 0.8 - 0.06 x 10 = 3.40;
  // noise (1 + 0.8 + 0.6 + 0.4) - (0.8 + 0.06) = 1.94, never meeting.
  EXPECT_EQ(invariance_run_line(d.runs[1], 2, 4, 1.234),
            "[2/4] corridor-variations x CoHOG: yaw ABC 3.05 of 10, limit at yaw_8 (20 deg); exposure ABC 3.40 of 5, "
            "limit none; noise ABC 1.94 of 4, limit none (1.23 s)");
}

TEST(InvarianceConsole, TablePerSet) {
  const auto d = testing::sample_invariance_document();
  const std::string table = invariance_table(d, "corridor-variations");
  EXPECT_EQ(table.substr(0, table.find('\n')), "corridor-variations (layout.json, 39 images, 1 missing)");
  // Header, then one row per technique x axis: 2 x 3.
  EXPECT_EQ(std::count(table.begin(), table.end(), '\n'), 1 + 1 + 6) << table;
  EXPECT_NE(table.find("technique"), std::string::npos);
  EXPECT_NE(table.find("shoelace"), std::string::npos);            // HOG's axes have one
  EXPECT_NE(table.find("nan of 10"), std::string::npos) << table;  // HOG's yaw holds a NaN
  EXPECT_NE(table.find("3.05 of 10"), std::string::npos) << table;
  EXPECT_NE(table.find("3.25"), std::string::npos) << table;                   // CoHOG's yaw shoelace
  EXPECT_EQ(table.find("viewpoint"), std::string::npos) << table;              // another set's axis
  EXPECT_NE(table.find("at two lines (20 deg)"), std::string::npos) << table;  // a label's line break, flattened

  const std::string other = invariance_table(d, "multilane, \"quoted\"");
  EXPECT_EQ(std::count(other.begin(), other.end(), '\n'), 1 + 1 + 2) << other;
  EXPECT_NE(other.find("viewpoint"), std::string::npos) << other;
}

}  // namespace
}  // namespace vprbench::pipeline
