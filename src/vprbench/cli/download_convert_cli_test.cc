// `vprbench download` of an entry of several files (a catalogue given with --catalogue), served by the test's
// own server on 127.0.0.1 (testing/local_http_server.h): both archives and a plain file fetched (one over a
// connection dropped halfway, resumed), each checked against python's hashlib, extracted side by side, then
// converted in the same run with --convert; a wrong checksum on the second file leaves nothing extracted.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>

#include "vprbench/dataset/dataset.h"
#include "vprbench/testing/cli_support.h"
#include "vprbench/testing/local_http_server.h"
#include "vprbench/testing/test_support.h"

namespace vprbench {
namespace {

namespace fs = std::filesystem;
using testing::CliResult;
using testing::run_cli_with_stdout;

// argv: folder. A gmberton set split in two archives (database/, queries/) by python's tarfile, a plain
// README, and each one's sha256 from hashlib in <file>.sha256.
constexpr const char* kTwoFileWriter = R"PY(
import hashlib, io, os, sys, tarfile
out = sys.argv[1]
png = b'an image: layouts read the names only' 
def add(tar, name, data):
    info = tarfile.TarInfo(name); info.size = len(data); tar.addfile(info, io.BytesIO(data))
with tarfile.open(os.path.join(out, 'db.tar.gz'), 'w:gz') as tar:
    for e in (400000, 400100, 400200):
        add(tar, 'database/@%07.2f@5000000.00@.png' % e, png)
    add(tar, 'database/padding.bin', os.urandom(200000))  # big enough for a drop halfway to matter
with tarfile.open(os.path.join(out, 'q.tar.gz'), 'w:gz') as tar:
    for e in (400010, 400190, 409000):
        add(tar, 'queries/@%07.2f@5000000.00@.png' % e, png)
with open(os.path.join(out, 'README.txt'), 'w') as f: f.write('a test set\n')
for name in ('db.tar.gz', 'q.tar.gz', 'README.txt'):
    with open(os.path.join(out, name), 'rb') as f: digest = hashlib.sha256(f.read()).hexdigest()
    with open(os.path.join(out, name + '.sha256'), 'w') as f: f.write(digest)
)PY";

class DownloadConvert : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!testing::LocalHttpServer::available()) GTEST_SKIP() << "/usr/bin/python3 not found; skipping";
    fs::create_directories(served());
    const fs::path script = dir_.path() / "two_files.py";
    std::ofstream(script) << kTwoFileWriter;
    ASSERT_EQ(std::system(("/usr/bin/python3 " + script.string() + " " + served().string()).c_str()), 0);
    server_ = std::make_unique<testing::LocalHttpServer>(served(), dir_.path());
  }
  fs::path served() const { return dir_.path() / "served"; }
  std::string sha(const std::string& name) const { return testing::read_text(served() / (name + ".sha256")); }
  // A catalogue of one entry, its database archive fetched over a connection dropped halfway.
  fs::path write_catalogue(const std::string& q_sha256) const {
    const auto file = [&](const std::string& name, const std::string& path, const std::string& sha256, bool extract) {
      return std::string("{\"name\": \"") + name + "\", \"urls\": [\"" + server_->url(path) +
             "\"], \"size_bytes\": null, \"sha256\": \"" + sha256 + "\", \"extract\": " + (extract ? "true" : "false") +
             "}";
    };
    const std::string text =
        "{\"catalogue_version\": 1, \"datasets\": [{\"name\": \"TwoPart\", \"description\": \"a test set in two "
        "archives\", \"format\": \"gmberton\", \"access\": \"direct\", \"urls\": [\"" +
        server_->url("") + "\"], \"size_bytes\": null, \"licence\": null, \"sha256\": null, \"files\": [" +
        file("db.tar.gz", "drop/db.tar.gz", sha("db.tar.gz"), true) + ", " +
        file("q.tar.gz", "q.tar.gz", q_sha256, true) + ", " +
        file("README.txt", "README.txt", sha("README.txt"), false) + "]}]}";
    const fs::path catalogue = dir_.path() / "catalogue.json";
    testing::write_text(catalogue, text);
    return catalogue;
  }
  testing::TempDir dir_;
  std::unique_ptr<testing::LocalHttpServer> server_;
};

TEST_F(DownloadConvert, EveryFileFetchedCheckedExtractedAndConverted) {
  const fs::path catalogue = write_catalogue(sha("q.tar.gz"));
  const fs::path to = dir_.path() / "data";
  const CliResult r = run_cli_with_stdout("download TwoPart --no-progress --catalogue " + catalogue.string() +
                                              " --to " + to.string() + " --convert vprbench",
                                          dir_.path());
  ASSERT_EQ(r.status, 0) << r.err << r.out;
  EXPECT_NE(r.out.find("q.tar.gz: "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("(verified), extracted"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("README.txt: "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("converted: "), std::string::npos) << r.out;
  EXPECT_EQ(testing::read_text(to / "TwoPart" / "README.txt"), "a test set\n");
  EXPECT_TRUE(fs::is_directory(to / "TwoPart" / "database"));
  EXPECT_TRUE(fs::is_directory(to / "TwoPart" / "queries"));
  EXPECT_FALSE(fs::exists(to / ".partial"));
  // The dropped transfer was resumed with a Range request.
  bool resumed = false;
  for (const auto& line : server_->requests())
    resumed = resumed ||
              (line.find("/drop/db.tar.gz") != std::string::npos && line.find("range=bytes=") != std::string::npos);
  EXPECT_TRUE(resumed);
  // Refs at 0, 100, 200 m; queries at 10 (ref 0), 190 (ref 2) and 9000 m (none).
  const Dataset source = load_dataset(to / "TwoPart");
  EXPECT_EQ(source.layout, "gmberton");
  EXPECT_EQ(source.ground_truth.refs, (std::vector<std::vector<int>>{{0}, {2}, {}}));
  const Dataset converted = load_dataset(to / "TwoPart-vprbench");
  EXPECT_EQ(converted.layout, "vprbench-template");
  EXPECT_EQ(converted.ground_truth.refs, source.ground_truth.refs);
  EXPECT_TRUE(fs::exists(to / "TwoPart-vprbench" / "convert.json"));

  // The datasets command reads the same file.
  const CliResult list = run_cli_with_stdout("datasets --catalogue " + catalogue.string(), dir_.path());
  ASSERT_EQ(list.status, 0) << list.err;
  EXPECT_NE(list.out.find("1 datasets, 1 with a known sha256"), std::string::npos) << list.out;
}

// libcurl lives in the plugin libvprbench_http.so: without it, a download is one line naming the URL and the
// plugin, and nothing is written.
TEST_F(DownloadConvert, AMissingHttpPluginIsOneLineNamingThePlugin) {
  const fs::path catalogue = write_catalogue(sha("q.tar.gz"));
  const fs::path to = dir_.path() / "data";
  const fs::path missing = dir_.path() / "no-http-plugin.so";
  ::setenv("VPRBENCH_HTTP_PLUGIN", missing.c_str(), 1);
  const CliResult r = run_cli_with_stdout(
      "download TwoPart --no-progress --catalogue " + catalogue.string() + " --to " + to.string(), dir_.path());
  ::unsetenv("VPRBENCH_HTTP_PLUGIN");
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_NE(r.err.find(": downloading needs the plugin libvprbench_http.so (libcurl), which could not be loaded: " +
                       missing.string() + ": not found"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(fs::exists(to / "TwoPart"));
}

TEST_F(DownloadConvert, AWrongChecksumOnTheSecondFileExtractsNothing) {
  const fs::path catalogue = write_catalogue(std::string(64, 'a'));
  const fs::path to = dir_.path() / "data";
  const CliResult r = run_cli_with_stdout(
      "download TwoPart --no-progress --catalogue " + catalogue.string() + " --to " + to.string(), dir_.path());
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("TwoPart: checksum mismatch for " + server_->url("q.tar.gz")), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(to / "TwoPart"));
  EXPECT_FALSE(fs::exists(to / ".extract-TwoPart"));
  // The first file, complete and right, stays for the next run; the wrong one is gone.
  EXPECT_TRUE(fs::exists(to / ".partial" / "TwoPart-db.tar.gz.part"));
  EXPECT_FALSE(fs::exists(to / ".partial" / "TwoPart-q.tar.gz.part"));
  // A bad --convert fails before any transfer.
  const CliResult bad = run_cli_with_stdout("download TwoPart --no-progress --catalogue " + catalogue.string() +
                                                " --to " + (dir_.path() / "d2").string() + " --convert kitti",
                                            dir_.path());
  EXPECT_EQ(bad.status, 1);
  EXPECT_NE(bad.err.find("no dataset writer named \"kitti\""), std::string::npos) << bad.err;
  EXPECT_FALSE(fs::exists(dir_.path() / "d2"));
}

}  // namespace
}  // namespace vprbench
