// `vprbench timing` through the real binary: a plain dot technique and hog on a tiny dataset (tiny map sizes, so
// it runs in a second), the record it leaves, an earlier timing.json refused without --force, and bad input.
#include <fstream>

#include <gtest/gtest.h>

#include "vprbench/results/timing_csv.h"
#include "vprbench/results/timing_json.h"
#include "vprbench/testing/cli_support.h"
#include "vprbench/testing/test_support.h"

namespace vprbench {
namespace {

namespace fs = std::filesystem;
using testing::run_cli;

TEST(TimingCommand, TimesADotTechniqueAndHogAndWritesTheRecord) {
  testing::TempDir dir;
  const auto dataset = testing::make_dataset(dir.path() / "ds", 3);
  const auto out = dir.path() / "out";
  const auto r =
      run_cli("timing --dims 16 --dtype float32 --technique hog:size=32,block=16,stride=8,cell=8 --dataset " +
                  dataset.string() + " --map-sizes 2,10,40 --repeats 3 --block-mb 1 --out " + out.string(),
              dir.path());
  ASSERT_EQ(r.status, 0) << r.err;
  const auto doc = results::read_timing_json(out / "timing.json");
  EXPECT_TRUE(doc.complete);
  EXPECT_EQ(doc.dataset, "ds");
  EXPECT_NE(doc.command.find("vprbench timing"), std::string::npos);
  EXPECT_FALSE(doc.machine.cpu_model.empty());
  EXPECT_FALSE(doc.machine.load_after.empty());
  ASSERT_EQ(doc.runs.size(), 2u);
  const auto& hog = doc.runs[0];
  EXPECT_EQ(hog.technique, "hog");
  EXPECT_TRUE(hog.encode_s && *hog.encode_s > 0);
  EXPECT_EQ(hog.dims, 324u);  // (32 - 16) / 8 + 1 = 3 blocks a side, 2 x 2 cells each, 9 bins
  ASSERT_EQ(hog.points.size(), 3u);
  EXPECT_EQ(hog.points[0].real, 2u);
  EXPECT_EQ(hog.points[2].distinct, 40u);
  EXPECT_EQ(hog.points[2].real, 3u) << "the 3 refs are real, the rest synthetic";
  const auto& dot = doc.runs[1];
  EXPECT_EQ(dot.technique, "dot16-float32");
  EXPECT_FALSE(dot.encode_s);
  EXPECT_EQ(dot.dims, 16u);
  EXPECT_EQ(dot.points[2].real, 0u);
  for (const auto& run : doc.runs)
    for (const auto& p : run.points) EXPECT_EQ(p.samples_s.size(), 3u);
  const auto rows = results::read_timing_csv(out / "timing.csv");
  EXPECT_EQ(rows.size(), 6u);
  EXPECT_TRUE(fs::exists(out / "report.html"));
  EXPECT_TRUE(fs::exists(out / "figures" / "timing_retrieval.png"));

  const auto again = run_cli("timing --dims 16 --dtype float32 --map-sizes 2 --out " + out.string(), dir.path());
  EXPECT_EQ(again.status, 1);
  EXPECT_NE(again.err.find("timing.json: a timing measurement is already there; use --force"), std::string::npos)
      << again.err;
  EXPECT_EQ(
      run_cli("timing --dims 16 --dtype float32 --map-sizes 2 --force --no-report --out " + out.string(), dir.path())
          .status,
      0);
  EXPECT_EQ(results::read_timing_json(out / "timing.json").runs.size(), 1u);
}

TEST(TimingCommand, RefusesBadInputWithOneLine) {
  testing::TempDir dir;
  const std::string out = " --out " + (dir.path() / "out").string();
  const auto expect = [&](const std::string& args, int status, const std::string& message) {
    const auto r = run_cli("timing " + args + out, dir.path());
    EXPECT_EQ(r.status, status) << args << ": " << r.err;
    EXPECT_NE(r.err.find(message), std::string::npos) << args << ": " << r.err;
  };
  expect("--dims 8 --dtype float32 --map-sizes 10,abc", 2, "'abc' is not a whole number");
  expect("--dims 8 --dtype float32 --map-sizes 0", 2, "'0' is not a whole number");
  expect("--dims 8 --dtype float32 --map-sizes 100,10", 1, "--map-sizes must increase, got 100 then 10");
  expect("--dims 8", 2, "--dims requires --dtype");
  expect("--dtype float32", 2, "--dtype requires --dims");
  expect("--dims 8 --dtype int8", 2, "--dtype");
  expect("--technique nosuch", 1, "unknown technique 'nosuch'");
  expect("--technique hog", 1, "give --dataset");
  expect("--technique precomputed:" + (dir.path() / "x.npy").string(), 1, "give --dims and --dtype");
  expect("", 1, "give at least one --technique, or --dims with --dtype");
  EXPECT_FALSE(fs::exists(dir.path() / "out" / "timing.json"));
}

}  // namespace
}  // namespace vprbench
