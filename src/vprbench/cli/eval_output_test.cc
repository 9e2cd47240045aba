// The output folder through the real CLI: unique file names, one writer at a time, interrupted runs that say
// so, --resume and --append, the console and summary tables, top-K predictions, and usage errors.
#include <chrono>
#include <csignal>
#include <fstream>
#include <sstream>
#include <thread>

#include <fcntl.h>
#include <spawn.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "vprbench/io/npy.h"
#include "vprbench/testing/cli_support.h"
#include "vprbench/testing/test_support.h"

extern char** environ;

namespace vprbench {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using testing::run_cli;

json read_json(const fs::path& file) {
  std::ifstream in(file);
  return json::parse(in);
}

std::string slurp(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// A q x r matrix whose best ref for query i is (i + shift) % r.
fs::path write_shifted_scores(const fs::path& file, std::size_t q, std::size_t r, std::size_t shift) {
  std::vector<double> values(q * r, 0.1);
  for (std::size_t i = 0; i < q; ++i) values[i * r + (i + shift) % r] = 0.9;
  write_npy(file, values.data(), {q, r});
  return file;
}

class EvalOutput : public ::testing::Test {
 protected:
  testing::TempDir dir;
  fs::path dataset = testing::make_dataset(dir.path() / "ds", 6, /*with_images=*/false);
  fs::path out = dir.path() / "out";
  fs::path a = write_shifted_scores(dir.path() / "A.npy", 6, 6, 0);
  fs::path b = write_shifted_scores(dir.path() / "B.npy", 6, 6, 1);
  fs::path c = write_shifted_scores(dir.path() / "C.npy", 6, 6, 2);

  std::string eval(const std::string& techniques, const std::string& extra = "") const {
    return "eval --dataset " + dataset.string() + " " + techniques + " --out " + out.string() + " " + extra;
  }
  static std::string technique(const fs::path& scores, const std::string& name) {
    return "--technique 'precomputed:" + scores.string() + ",name=" + name + "'";
  }
};

// names that collide once made file-safe get files of their own, and results.json says which.
TEST_F(EvalOutput, NamesThatCollideAfterSanitisingGetTheirOwnFiles) {
  const auto r =
      run_cli(eval(technique(a, "x y") + " " + technique(b, "x_y"), "--save-scores --no-report"), dir.path());
  ASSERT_EQ(r.status, 0) << r.err;
  const json results = read_json(out / "results.json");
  ASSERT_EQ(results["runs"].size(), 2u);
  const std::string csv0 = results["runs"][0]["per_query_csv"], csv1 = results["runs"][1]["per_query_csv"];
  const std::string npy0 = results["runs"][0]["scores_npy"], npy1 = results["runs"][1]["scores_npy"];
  EXPECT_NE(csv0, csv1);
  EXPECT_NE(npy0, npy1);
  // Each file holds its own technique's answers: A's best ref for query 1 is 1, B's is 2.
  EXPECT_NE(slurp(out / csv0).find("\n1,1,"), std::string::npos) << slurp(out / csv0);
  EXPECT_NE(slurp(out / csv1).find("\n1,2,"), std::string::npos) << slurp(out / csv1);

  // Datasets "a b" and "a_b" likewise.
  const fs::path d1 = testing::make_dataset(dir.path() / "a b", 6, false);
  const fs::path d2 = testing::make_dataset(dir.path() / "a_b", 6, false);
  const fs::path out2 = dir.path() / "out2";
  const auto r2 = run_cli("eval --dataset '" + d1.string() + "' --dataset '" + d2.string() + "' " + technique(a, "A") +
                              " --no-report --out " + out2.string(),
                          dir.path());
  ASSERT_EQ(r2.status, 0) << r2.err;
  const json results2 = read_json(out2 / "results.json");
  ASSERT_EQ(results2["runs"].size(), 2u);
  EXPECT_NE(results2["runs"][0]["per_query_csv"], results2["runs"][1]["per_query_csv"]);
}

// a second run on a folder in use fails at once, naming the holder.
TEST_F(EvalOutput, ASecondWriterIsRefusedNamingTheHolder) {
  fs::create_directories(out);
  const int fd = ::open((out / ".vprbench.lock").c_str(), O_RDWR | O_CREAT, 0644);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::flock(fd, LOCK_EX | LOCK_NB), 0);
  const std::string holder = "4242\nvprbench eval --out somewhere\n";
  ASSERT_EQ(::write(fd, holder.data(), holder.size()), static_cast<ssize_t>(holder.size()));
  const auto start = std::chrono::steady_clock::now();
  const auto r = run_cli(eval(technique(a, "A"), "--no-report"), dir.path());
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ::close(fd);
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_NE(r.err.find("another vprbench run is writing to this folder (PID 4242: vprbench eval --out somewhere)"),
            std::string::npos)
      << r.err;
  EXPECT_LT(seconds, 20) << "must fail at once, not wait";
  EXPECT_FALSE(fs::exists(out / "results.json"));
  // Released: now it runs.
  EXPECT_EQ(run_cli(eval(technique(a, "A"), "--no-report"), dir.path()).status, 0);
}

// without --resume or --append a non-empty folder is refused; --append adds to complete results.
TEST_F(EvalOutput, NonEmptyFolderNeedsResumeOrAppend) {
  ASSERT_EQ(run_cli(eval(technique(a, "A"), "--no-report"), dir.path()).status, 0);
  const auto again = run_cli(eval(technique(a, "A"), "--no-report"), dir.path());
  EXPECT_EQ(again.status, 1);
  EXPECT_NE(again.err.find("not empty"), std::string::npos) << again.err;
  EXPECT_NE(again.err.find("--resume"), std::string::npos) << again.err;
  EXPECT_NE(again.err.find("--append"), std::string::npos) << again.err;
  const auto complete = run_cli(eval(technique(a, "A"), "--no-report --resume"), dir.path());
  EXPECT_EQ(complete.status, 1);
  EXPECT_NE(complete.err.find("complete; use --append"), std::string::npos) << complete.err;

  const auto appended = run_cli(eval(technique(b, "B") + " " + technique(c, "C"), "--no-report --append"), dir.path());
  ASSERT_EQ(appended.status, 0) << appended.err;
  const json results = read_json(out / "results.json");
  ASSERT_EQ(results["runs"].size(), 3u);
  EXPECT_EQ(results["runs"][0]["technique"]["name"], "A");
  EXPECT_EQ(results["runs"][2]["technique"]["name"], "C");
  EXPECT_TRUE(results["complete"].get<bool>());
  // The same name with another spec is refused rather than silently mixed.
  const auto clash = run_cli(eval(technique(b, "A"), "--no-report --append"), dir.path());
  EXPECT_EQ(clash.status, 1);
  EXPECT_NE(clash.err.find("was made with spec"), std::string::npos) << clash.err;
}

// An --append that names a technique the folder already holds does not run it again, and says so in one line;
// the new technique beside it is run.
TEST_F(EvalOutput, AppendOfATechniqueAlreadyThereSaysItIsNotRunAgain) {
  ASSERT_EQ(run_cli(eval(technique(a, "A"), "--no-report"), dir.path()).status, 0);
  const auto appended = run_cli(eval(technique(a, "A") + " " + technique(b, "B"), "--no-report --append"), dir.path());
  ASSERT_EQ(appended.status, 0) << appended.err;
  EXPECT_NE(appended.err.find("vprbench: note: 'A' on 'ds' is already in " + (out / "results.json").string() +
                              " (spec precomputed:" + a.string() + ",name=A); not run again"),
            std::string::npos)
      << appended.err;
  EXPECT_EQ(read_json(out / "results.json")["runs"].size(), 2u);
}

// One technique on a dataset has no pairs to test: the statistics say nothing about it (no warning), and its
// intervals are there.
TEST_F(EvalOutput, OneTechniqueGivesIntervalsAndNoWarning) {
  const auto r = run_cli(eval(technique(a, "A"), "--no-report --bootstrap 50"), dir.path());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err.find("warning"), std::string::npos) << r.err;
  EXPECT_FALSE(read_json(out / "results.json")["runs"][0]["intervals"].empty());
}

// A negative thread count is refused in words a user reads, not as CLI11's range dump.
TEST_F(EvalOutput, NegativeThreadsAreRefusedInWords) {
  for (const char* command : {"eval", "sweep", "gt-sweep", "invariance", "demo"}) {
    SCOPED_TRACE(command);
    const auto r = run_cli(std::string(command) + " --threads -3", dir.path());
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_NE(r.err.find("--threads: must be 0 (all cores) or a positive count, got '-3'"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("1.797"), std::string::npos) << r.err;
  }
}

// Starts `vprbench ARGS...` in the background with stderr to `err`; returns its PID.
pid_t spawn_cli(const std::vector<std::string>& args, const fs::path& err) {
  std::vector<std::string> all{testing::vprbench_binary()};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 2, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  pid_t pid = -1;
  posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  return pid;
}

// Waits until results.json lists `runs` runs (the run then blocks on the next technique's FIFO).
bool wait_for_runs(const fs::path& results_file, std::size_t runs) {
  for (int i = 0; i < 600; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    try {
      if (fs::exists(results_file) && read_json(results_file)["runs"].size() == runs) return true;
    } catch (const std::exception&) {
    }
  }
  return false;
}

// Results with what depends on when and how they were made left out, for byte-for-byte comparison.
json comparable(json results) {
  for (const char* key : {"created_utc", "command", "machine"}) results.erase(key);
  return results;
}

void expect_no_temporary_files(const fs::path& folder) {
  for (const auto& entry : fs::recursive_directory_iterator(folder))
    EXPECT_EQ(entry.path().filename().string().find(".tmp."), std::string::npos) << entry.path();
}

// SIGTERM / SIGINT while the second technique runs records exactly what completed, draws
// the summary and report from it, removes temporary files and exits 143 / 130; --resume then evaluates only
// what is missing and gives what an uninterrupted run gives.
TEST_F(EvalOutput, InterruptedRunsRecordWhatCompletedAndResume) {
  for (const int signal : {SIGTERM, SIGINT}) {
    SCOPED_TRACE(signal == SIGTERM ? "SIGTERM" : "SIGINT");
    fs::remove_all(out);
    // The second technique reads a FIFO, so the run waits there, mid-evaluation, until it is signalled.
    const fs::path fifo = dir.path() / "blocked.npy";
    fs::remove(fifo);
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
    const std::vector<std::string> args{"eval",
                                        "--dataset",
                                        dataset.string(),
                                        "--technique",
                                        "precomputed:" + a.string() + ",name=A",
                                        "--technique",
                                        "precomputed:" + fifo.string() + ",name=B",
                                        "--technique",
                                        "precomputed:" + c.string() + ",name=C",
                                        "--out",
                                        out.string()};
    const pid_t pid = spawn_cli(args, dir.path() / "interrupted.err");
    ASSERT_GT(pid, 0);
    ASSERT_TRUE(wait_for_runs(out / "results.json", 1)) << slurp(dir.path() / "interrupted.err");
    ASSERT_EQ(::kill(pid, signal), 0);
    int status = 0;
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    ASSERT_TRUE(WIFEXITED(status)) << slurp(dir.path() / "interrupted.err");
    EXPECT_EQ(WEXITSTATUS(status), 128 + signal);
    const std::string err = slurp(dir.path() / "interrupted.err");
    EXPECT_NE(err.find("--resume"), std::string::npos) << err;

    const json results = read_json(out / "results.json");
    EXPECT_FALSE(results["complete"].get<bool>());
    ASSERT_EQ(results["runs"].size(), 1u);
    EXPECT_EQ(results["interrupted"]["technique"], "B");
    EXPECT_EQ(results["interrupted"]["signal"], signal == SIGTERM ? "SIGTERM" : "SIGINT");
    const std::string summary = slurp(out / "summary.csv");
    EXPECT_EQ(std::count(summary.begin(), summary.end(), '\n'), 2) << summary;  // header + A
    EXPECT_TRUE(fs::exists(out / "report.html"));
    expect_no_temporary_files(out);

    // The FIFO becomes a file; --resume runs B and C only.
    fs::remove(fifo);
    write_shifted_scores(fifo, 6, 6, 1);
    std::vector<std::string> resume_args = args;
    resume_args.push_back("--resume");
    std::string resume_command;
    for (std::size_t i = 1; i < resume_args.size(); ++i) resume_command += "'" + resume_args[i] + "' ";
    resume_command = resume_args[0] + " " + resume_command;
    const auto resumed = run_cli(resume_command, dir.path());
    ASSERT_EQ(resumed.status, 0) << resumed.err;
    EXPECT_EQ(resumed.err.find("[1/3]"), std::string::npos) << "A must not run again:\n" << resumed.err;
    EXPECT_NE(resumed.err.find("[2/3]"), std::string::npos) << resumed.err;

    // The same command, uninterrupted, in another folder: the same results, byte for byte.
    const fs::path whole = dir.path() / "whole";
    fs::remove_all(whole);
    std::vector<std::string> whole_args = args;
    whole_args.back() = whole.string();
    std::string whole_command = "eval ";
    for (std::size_t i = 1; i < whole_args.size(); ++i) whole_command += "'" + whole_args[i] + "' ";
    ASSERT_EQ(run_cli(whole_command, dir.path()).status, 0);
    EXPECT_EQ(comparable(read_json(out / "results.json")).dump(1),
              comparable(read_json(whole / "results.json")).dump(1));
    EXPECT_EQ(slurp(out / "summary.csv"), slurp(whole / "summary.csv"));
    EXPECT_EQ(slurp(out / "summary_auc_pr.csv"), slurp(whole / "summary_auc_pr.csv"));
    for (const char* t : {"A", "B", "C"})
      EXPECT_EQ(slurp(out / "per_query" / "ds" / (std::string(t) + ".csv")),
                slurp(whole / "per_query" / "ds" / (std::string(t) + ".csv")));
  }
}

// every run prints AUC-PR and R@1/5/10/20 and a final table; summary.csv is tidy and
// the paper's pivot is summary_auc_pr.csv; the per-query CSV holds the top-K refs and scores.
TEST_F(EvalOutput, ConsoleSummaryAndTopK) {
  const auto r = run_cli(eval(technique(a, "A") + " " + technique(b, "B"), "--no-report --top-k 3"), dir.path());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("[1/2] ds x A: AUC-PR 1.0000, R@1 1.0000, R@5 1.0000, R@10 —, R@20 —"), std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("dataset  technique  AUC-PR"), std::string::npos) << r.err;
  const std::string summary = slurp(out / "summary.csv");
  EXPECT_EQ(summary.rfind("dataset,technique,protocol,auc_pr,", 0), 0u) << summary;
  EXPECT_EQ(std::count(summary.begin(), summary.end(), '\n'), 3) << summary;
  EXPECT_EQ(slurp(out / "summary_auc_pr.csv").rfind("dataset,A,B\nds,", 0), 0u);
  std::ifstream csv(out / "per_query" / "ds" / "B.csv");
  std::string header, first;
  std::getline(csv, header);
  std::getline(csv, first);
  EXPECT_EQ(header, "query,top1_ref,score,correct,ground_truth,top_refs,top_scores,ground_truth_ranks");
  // B's best ref for query 0 is 1, so its ground-truth ref 0 ranks second (rank 1).
  EXPECT_EQ(first, "0,1,0.90000000000000002,0,0,1 0 2,0.90000000000000002 0.10000000000000001 0.10000000000000001,1");
}

// pandas loads results.json (the header with read_json(typ="series"), one row per run with
// json_normalize, RecallRate@N in increasing N) and summary.csv.
TEST_F(EvalOutput, PandasLoadsTheResults) {
  if (std::system("/usr/bin/python3 -c 'import pandas' 2> /dev/null") != 0)
    GTEST_SKIP() << "python3-pandas not installed (apt-get install python3-pandas); skipping";
  ASSERT_EQ(run_cli(eval(technique(a, "A") + " " + technique(b, "B"), "--no-report"), dir.path()).status, 0);
  const fs::path script = dir.path() / "load.py";
  testing::write_text(script, R"(import json, sys
import pandas as pd
doc = json.load(open(sys.argv[1] + "/results.json"))
runs = pd.json_normalize(doc, record_path="runs")
assert len(runs) == 2, runs
assert list(runs["technique.name"]) == ["A", "B"]
recall = pd.DataFrame(doc["runs"][1]["metrics"]["recall_at_n"])
assert list(recall["n"][:3]) == [1, 2, 3], recall
assert list(recall.columns) == ["n", "value"], recall
whole = pd.read_json(sys.argv[1] + "/results.json", typ="series")
assert whole["protocol"] == "standard"
summary = pd.read_csv(sys.argv[1] + "/summary.csv")
assert list(summary["technique"]) == ["A", "B"] and summary["auc_pr"].notna().all(), summary
print("ok")
)");
  EXPECT_EQ(std::system(("/usr/bin/python3 " + script.string() + " " + out.string()).c_str()), 0);
}

// usage errors exit 2 and say what is wrong.
TEST_F(EvalOutput, UsageErrorsExitTwoAndSayWhy) {
  const auto bogus = run_cli("bogus", dir.path());
  EXPECT_EQ(bogus.status, 2);
  EXPECT_NE(bogus.err.find("unknown command 'bogus'"), std::string::npos) << bogus.err;
  const auto threads = run_cli(eval(technique(a, "A"), "--threads -3"), dir.path());
  EXPECT_EQ(threads.status, 2);
  EXPECT_NE(threads.err.find("--threads"), std::string::npos) << threads.err;
  const auto missing = run_cli("eval --dataset " + dataset.string(), dir.path());
  EXPECT_EQ(missing.status, 2) << missing.err;
  EXPECT_EQ(run_cli("--version", dir.path()).status, 0);
}

}  // namespace
}  // namespace vprbench
