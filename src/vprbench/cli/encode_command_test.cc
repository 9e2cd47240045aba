// The descriptor cache end to end: eval --cache reuses descriptors (another protocol encodes nothing), a run
// killed mid-encode resumes to the same results, vprbench encode --shard fills the cache that eval then reads
// (and refuses when a shard is missing or made otherwise), and encode --images writes the technique's own rows.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <random>
#include <thread>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "vprbench/io/image_io.h"
#include "vprbench/io/npy.h"
#include "vprbench/technique/image_technique.h"
#include "vprbench/technique/registry.h"
#include "vprbench/testing/cli_support.h"
#include "vprbench/testing/test_support.h"

namespace vprbench {
namespace {

namespace fs = std::filesystem;
using testing::read_text;
using testing::run_cli;

// n queries and n refs of w x h noise (each image its own seed, so every file differs), ground truth q -> q.
fs::path cache_test_dataset(const fs::path& root, int n, int w, int h) {
  fs::create_directories(root / "query");
  fs::create_directories(root / "ref");
  std::string gt = "query,refs\n";
  for (int i = 0; i < n; ++i) {
    gt += std::to_string(i) + "," + std::to_string(i) + "\n";
    for (const char* side : {"query", "ref"}) {
      cv::Mat image(h, w, CV_8UC3);
      cv::theRNG().state = static_cast<std::uint64_t>(1000 * i + (side[0] == 'q' ? 1 : 2));
      cv::randu(image, 0, 256);
      cv::imwrite((root / side / (std::to_string(i) + ".jpg")).string(), image);
    }
  }
  testing::write_text(root / "ground_truth.csv", gt);
  return root;
}

nlohmann::json cache_test_results(const fs::path& out) {
  return nlohmann::json::parse(read_text(out / "results.json"));
}

std::string cache_test_eval(const fs::path& dataset, const fs::path& out, const std::string& extra) {
  return "eval --no-report --technique hog --dataset " + dataset.string() + " --out " + out.string() + " " + extra;
}

// The metrics and the per-query CSV of one run: what must not depend on where descriptors came from.
void expect_same_results(const fs::path& a, const fs::path& b) {
  const auto ra = cache_test_results(a), rb = cache_test_results(b);
  ASSERT_EQ(ra["runs"].size(), rb["runs"].size());
  for (std::size_t i = 0; i < ra["runs"].size(); ++i) {
    EXPECT_EQ(ra["runs"][i]["metrics"], rb["runs"][i]["metrics"]);
    const std::string csv_a = ra["runs"][i]["per_query_csv"], csv_b = rb["runs"][i]["per_query_csv"];
    EXPECT_EQ(read_text(a / csv_a), read_text(b / csv_b));
    EXPECT_FALSE(read_text(a / csv_a).empty());
  }
}

std::size_t cache_test_chunks(const fs::path& cache) {
  std::size_t n = 0;
  std::error_code ec;
  for (const auto& key : fs::directory_iterator(cache, ec))
    for (const auto& e : fs::directory_iterator(key.path(), ec))
      if (e.path().extension() == ".json" && e.path().filename() != "key.json") ++n;
  return n;
}

TEST(EncodeCache, ASecondEvalWithAnotherProtocolEncodesNothingAndKeepsTheMeasuredTe) {
  testing::TempDir dir;
  const auto dataset = cache_test_dataset(dir.path() / "noise", 12, 64, 48);
  const auto cache = dir.path() / "cache";
  const auto first = run_cli(cache_test_eval(dataset, dir.path() / "r1", "--cache " + cache.string()), dir.path());
  ASSERT_EQ(first.status, 0) << first.err;
  EXPECT_NE(first.err.find("24 images encoded, 0 read from the cache"), std::string::npos) << first.err;
  const auto second = run_cli(
      cache_test_eval(dataset, dir.path() / "r2", "--cache " + cache.string() + " --protocol vprbench"), dir.path());
  ASSERT_EQ(second.status, 0) << second.err;
  EXPECT_NE(second.err.find("0 images encoded, 24 read from the cache"), std::string::npos) << second.err;
  const auto r1 = cache_test_results(dir.path() / "r1")["runs"][0],
             r2 = cache_test_results(dir.path() / "r2")["runs"][0];
  // t_e is the one measured when the images were encoded, and the run says so.
  EXPECT_EQ(r1["timing"]["encode_s_per_image"], r2["timing"]["encode_s_per_image"]);
  EXPECT_EQ(r1["timing"]["source"], "measured");
  EXPECT_EQ(r2["timing"]["source"], "measured (descriptor cache)");
  EXPECT_NE(r2["notes"].dump().find("24 of 24 images read from it"), std::string::npos) << r2["notes"].dump();
  // The same descriptors as without a cache.
  ASSERT_EQ(run_cli(cache_test_eval(dataset, dir.path() / "plain", "--protocol vprbench"), dir.path()).status, 0);
  expect_same_results(dir.path() / "plain", dir.path() / "r2");
}

TEST(EncodeCache, AnEvalKilledMidEncodeResumesToTheSameResults) {
  testing::TempDir dir;
  // 2 x 160 images at 320 x 240 on one thread: several chunks of 64, long enough to be killed after the first.
  const auto dataset = cache_test_dataset(dir.path() / "noise", 160, 320, 240);
  ASSERT_EQ(run_cli(cache_test_eval(dataset, dir.path() / "whole", ""), dir.path()).status, 0);
  const auto cache = dir.path() / "cache";
  const std::string args = cache_test_eval(dataset, dir.path() / "killed", "--threads 1 --cache " + cache.string());
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const std::string command = "exec " + testing::vprbench_binary() + " " + args + " 2>/dev/null";
    execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (cache_test_chunks(cache) == 0 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the eval finished before it could be killed";
  const std::size_t kept = cache_test_chunks(cache);
  ASSERT_GE(kept, 1u);
  ASSERT_LT(kept, 5u);  // 320 images make 5 chunks: it was stopped before the last

  const auto resumed =
      run_cli(cache_test_eval(dataset, dir.path() / "resumed", "--cache " + cache.string()), dir.path());
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  const auto from = resumed.err.find(" images encoded, ");
  ASSERT_NE(from, std::string::npos) << resumed.err;
  const std::size_t read = std::stoul(resumed.err.substr(from + 17));
  EXPECT_GE(read, 64 * kept) << resumed.err;
  EXPECT_LT(read, 320u) << resumed.err;
  expect_same_results(dir.path() / "whole", dir.path() / "resumed");
}

TEST(EncodeCache, ShardsEncodedApartMakeTheSameEvalAndAMissingOneIsRefused) {
  testing::TempDir dir;
  const auto dataset = cache_test_dataset(dir.path() / "noise", 10, 64, 48);
  const auto cache = dir.path() / "cache";
  auto shard = [&](const std::string& which, const std::string& spec = "hog") {
    return run_cli("encode --threads 1 --dataset " + dataset.string() + " --technique " + spec + " --cache " +
                       cache.string() + " --shard " + which,
                   dir.path());
  };
  ASSERT_EQ(shard("0/3").status, 0);
  ASSERT_EQ(shard("2/3").status, 0);
  const auto refused = run_cli(cache_test_eval(dataset, dir.path() / "r0", "--cache " + cache.string()), dir.path());
  EXPECT_EQ(refused.status, 1);
  EXPECT_NE(refused.err.find("missing shards 1/3"), std::string::npos) << refused.err;
  EXPECT_EQ(refused.err.find('\n'), refused.err.size() - 1) << refused.err;

  ASSERT_EQ(shard("1/3").status, 0);
  const auto sharded = run_cli(cache_test_eval(dataset, dir.path() / "r1", "--cache " + cache.string()), dir.path());
  ASSERT_EQ(sharded.status, 0) << sharded.err;
  EXPECT_NE(sharded.err.find("0 images encoded, 20 read from the cache"), std::string::npos) << sharded.err;
  ASSERT_EQ(run_cli(cache_test_eval(dataset, dir.path() / "plain", ""), dir.path()).status, 0);
  expect_same_results(dir.path() / "plain", dir.path() / "r1");

  // Shards of another spec are named when the eval's own are absent.
  const auto other = run_cli("eval --no-report --technique hog:cell=8 --dataset " + dataset.string() + " --out " +
                                 (dir.path() / "r2").string() + " --cache " + cache.string(),
                             dir.path());
  EXPECT_EQ(other.status, 1);
  EXPECT_NE(other.err.find("no shards of 'hog:"), std::string::npos) << other.err;
  EXPECT_NE(other.err.find("its shards were encoded with 'hog:"), std::string::npos) << other.err;

  // An image changed after its shard was encoded.
  cv::imwrite((dataset / "ref" / "9.jpg").string(), cv::Mat(48, 64, CV_8UC3, cv::Scalar(1, 2, 3)));
  const auto stale = run_cli(cache_test_eval(dataset, dir.path() / "r3", "--cache " + cache.string()), dir.path());
  EXPECT_EQ(stale.status, 1);
  EXPECT_NE(stale.err.find("shard 2/3 image 19 has another content"), std::string::npos) << stale.err;

  EXPECT_NE(shard("3/3").status, 0);
  EXPECT_NE(shard("1-3").err.find("--shard: expected i/N"), std::string::npos);
}

TEST(EncodeCache, EncodeImagesWritesTheTechniquesOwnRowsInOrder) {
  testing::TempDir dir;
  const auto dataset = cache_test_dataset(dir.path() / "noise", 3, 64, 48);
  const std::vector<fs::path> images = {dataset / "ref" / "2.jpg", dataset / "query" / "0.jpg",
                                        dataset / "ref" / "1.jpg"};
  const auto out = dir.path() / "d.npy";
  ASSERT_EQ(run_cli("encode --technique hog --images " + images[0].string() + " " + images[1].string() + " " +
                        images[2].string() + " --out " + out.string(),
                    dir.path())
                .status,
            0);
  const NpyArray array = read_npy(out);
  EXPECT_EQ(array.descr, "<f4");
  const auto technique = create_technique("hog");
  const auto& image_technique = dynamic_cast<const ImageTechnique&>(*technique);
  const auto values = array.to_floats();
  ASSERT_EQ(array.shape.size(), 2u);
  ASSERT_EQ(array.shape[0], 3u);
  for (std::size_t i = 0; i < images.size(); ++i) {
    cv::Mat own;
    image_technique.encode(read_image_bgr(images[i])).values.convertTo(own, CV_32F);
    ASSERT_EQ(static_cast<std::size_t>(own.cols), array.shape[1]);
    for (int j = 0; j < own.cols; ++j) ASSERT_EQ(values[i * array.shape[1] + j], own.at<float>(0, j)) << i << "," << j;
  }
  // The same through a list file, relative to the list's folder.
  testing::write_text(dataset / "list.txt", "# three images\nref/2.jpg\nquery/0.jpg\n\nref/1.jpg\n");
  const auto out2 = dir.path() / "d2.npy";
  ASSERT_EQ(
      run_cli("encode --technique hog --image-list " + (dataset / "list.txt").string() + " --out " + out2.string(),
              dir.path())
          .status,
      0);
  EXPECT_EQ(read_npy(out2).to_floats(), values);
  // A multi-row technique is refused in one line.
  const auto cohog =
      run_cli("encode --technique cohog --images " + images[0].string() + " --out " + out2.string(), dir.path());
  EXPECT_EQ(cohog.status, 1);
  const auto error = cohog.err.find("vprbench: error: ");
  ASSERT_NE(error, std::string::npos) << cohog.err;
  EXPECT_NE(cohog.err.find("not one vector", error), std::string::npos) << cohog.err;
  EXPECT_EQ(cohog.err.find('\n', error), cohog.err.size() - 1) << cohog.err;
}

TEST(SlurmScript, PrintsAnArrayOfShardsAndADependentEval) {
  testing::TempDir dir;
  const auto result = testing::run_cli_with_stdout(
      "slurm-script --dataset /data/nordland --technique hog --technique 'cohog:et=0.4' --cache " +
          (dir.path() / "cache").string() +
          " --out /results/n --shards 3 --time 01:00:00 --eval-arg=--protocol "
          "--eval-arg=vprbench",
      dir.path());
  ASSERT_EQ(result.status, 0) << result.err;
  const std::string& s = result.out;
  EXPECT_EQ(s.rfind("#!/bin/bash\n", 0), 0u);
  EXPECT_NE(s.find("#SBATCH --array=0-5\n"), std::string::npos) << s;  // 2 techniques x 3 shards
  EXPECT_NE(s.find("#SBATCH --time=01:00:00\n"), std::string::npos);
  EXPECT_NE(s.find("--dependency=afterok:\"$SLURM_ARRAY_JOB_ID\""), std::string::npos);
  EXPECT_NE(s.find("TECHNIQUES=('hog' 'cohog:et=0.4')"), std::string::npos) << s;
  EXPECT_NE(s.find("EVAL_ARGS=('--protocol' 'vprbench')"), std::string::npos) << s;
  EXPECT_TRUE(fs::is_directory(dir.path() / "cache" / "logs"));
  testing::write_text(dir.path() / "job.sh", s);
  EXPECT_EQ(std::system(("bash -n " + (dir.path() / "job.sh").string()).c_str()), 0);
  // Outside Slurm it says how to submit it.
  EXPECT_EQ(WEXITSTATUS(std::system(
                ("env -u SLURM_ARRAY_TASK_ID bash " + (dir.path() / "job.sh").string() + " 2>/dev/null").c_str())),
            2);
}

// Stops the local Slurm of a folder whatever happens in the test (scripts/slurm-local.sh stop: by its pid files).
struct LocalSlurmGuard {
  std::string stop;
  ~LocalSlurmGuard() {
    if (!stop.empty() && std::system(stop.c_str()) != 0) std::fprintf(stderr, "could not stop the local Slurm\n");
  }
};

// A real one-node Slurm (munged, slurmctld, slurmd on 127.0.0.1 in a temporary folder) runs the script of
// vprbench slurm-script: an array of shard encodes, then the dependent eval, whose results equal a plain eval's.
TEST(SlurmIntegration, TheArrayJobAndItsDependentEvalGiveAPlainEvalsResults) {
  if (geteuid() != 0) GTEST_SKIP() << "the local Slurm runs its daemons as root; not root, skipping";
  if (std::system("command -v munged slurmctld slurmd sbatch squeue >/dev/null 2>&1") != 0)
    GTEST_SKIP() << "slurm-wlm / munge not installed (scripts/install-deps.sh installs them); skipping";
  const auto start_time = std::chrono::steady_clock::now();
  testing::TempDir dir;
  const fs::path slurm = dir.path() / "slurm";
  const std::string script = std::string(VPRBENCH_SOURCE_DIR) + "/scripts/slurm-local.sh";
  LocalSlurmGuard guard{script + " stop " + slurm.string() + " >/dev/null 2>&1"};
  ASSERT_EQ(std::system((script + " start " + slurm.string() + " >/dev/null").c_str()), 0)
      << read_text(slurm / "log" / "slurmctld.log") << read_text(slurm / "log" / "slurmd.log");
  const std::string conf = "SLURM_CONF=" + (slurm / "slurm.conf").string() + " ";

  const auto dataset = cache_test_dataset(dir.path() / "noise", 30, 64, 48);
  const auto out = dir.path() / "sharded";
  const auto job = testing::run_cli_with_stdout(
      "slurm-script --dataset " + dataset.string() + " --technique hog --cpus-per-task 1 --shards 3 --cache " +
          (dir.path() / "cache").string() + " --out " + out.string() + " --eval-arg=--no-report",
      dir.path());
  ASSERT_EQ(job.status, 0) << job.err;
  testing::write_text(dir.path() / "job.sh", job.out);
  ASSERT_EQ(std::system((conf + "sbatch --quiet " + (dir.path() / "job.sh").string()).c_str()), 0);

  // The eval is the last job: wait for complete results (or for the queue to empty without them).
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(240);
  bool complete = false;
  while (!complete && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
    const std::string text = read_text(out / "results.json");
    complete = !text.empty() && nlohmann::json::parse(text, nullptr, false).value("complete", false);
  }
  std::string logs;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir.path() / "cache" / "logs", ec)) logs += read_text(e.path());
  ASSERT_TRUE(complete) << "no complete results in " << out.string() << "; job logs:\n" << logs;
  EXPECT_NE(logs.find("0 images encoded, 60 read from the cache"), std::string::npos) << logs;
  ASSERT_EQ(run_cli(cache_test_eval(dataset, dir.path() / "plain", ""), dir.path()).status, 0);
  expect_same_results(dir.path() / "plain", out);
  std::printf("Slurm integration: daemons, 3 shard tasks and the eval in %.1f s\n",
              std::chrono::duration<double>(std::chrono::steady_clock::now() - start_time).count());
}

}  // namespace
}  // namespace vprbench
