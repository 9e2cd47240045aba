#include "vprbench/catalogue/download.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <fstream>
#include <memory>
#include <sstream>

#include "vprbench/testing/cli_support.h"
#include "vprbench/testing/local_http_server.h"
#include "vprbench/testing/test_support.h"

namespace vprbench::catalogue {
namespace {

namespace fs = std::filesystem;
using testing::error_of;

std::string read_text_file(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// Every name under `dir`, recursively: what a failed download must not leave behind.
std::vector<std::string> everything_under(const fs::path& dir) {
  std::vector<std::string> names;
  if (!fs::exists(dir)) return names;
  for (const auto& item : fs::recursive_directory_iterator(dir)) names.push_back(fs::relative(item.path(), dir));
  return names;
}

// Archives made by python's tarfile, served by a python server on 127.0.0.1 (testing/local_http_server.h).
class Download : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!testing::LocalHttpServer::available()) GTEST_SKIP() << "/usr/bin/python3 not found; skipping";
    testing::write_test_archives(served());
    good_sha256_ = read_text_file(served() / "good.tar.gz.sha256");
    server_ = std::make_unique<testing::LocalHttpServer>(served(), dir_.path());
  }
  fs::path served() const { return dir_.path() / "served"; }
  fs::path to() const { return dir_.path() / "datasets"; }
  DatasetEntry entry(std::optional<std::string> sha256) const {
    DatasetEntry e;
    e.name = "Tiny";
    e.description = "a test archive";
    e.format = "vprbench-template";
    e.access = "direct";
    e.urls = {server_->url("good.tar.gz")};
    e.sha256 = std::move(sha256);
    return e;
  }
  DownloadOptions options(const std::string& path) {
    DownloadOptions o;
    o.to = to();
    o.url = server_->url(path);
    o.progress = false;
    o.note = [this](const std::string& line) { notes_.push_back(line); };
    return o;
  }
  // After a refusal: no dataset folder, no extraction folder, no downloaded file.
  void expect_nothing_left() const {
    for (const auto& name : everything_under(to())) ADD_FAILURE() << "left behind: " << name;
  }

  testing::TempDir dir_;
  std::unique_ptr<testing::LocalHttpServer> server_;
  std::string good_sha256_;
  std::vector<std::string> notes_;
};

TEST_F(Download, ExtractsAVerifiedArchive) {
  const auto outcome = download_dataset(entry(good_sha256_), options("good.tar.gz"));
  EXPECT_TRUE(outcome.checksum_verified);
  EXPECT_EQ(outcome.sha256, good_sha256_);
  EXPECT_EQ(outcome.bytes, fs::file_size(served() / "good.tar.gz"));
  EXPECT_EQ(outcome.attempts, 1);
  EXPECT_EQ(outcome.dataset_dir, to() / "Tiny");
  EXPECT_EQ(read_text_file(to() / "Tiny" / "query" / "0.txt"), "query zero\n");
  EXPECT_EQ(fs::file_size(to() / "Tiny" / "ref" / "big.bin"), 256u * 1024);
  EXPECT_TRUE(fs::is_symlink(to() / "Tiny" / "ref" / "link.txt"));
  EXPECT_EQ(read_text_file(to() / "Tiny" / "ref" / "link.txt"), "query zero\n");
  EXPECT_EQ(read_text_file(to() / "Tiny" / "ref" / "hard.txt"), "ref zero\n");
  // Only the dataset remains: the partial file, its folder and the extraction folder are gone.
  EXPECT_EQ(fs::exists(to() / ".partial"), false);
  EXPECT_EQ(fs::exists(to() / ".extract-Tiny"), false);
  EXPECT_TRUE(notes_.empty());
}

TEST_F(Download, ResumesAConnectionDroppedHalfway) {
  const auto size = fs::file_size(served() / "good.tar.gz");
  const auto outcome = download_dataset(entry(good_sha256_), options("drop/good.tar.gz"));
  EXPECT_TRUE(outcome.checksum_verified);
  EXPECT_EQ(outcome.attempts, 2);
  EXPECT_EQ(outcome.resumed_from, size / 2);  // the server sends exactly half before closing
  const auto requests = server_->requests();
  ASSERT_EQ(requests.size(), 2u);
  EXPECT_EQ(requests[0], "GET /drop/good.tar.gz range=none");
  EXPECT_EQ(requests[1], "GET /drop/good.tar.gz range=bytes=" + std::to_string(size / 2) + "-");
  ASSERT_EQ(notes_.size(), 1u);
  EXPECT_NE(notes_[0].find("interrupted after " + std::to_string(size / 2) + " bytes"), std::string::npos) << notes_[0];
  EXPECT_EQ(fs::file_size(to() / "Tiny" / "ref" / "big.bin"), 256u * 1024);
}

TEST_F(Download, ResumesAPartialFileFromAnEarlierRun) {
  const auto whole = read_text_file(served() / "good.tar.gz");
  const auto part = partial_file_for(to(), server_->url("good.tar.gz"), "Tiny");
  EXPECT_EQ(part, to() / ".partial" / "good.tar.gz.part");
  fs::create_directories(part.parent_path());
  std::ofstream(part, std::ios::binary) << whole.substr(0, 1000);
  const auto outcome = download_dataset(entry(good_sha256_), options("good.tar.gz"));
  EXPECT_TRUE(outcome.checksum_verified);
  EXPECT_EQ(outcome.resumed_from, 1000u);
  EXPECT_EQ(server_->requests(), std::vector<std::string>{"GET /good.tar.gz range=bytes=1000-"});
}

TEST_F(Download, RestartsWhenTheServerIgnoresRange) {
  // Bytes that are not the archive's: appended, they would fail the checksum.
  const auto part = partial_file_for(to(), server_->url("norange/good.tar.gz"), "Tiny");
  fs::create_directories(part.parent_path());
  std::ofstream(part, std::ios::binary) << std::string(1000, 'x');
  const auto outcome = download_dataset(entry(good_sha256_), options("norange/good.tar.gz"));
  EXPECT_TRUE(outcome.checksum_verified);
  EXPECT_EQ(outcome.bytes, fs::file_size(served() / "good.tar.gz"));
  EXPECT_EQ(server_->requests(), (std::vector<std::string>{"GET /norange/good.tar.gz range=bytes=1000-",
                                                           "GET /norange/good.tar.gz range=none"}));
  EXPECT_EQ(outcome.attempts, 2);
  ASSERT_EQ(notes_.size(), 1u);
  EXPECT_NE(notes_[0].find(": the server ignores Range requests; starting again from byte 0"), std::string::npos);
}

TEST_F(Download, RefusesAWrongChecksumAndLeavesNothing) {
  const std::string wrong(64, '0');
  const auto error = error_of([&] { download_dataset(entry(wrong), options("good.tar.gz")); });
  EXPECT_EQ(error, "Tiny: checksum mismatch for " + server_->url("good.tar.gz") + " (sha256 " + good_sha256_ +
                       ", expected " + wrong + "); the download was removed, nothing was extracted");
  expect_nothing_left();
}

TEST_F(Download, RefusesATruncatedArchive) {
  // No checksum to catch it first: the extractor must.
  const auto error = error_of([&] { download_dataset(entry(std::nullopt), options("truncated.tar.gz")); });
  EXPECT_NE(error.find(".partial/truncated.tar.gz.part: truncated or damaged archive ("), std::string::npos) << error;
  EXPECT_NE(error.find("nothing was extracted"), std::string::npos);
  EXPECT_EQ(error.find('\n'), std::string::npos);
  expect_nothing_left();
}

TEST_F(Download, RefusesAParentTraversalEntry) {
  const auto error = error_of([&] { download_dataset(entry(std::nullopt), options("traversal.tar.gz")); });
  EXPECT_NE(error.find(": refused entry \"../evil.txt\": an absolute path or one that climbs out with \"..\"; "
                       "nothing was extracted"),
            std::string::npos)
      << error;
  EXPECT_FALSE(fs::exists(to().parent_path() / "evil.txt"));
  expect_nothing_left();
}

TEST_F(Download, RefusesAnAbsolutePathEntry) {
  const auto error = error_of([&] { download_dataset(entry(std::nullopt), options("absolute.tar.gz")); });
  EXPECT_NE(error.find("absolute-evil.txt\": an absolute path"), std::string::npos) << error;
  EXPECT_FALSE(fs::exists(served() / "absolute-evil.txt"));
  expect_nothing_left();
}

TEST_F(Download, RefusesASymlinkOutOfTheFolder) {
  const auto error = error_of([&] { download_dataset(entry(std::nullopt), options("symlink-out.tar.gz")); });
  EXPECT_NE(error.find("refused entry \"sub/link\": a symlink out of the folder (to ../../outside)"), std::string::npos)
      << error;
  expect_nothing_left();
}

TEST_F(Download, RefusesAHardlinkOutOfTheFolder) {
  const auto error = error_of([&] { download_dataset(entry(std::nullopt), options("hardlink-out.tar.gz")); });
  EXPECT_NE(error.find("refused entry \"hard\": a hardlink out of the folder (to ../outside.txt)"), std::string::npos)
      << error;
  expect_nothing_left();
}

TEST_F(Download, UnknownChecksumWarnsAndProceeds) {
  const auto outcome = download_dataset(entry(std::nullopt), options("good.tar.gz"));
  EXPECT_FALSE(outcome.checksum_verified);
  ASSERT_EQ(notes_.size(), 1u);
  EXPECT_EQ(notes_[0], "warning: Tiny: the catalogue has no sha256 for this archive, so it is not verified (sha256 " +
                           good_sha256_ + ")");
  EXPECT_TRUE(fs::exists(to() / "Tiny" / "query" / "0.txt"));
}

TEST_F(Download, AnHttpErrorIsOneLineAndTheEntryNeedsAUrlWithoutADirectOne) {
  EXPECT_EQ(error_of([&] { download_dataset(entry(std::nullopt), options("missing.tar.gz")); }),
            server_->url("missing.tar.gz") + ": download failed (HTTP status 404)");
  auto shared = entry(std::nullopt);
  shared.access = "share";
  auto no_url = options("");
  no_url.url.clear();
  EXPECT_EQ(error_of([&] { download_dataset(shared, no_url); }),
            "Tiny: no direct download (access: share; see `vprbench datasets Tiny`); fetch the archive's address from "
            "there and pass it with --url");
}

TEST_F(Download, RefusesAnExistingDestinationAndAnUnwritableFolder) {
  fs::create_directories(to() / "Tiny");
  EXPECT_EQ(error_of([&] { download_dataset(entry(std::nullopt), options("good.tar.gz")); }),
            (to() / "Tiny").string() + ": already exists; remove it or choose another --to");
  EXPECT_TRUE(server_->requests().empty());  // refused before any transfer

  // A file where the folder should be: even root cannot create it.
  testing::write_text(dir_.path() / "a-file", "x");
  auto blocked = options("good.tar.gz");
  blocked.to = dir_.path() / "a-file" / "datasets";
  const auto error = error_of([&] { download_dataset(entry(std::nullopt), blocked); });
  EXPECT_EQ(error.rfind(blocked.to.string() + ": cannot create the folder (", 0), 0u) << error;

  if (geteuid() == 0) {
    std::fprintf(stderr, "skipping the read-only folder half: running as root, which can write anywhere\n");
  } else {
    const auto read_only = dir_.path() / "read-only";
    fs::create_directories(read_only);
    chmod(read_only.c_str(), 0555);
    auto denied = options("good.tar.gz");
    denied.to = read_only;
    EXPECT_EQ(error_of([&] { download_dataset(entry(std::nullopt), denied); }),
              read_only.string() + ": not writable (cannot create files there)");
    chmod(read_only.c_str(), 0755);
  }
  EXPECT_TRUE(server_->requests().empty());
}

}  // namespace
}  // namespace vprbench::catalogue
