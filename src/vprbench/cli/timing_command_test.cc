// `vprbench timing` through the real binary: a plain dot technique and hog on a tiny dataset (tiny map sizes, so
// it runs in a second), the record it leaves, an earlier timing.json refused without --force, and bad input.
#include <fstream>

#include <signal.h>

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

// SIGTERM while the second technique is timed records the first (complete: false) and exits 143; --resume then
// times only the second, and the record holds what an uninterrupted one holds, the measured times left out.
TEST(TimingCommand, InterruptedTimingRecordsWhatCompletedAndResumes) {
  testing::TempDir dir;
  // Two precomputed techniques timed as plain dot products of 1024 floats against a map of a million: each takes
  // seconds, streaming 4 GB per repeat through a 64 MiB block, so the signal lands while the second is timed.
  const auto command = [&](const fs::path& to) {
    return "timing --technique precomputed:" + (dir.path() / "a.npy").string() +
           ",name=A --technique precomputed:" + (dir.path() / "b.npy").string() +
           ",name=B --dims 1024 --dtype float32 --map-sizes 1000,1000000 --repeats 5 --block-mb 64 --no-report --out " +
           to.string();
  };
  const auto out = dir.path() / "out";
  const pid_t pid = testing::spawn_cli(command(out), dir.path() / "interrupted.err");
  const int status = testing::interrupt_when(
      pid,
      [&] {
        return fs::exists(out / "timing.json") && results::read_timing_json(out / "timing.json").runs.size() == 1;
      },
      SIGTERM);
  const std::string err = testing::read_text(dir.path() / "interrupted.err");
  ASSERT_EQ(status, 128 + SIGTERM) << err;
  EXPECT_NE(err.find("timing --resume"), std::string::npos) << err;
  const auto partial = results::read_timing_json(out / "timing.json");
  EXPECT_FALSE(partial.complete);
  ASSERT_EQ(partial.runs.size(), 1u);

  const auto resumed = run_cli(command(out) + " --resume", dir.path());
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  EXPECT_EQ(resumed.err.find("[1/2]"), std::string::npos) << "A must not be timed again:\n" << resumed.err;
  const auto whole_dir = dir.path() / "whole";
  ASSERT_EQ(run_cli(command(whole_dir), dir.path()).status, 0);
  const auto facts = [](const results::TimingDocument& doc) {
    std::string out = doc.complete ? "complete" : "incomplete";
    for (const auto& run : doc.runs) {
      // Appended piece by piece: GCC 12 gives a false -Wstringop-overflow on "literal" + std::string temporaries.
      out.append("\n").append(run.technique).append(" ").append(run.spec).append(" ");
      out.append(std::to_string(run.dims)).append(" ").append(run.dtype).append(":");
      for (const auto& p : run.points)
        out.append(" ")
            .append(std::to_string(p.z))
            .append("/")
            .append(std::to_string(p.distinct))
            .append("/")
            .append(std::to_string(p.real));
    }
    return out;
  };
  EXPECT_EQ(facts(results::read_timing_json(out / "timing.json")),
            facts(results::read_timing_json(whole_dir / "timing.json")));
}

}  // namespace
}  // namespace vprbench
