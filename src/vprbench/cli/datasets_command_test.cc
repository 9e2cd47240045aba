// `vprbench datasets` and `vprbench download`, end to end (the real binary), against a server on 127.0.0.1.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "vprbench/testing/cli_support.h"
#include "vprbench/testing/local_http_server.h"
#include "vprbench/testing/test_support.h"

namespace vprbench {
namespace {

namespace fs = std::filesystem;
using testing::run_cli;
using testing::run_cli_with_stdout;

std::size_t line_count(const std::string& text) {
  std::size_t lines = 0;
  for (char c : text) lines += c == '\n';
  return lines;
}

TEST(DatasetsCommand, ListsEveryEntryWithItsChecksumState) {
  testing::TempDir dir;
  const auto result = run_cli_with_stdout("datasets", dir.path());
  ASSERT_EQ(result.status, 0) << result.err;
  // The header, the nineteen entries of data/datasets.json, a blank line and two closing lines.
  EXPECT_EQ(line_count(result.out), 1u + 19u + 3u) << result.out;
  EXPECT_EQ(result.out.rfind("name ", 0), 0u);
  for (const char* name : {"GardensPoint", "ESSEX3IN1", "SPEDTest", "Cross-Seasons", "Synthia", "Nordland", "Corridor",
                           "17-Places", "Living-room", "Tokyo247", "Pittsburgh", "INRIA-Holidays", "Pitts30k",
                           "Tokyo247-test", "MSLS-val", "SF-XL-test", "StLucia", "SVOX", "Nordland-test"})
    EXPECT_NE(result.out.find(std::string("\n") + name + " "), std::string::npos) << name;
  EXPECT_NE(result.out.find("19 datasets, 0 with a known sha256."), std::string::npos) << result.out;
}

TEST(DatasetsCommand, ShowsOneEntryWithItsUrls) {
  testing::TempDir dir;
  const auto result = run_cli_with_stdout("datasets corridor", dir.path());
  ASSERT_EQ(result.status, 0) << result.err;
  EXPECT_EQ(result.out.rfind("Corridor\n", 0), 0u) << result.out;
  EXPECT_NE(result.out.find("    format:  vprbench-template\n"), std::string::npos);
  EXPECT_NE(result.out.find("    sha256:  unknown\n"), std::string::npos);
  EXPECT_NE(result.out.find("    size:    unknown\n"), std::string::npos);
  EXPECT_NE(result.out.find("      https://surfdrive.surf.nl/files/index.php/s/sbZRXzYe3l0v67W\n"), std::string::npos);
}

TEST(DatasetsCommand, UnknownNameIsOneLine) {
  testing::TempDir dir;
  for (const char* command : {"datasets Atlantis", "download Atlantis --to out"}) {
    const auto result = run_cli(command, dir.path());
    EXPECT_EQ(result.status, 1) << command;
    EXPECT_EQ(result.err.rfind("vprbench: error: dataset \"Atlantis\" is not in the catalogue (known: ", 0), 0u)
        << result.err;
    EXPECT_EQ(line_count(result.err), 1u) << result.err;
  }
  EXPECT_FALSE(fs::exists(dir.path() / "out"));
}

class DownloadCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!testing::LocalHttpServer::available()) GTEST_SKIP() << "/usr/bin/python3 not found; skipping";
    testing::write_test_archives(dir_.path() / "served");
    std::ifstream in(dir_.path() / "served" / "good.tar.gz.sha256");
    in >> sha256_;
    server_ = std::make_unique<testing::LocalHttpServer>(dir_.path() / "served", dir_.path());
  }
  testing::TempDir dir_;
  std::unique_ptr<testing::LocalHttpServer> server_;
  std::string sha256_;
};

TEST_F(DownloadCommand, FetchesFromAMirrorResumingAndVerifying) {
  const auto to = dir_.path() / "data";
  const auto result = run_cli_with_stdout(
      "download Corridor --to '" + to.string() + "' --url " + server_->url("drop/good.tar.gz") + " --sha256 " + sha256_,
      dir_.path());
  ASSERT_EQ(result.status, 0) << result.err;
  EXPECT_NE(result.out.find("in 2 attempts, resumed from byte "), std::string::npos) << result.out;
  EXPECT_NE(result.out.find("sha256 " + sha256_ + " (verified)"), std::string::npos) << result.out;
  EXPECT_NE(result.err.find("resuming (attempt 2 of 5)"), std::string::npos) << result.err;
  EXPECT_TRUE(fs::exists(to / "Corridor" / "query" / "0.txt"));
}

TEST_F(DownloadCommand, UnknownChecksumWarnsAndAWrongOneRefuses) {
  const auto to = dir_.path() / "data";
  auto result = run_cli(
      "download Corridor --no-progress --to '" + to.string() + "' --url " + server_->url("good.tar.gz"), dir_.path());
  ASSERT_EQ(result.status, 0) << result.err;
  EXPECT_EQ(result.err,
            "warning: Corridor: the catalogue has no sha256 for this archive, so it is not verified (sha256 " +
                sha256_ + ")\n");
  result = run_cli("download Synthia --no-progress --to '" + to.string() + "' --url " + server_->url("good.tar.gz") +
                       " --sha256 " + std::string(64, 'a'),
                   dir_.path());
  EXPECT_EQ(result.status, 1);
  EXPECT_EQ(line_count(result.err), 1u) << result.err;
  EXPECT_NE(result.err.find("Synthia: checksum mismatch"), std::string::npos) << result.err;
  EXPECT_FALSE(fs::exists(to / "Synthia"));
  result = run_cli("download Synthia --to '" + to.string() + "' --sha256 xyz --url " + server_->url("good.tar.gz"),
                   dir_.path());
  EXPECT_EQ(result.status, 1);
  EXPECT_EQ(result.err, "vprbench: error: --sha256: \"xyz\" is not 64 hex digits\n");
}

TEST_F(DownloadCommand, ShareEntryNeedsAUrlAndAnUnwritableFolderIsOneLine) {
  auto result = run_cli("download Corridor --to out", dir_.path());
  EXPECT_EQ(result.status, 1);
  EXPECT_EQ(result.err.rfind("vprbench: error: Corridor: no direct download (access: share", 0), 0u) << result.err;
  testing::write_text(dir_.path() / "a-file", "x");
  result = run_cli(
      "download Corridor --to '" + (dir_.path() / "a-file" / "d").string() + "' --url " + server_->url("good.tar.gz"),
      dir_.path());
  EXPECT_EQ(result.status, 1);
  EXPECT_EQ(line_count(result.err), 1u) << result.err;
  EXPECT_NE(result.err.find("a-file/d: cannot create the folder ("), std::string::npos) << result.err;
  result = run_cli("download Corridor", dir_.path());
  EXPECT_EQ(result.status, 2) << result.err;  // --to is required: a usage error
  EXPECT_TRUE(server_->requests().empty());
}

}  // namespace
}  // namespace vprbench
