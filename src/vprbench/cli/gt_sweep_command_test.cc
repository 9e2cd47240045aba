// `vprbench gt-sweep` through the real binary: a small ground-truth-only dataset, bad input refused with one
// clear line, and corridor with precomputed techniques checked against facts the sweep did not compute: a plain
// eval's results.json, and corridor's ground truth being the diagonal band of +-2 frames.
#include <algorithm>
#include <fstream>
#include <sstream>

#include <signal.h>
#include <sys/stat.h>

#include <gtest/gtest.h>

#include "vprbench/io/npy.h"
#include "vprbench/results/gt_sweep_csv.h"
#include "vprbench/results/gt_sweep_json.h"
#include "vprbench/results/metric_table.h"
#include "vprbench/results/results_json.h"
#include "vprbench/testing/cli_support.h"
#include "vprbench/testing/test_support.h"

namespace vprbench {
namespace {

namespace fs = std::filesystem;
using testing::CliResult;
using testing::run_cli;
using testing::TempDir;
using testing::write_text;

// A dataset of ground truth alone (q -> q for q < n) and a precomputed q x r similarity matrix, diagonal best.
fs::path gt_only_dataset(const fs::path& root, int n) { return testing::make_dataset(root, n, false); }

void expect_one_line(const CliResult& r, int status, const std::string& needle) {
  EXPECT_EQ(r.status, status) << r.err;
  EXPECT_NE(r.err.find(needle), std::string::npos) << r.err;
  // A usage error (2) gets CLI11's "Run with --help" line too.
  if (status == 1) {
    EXPECT_LE(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
}

TEST(GtSweepCommand, SmallDatasetWritesJsonCsvAndReport) {
  TempDir dir;
  const fs::path dataset = gt_only_dataset(dir.path() / "d", 6);
  const fs::path scores = testing::write_scores(dir.path() / "s.npy", 6, 6);
  const fs::path out = dir.path() / "out";
  const std::string args = "gt-sweep --dataset " + dataset.string() + " --technique precomputed:" + scores.string() +
                           " --technique precomputed:" + scores.string() + " --tolerance 0..2,4 --swap --out " +
                           out.string();
  const CliResult r = run_cli(args, dir.path());
  ASSERT_EQ(r.status, 0) << r.err;
  const auto doc = results::read_gt_sweep_json(out / "gt_sweep.json");
  EXPECT_EQ(doc.tolerances, (std::vector<int>{0, 1, 2, 4}));
  ASSERT_EQ(doc.orientations.size(), 2u);
  ASSERT_EQ(doc.techniques.size(), 2u);
  EXPECT_NE(doc.techniques[0].name, doc.techniques[1].name);  // made unique, like an eval's
  EXPECT_EQ(doc.num_refs, 6u);                                // learnt from the scores
  EXPECT_NE(doc.command.find("gt-sweep"), std::string::npos);
  // The first tolerance has none before it: "changed vs previous" is null there (and for the given ground truth),
  // a boolean from the second on.
  const auto raw = nlohmann::json::parse(testing::read_text(out / "gt_sweep.json"));
  const auto& levels = raw["orientations"][0]["levels"];
  EXPECT_TRUE(levels[0]["stability"]["top_changed_vs_previous"].is_null()) << levels[0].dump();
  EXPECT_TRUE(levels[1]["stability"]["top_changed_vs_previous"].is_null()) << levels[1].dump();
  EXPECT_TRUE(levels[2]["stability"]["top_changed_vs_previous"].is_boolean()) << levels[2].dump();
  // The scores' diagonal is every query's best: R@1 is 1 at every tolerance, in both orientations.
  for (const auto& o : doc.orientations)
    for (const auto& level : o.levels) EXPECT_EQ(level.scores[0].values.at(1).value, 1.0) << o.name;
  // Two identical techniques tie everywhere: tau-b is undefined and says why; both are top.
  EXPECT_FALSE(doc.orientations[0].levels[1].stability.tau_b.value);
  EXPECT_EQ(doc.orientations[0].levels[1].stability.top.size(), 2u);
  EXPECT_EQ(results::read_gt_sweep_csv(out / "gt_sweep.csv").size(), 2u * 5u * 2u);
  std::ifstream html(out / "report.html");
  std::stringstream text;
  text << html.rdbuf();
  EXPECT_NE(text.str().find("id=\"gt-sweep\""), std::string::npos);
  EXPECT_TRUE(fs::exists(out / "figures" / "gt_sweep_auc_pr.png"));
  EXPECT_TRUE(fs::exists(out / "figures" / "gt_sweep_auc_pr.svg"));

  // A second sweep into the same folder is refused, then allowed with --force.
  expect_one_line(run_cli(args, dir.path()), 1, "gt_sweep.json: a ground-truth sweep is already there; use --force");
  EXPECT_EQ(run_cli(args + " --force --no-report", dir.path()).status, 0);
}

TEST(GtSweepCommand, BadInputIsRefusedWithOneLine) {
  TempDir dir;
  const fs::path dataset = gt_only_dataset(dir.path() / "d", 4);
  const fs::path scores = testing::write_scores(dir.path() / "s.npy", 4, 4);
  const std::string base = "gt-sweep --dataset " + dataset.string() + " --technique precomputed:" + scores.string() +
                           " --out " + (dir.path() / "out").string();
  const auto reversed = run_cli(base + " --tolerance 5..2", dir.path());
  expect_one_line(reversed, 2, "--tolerance: '5..2': the range 5..2 starts after");
  // The flag is named once (CLI11 puts it in front of the parser's message).
  EXPECT_EQ(reversed.err.find("--tolerance"), reversed.err.rfind("--tolerance")) << reversed.err;
  expect_one_line(run_cli(base + " --tolerance x", dir.path()), 2, "'x' is not a whole number");
  expect_one_line(run_cli(base + " --tolerance 1,1", dir.path()), 2, "1 is listed twice");
  expect_one_line(run_cli(base + " --centre middle", dir.path()), 2, "--centre");
  expect_one_line(run_cli("gt-sweep --dataset " + (dir.path() / "none").string() +
                              " --technique precomputed:" + scores.string() + " --out " + (dir.path() / "o2").string(),
                          dir.path()),
                  1, (dir.path() / "none").string() + ": no such dataset folder (--dataset)");
  expect_one_line(run_cli("gt-sweep --technique precomputed:" + scores.string() + " --out o", dir.path()), 2,
                  "--dataset is required");
  EXPECT_FALSE(fs::exists(dir.path() / "out"));

  // 4 queries against 6 refs: the diagonal has no meaning; --centre given works.
  const fs::path wide = testing::write_scores(dir.path() / "wide.npy", 4, 6);
  const std::string wide_args =
      "gt-sweep --dataset " + dataset.string() + " --technique precomputed:" + wide.string() + " --out ";
  expect_one_line(run_cli(wide_args + (dir.path() / "w1").string(), dir.path()), 1,
                  "--centre diagonal: the dataset has 4 queries but 6 references");
  EXPECT_NE(run_cli(wide_args + (dir.path() / "w2").string(), dir.path()).err.find("use --centre given"),
            std::string::npos);
  EXPECT_EQ(run_cli(wide_args + (dir.path() / "w3").string() + " --centre given --swap", dir.path()).status, 0);
  // With images the map size is known at once: refused before anything is evaluated or written.
  const fs::path images = testing::make_dataset(dir.path() / "img", 3);
  fs::remove(images / "ref" / "2.png");
  // (The dataset's loader warns first that query 2's ref is gone.)
  const CliResult refused = run_cli(
      "gt-sweep --dataset " + images.string() + " --technique hog --out " + (dir.path() / "w4").string(), dir.path());
  EXPECT_EQ(refused.status, 1);
  EXPECT_NE(refused.err.find("3 queries but 2 references"), std::string::npos) << refused.err;
  EXPECT_FALSE(fs::exists(dir.path() / "w4" / "gt_sweep.json"));
}

// ---- corridor ----

constexpr const char* kCorridorTechniques[] = {"HOG", "CoHOG", "NetVLAD"};

std::string corridor_techniques(const fs::path& precomputed) {
  std::string s;
  for (const char* t : kCorridorTechniques) s.append(" --technique precomputed:").append((precomputed / t).string());
  return s;
}

void expect_same_scores(const results::GtSweepScores& a, const results::GtSweepScores& b, const std::string& what) {
  ASSERT_EQ(a.values.size(), b.values.size()) << what;
  for (std::size_t m = 0; m < a.values.size(); ++m) EXPECT_EQ(a.values[m].value, b.values[m].value) << what << " " << m;
}

TEST(GtSweepCorridor, GivenGroundTruthMatchesAPlainEvalAndTheDiagonalBand) {
  VPRBENCH_REQUIRE_SHARED(corridor, "datasets/corridor");
  VPRBENCH_REQUIRE_SHARED(precomputed, "reference_outputs/vprbench_precomputed/corridor");
  TempDir dir;
  const fs::path out = dir.path() / "out";
  const std::string techniques = corridor_techniques(precomputed);
  ASSERT_EQ(
      run_cli("eval --dataset " + corridor.string() + techniques + " --no-report --out " + out.string(), dir.path())
          .status,
      0);
  // Beside the eval's results, in the same folder.
  const CliResult given = run_cli("gt-sweep --dataset " + corridor.string() + techniques +
                                      " --centre given --tolerance 0..1 --no-report --out " + out.string(),
                                  dir.path());
  ASSERT_EQ(given.status, 0) << given.err;
  const auto results = results::read_results_json(out / "results.json");
  const auto sweep = results::read_gt_sweep_json(out / "gt_sweep.json");
  ASSERT_EQ(sweep.techniques.size(), 3u);
  const auto& o = sweep.orientations.at(0);
  ASSERT_EQ(o.levels.size(), 3u);
  for (std::size_t t = 0; t < 3; ++t) {
    const auto* run = results.find("corridor", sweep.techniques[t].name);
    ASSERT_NE(run, nullptr) << sweep.techniques[t].name;
    results::GtSweepScores eval;
    for (const auto& metric : sweep.metrics) eval.values.push_back(results::column_of(metric).get(*run));
    ASSERT_TRUE(eval.values.at(0).value);
    expect_same_scores(o.levels[0].scores[t], eval, "given vs eval: " + sweep.techniques[t].name);
    // Widening by 0 frames is the given ground truth.
    expect_same_scores(o.levels[1].scores[t], eval, "given k = 0 vs eval: " + sweep.techniques[t].name);
  }
  EXPECT_EQ(o.levels[0].gt_pairs, o.levels[1].gt_pairs);
  EXPECT_GT(o.levels[2].gt_pairs, o.levels[1].gt_pairs);

  // corridor's ground truth, read here from its CSV, is the band |r - q| <= 2: the diagonal sweep at k = 2 must
  // equal the given ground truth, in both orientations (the band is its own inverse).
  std::ifstream csv(corridor / "ground_truth.csv");
  std::string line;
  std::getline(csv, line);
  int rows = 0;
  bool band = true;
  while (std::getline(csv, line)) {
    std::istringstream in(line);
    int q = 0;
    char comma = 0;
    in >> q >> comma;
    std::vector<int> refs, want;
    for (int r; in >> r;) refs.push_back(r);
    for (int r = std::max(0, q - 2); r <= std::min(110, q + 2); ++r) want.push_back(r);
    band = band && refs == want;
    ++rows;
  }
  ASSERT_EQ(rows, 111);
  ASSERT_TRUE(band) << "corridor's ground truth is no longer the +-2 band; this test's oracle needs updating";
  const fs::path diagonal_out = dir.path() / "diagonal";
  const CliResult diagonal =
      run_cli("gt-sweep --dataset " + corridor.string() + techniques +
                  " --centre diagonal --tolerance 2,0 --swap --no-report --out " + diagonal_out.string(),
              dir.path());
  ASSERT_EQ(diagonal.status, 0) << diagonal.err;
  const auto d = results::read_gt_sweep_json(diagonal_out / "gt_sweep.json");
  ASSERT_EQ(d.orientations.size(), 2u);
  for (const auto& orientation : d.orientations) {
    ASSERT_EQ(orientation.levels.at(1).tolerance, 2);
    EXPECT_EQ(orientation.levels[1].gt_pairs, orientation.levels[0].gt_pairs);
    EXPECT_EQ(orientation.levels[2].gt_pairs, 111u);  // k = 0: the diagonal alone
    for (std::size_t t = 0; t < 3; ++t)
      expect_same_scores(orientation.levels[1].scores[t], orientation.levels[0].scores[t],
                         orientation.name + " k = 2 vs given: " + d.techniques[t].name);
    // A band of 2 frames is at least as lenient as the diagonal alone.
    for (std::size_t t = 0; t < 3; ++t)
      EXPECT_GE(*orientation.levels[1].scores[t].values.at(1).value,
                *orientation.levels[2].scores[t].values.at(1).value);
  }
  // The original orientation's given row equals the eval too.
  for (std::size_t t = 0; t < 3; ++t)
    expect_same_scores(d.orientations[0].levels[0].scores[t], o.levels[0].scores[t], "diagonal run, given row");
}

// Soft ground truth reaches gt-sweep through the dataset flags (here on loose --database/--queries folders):
// refs at 0, 10, 20, 30 m, queries at 1 and 21 m; positives within 5 m (ref 0; ref 2), soft within 15 m (ref 1;
// refs 1 and 3). Query 0's best score is ref 1 (soft: passed over, its next is ref 2, wrong); query 1's best is
// ref 3 (soft: its next is ref 2, right). R@1 = 1/2 with the soft refs, 0 without.
TEST(GtSweepCommand, SoftRefsOfTheDatasetFlagsCountNeitherWay) {
  TempDir dir;
  const fs::path db = dir.path() / "set" / "db", q = dir.path() / "set" / "q";
  for (const char* e : {"400000", "400010", "400020", "400030"})
    write_text(db / (std::string("@") + e + ".00@5000000.00@.jpg"), "");
  for (const char* e : {"400001", "400021"}) write_text(q / (std::string("@") + e + ".00@5000000.00@.jpg"), "");
  const double values[] = {0.1, 0.9, 0.2, 0.0, 0.0, 0.1, 0.5, 0.8};
  write_npy(dir.path() / "s.npy", values, {2, 4});
  const auto r1_given = [&](const std::string& extra) {
    const fs::path out = dir.path() / "out";
    const CliResult r = run_cli("gt-sweep --database " + db.string() + " --queries " + q.string() +
                                    " --technique precomputed:" + (dir.path() / "s.npy").string() +
                                    " --positive-radius 5 --centre given --tolerance 0 --no-report --force --out " +
                                    out.string() + " " + extra,
                                dir.path());
    EXPECT_EQ(r.status, 0) << r.err;
    return results::read_gt_sweep_json(out / "gt_sweep.json").orientations.at(0).levels.at(0).scores.at(0).values.at(1);
  };
  EXPECT_DOUBLE_EQ(*r1_given("").value, 0.0);
  EXPECT_DOUBLE_EQ(*r1_given("--soft-radius 15").value, 0.5);
}

// SIGTERM while the second technique runs records the first (complete: false) and exits 143; --resume then
// sweeps only the others and writes what an uninterrupted sweep writes, byte for byte but for the provenance.
TEST(GtSweepCommand, InterruptedSweepRecordsWhatCompletedAndResumes) {
  TempDir dir;
  const fs::path dataset = gt_only_dataset(dir.path() / "d", 6);
  const fs::path a = testing::write_scores(dir.path() / "a.npy", 6, 6);
  const fs::path c = testing::write_scores(dir.path() / "c.npy", 6, 6, 7, 2.0);
  // The second technique reads a FIFO, so the sweep waits there, mid-run, until it is signalled.
  const fs::path b = dir.path() / "b.npy";
  ASSERT_EQ(::mkfifo(b.c_str(), 0644), 0);
  const auto command = [&](const fs::path& out) {
    return "gt-sweep --dataset " + dataset.string() + " --technique precomputed:" + a.string() +
           ",name=A --technique precomputed:" + b.string() + ",name=B --technique precomputed:" + c.string() +
           ",name=C --tolerance 0..2 --swap --no-report --out " + out.string();
  };
  const fs::path out = dir.path() / "out";
  const pid_t pid = testing::spawn_cli(command(out), dir.path() / "interrupted.err");
  const int status = testing::interrupt_when(
      pid,
      [&] {
        return fs::exists(out / "gt_sweep.json") &&
               results::read_gt_sweep_json(out / "gt_sweep.json").techniques.size() == 1;
      },
      SIGTERM);
  const std::string err = testing::read_text(dir.path() / "interrupted.err");
  ASSERT_EQ(status, 128 + SIGTERM) << err;
  EXPECT_NE(err.find("gt-sweep --resume"), std::string::npos) << err;
  const auto partial = results::read_gt_sweep_json(out / "gt_sweep.json");
  EXPECT_FALSE(partial.complete);
  ASSERT_EQ(partial.techniques.size(), 1u);
  EXPECT_EQ(partial.techniques[0].name, "A");

  fs::remove(b);
  testing::write_scores(b, 6, 6, 12, 3.0);
  const CliResult resumed = run_cli(command(out) + " --resume", dir.path());
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  EXPECT_EQ(resumed.err.find("[1/3]"), std::string::npos) << "A must not run again:\n" << resumed.err;
  EXPECT_NE(resumed.err.find("[2/3]"), std::string::npos) << resumed.err;
  const CliResult again = run_cli(command(out) + " --resume", dir.path());
  EXPECT_EQ(again.status, 1);
  EXPECT_NE(again.err.find("complete; nothing to resume"), std::string::npos) << again.err;

  const fs::path whole = dir.path() / "whole";
  ASSERT_EQ(run_cli(command(whole), dir.path()).status, 0);
  const auto comparable = [](const fs::path& file) {
    nlohmann::json j = nlohmann::json::parse(testing::read_text(file));
    for (const char* key : {"created_utc", "command", "machine"}) j.erase(key);
    return j.dump(1);
  };
  EXPECT_EQ(comparable(out / "gt_sweep.json"), comparable(whole / "gt_sweep.json"));
  EXPECT_EQ(testing::read_text(out / "gt_sweep.csv"), testing::read_text(whole / "gt_sweep.csv"));
  EXPECT_TRUE(results::read_gt_sweep_json(out / "gt_sweep.json").complete);
}

}  // namespace
}  // namespace vprbench
