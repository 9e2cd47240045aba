// .npz reading: archives written here through libarchive (stored and deflated, so the test always runs),
// real np.savez / np.savez_compressed files made by /usr/bin/python3 + numpy where available, and broken ones.
#include "vprbench/io/npz.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <string>

#include "vprbench/core/error.h"
#include "vprbench/testing/npz_writer.h"
#include "vprbench/testing/test_support.h"

namespace vprbench {
namespace {

namespace fs = std::filesystem;
using testing::TempDir;

std::string error_of(const fs::path& file) {
  try {
    read_npz(file);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

// query: (2, 3) float32 0..5; ref: (1, 3) float16 {1, -2, 0.5}; notes.txt: not an array.
std::vector<std::pair<std::string, std::string>> members() {
  const float query[6] = {0, 1, 2, 3, 4, 5};
  const std::uint16_t ref[3] = {0x3c00, 0xc000, 0x3800};
  return {{"query.npy", testing::npy_file_bytes("<f4", {2, 3}, query, sizeof(query))},
          {"ref.npy", testing::npy_file_bytes("<f2", {1, 3}, ref, sizeof(ref))},
          {"notes.txt", "not an array"}};
}

TEST(Npz, StoredAndDeflatedArchivesWrittenHere) {
  TempDir dir;
  for (const bool compressed : {false, true}) {
    SCOPED_TRACE(compressed ? "deflated" : "stored");
    const fs::path file = dir.path() / (compressed ? "deflated.npz" : "stored.npz");
    testing::write_npz(file, members(), compressed);
    // Everything but notes.txt, which is listed under its own name but never decoded.
    const NpzArchive npz = read_npz(file, [](const std::string& name) { return name != "notes.txt"; });
    EXPECT_EQ(npz.names, (std::vector<std::string>{"query", "ref", "notes.txt"}));
    ASSERT_EQ(npz.arrays.size(), 2u);
    const NpyArray& q = npz.arrays.at("query");
    EXPECT_EQ(q.shape, (std::vector<std::size_t>{2, 3}));
    EXPECT_EQ(q.to_doubles(), (std::vector<double>{0, 1, 2, 3, 4, 5}));
    const NpyArray& r = npz.arrays.at("ref");
    EXPECT_EQ(r.item_size, 2u);
    EXPECT_EQ(r.to_doubles(), (std::vector<double>{1, -2, 0.5}));
    // Without a filter every member is decoded, and the text member is refused by name.
    const std::string msg = error_of(file);
    EXPECT_NE(msg.find(file.string() + ": array 'notes.txt': not an npy file"), std::string::npos) << msg;
  }
  EXPECT_LT(fs::file_size(dir.path() / "deflated.npz"), fs::file_size(dir.path() / "stored.npz"));
}

TEST(Npz, NumpySavezAndSavezCompressed) {
  if (!fs::exists("/usr/bin/python3") || std::system("/usr/bin/python3 -c 'import numpy' >/dev/null 2>&1") != 0)
    GTEST_SKIP() << "/usr/bin/python3 with numpy not found; skipping numpy-written .npz files";
  TempDir dir;
  const std::string script =
      "import sys, numpy as np\n"
      "d = sys.argv[1]\n"
      "q = np.arange(12, dtype=np.float32).reshape(4, 3) / 8\n"
      "np.savez(d + '/plain.npz', query=q.astype(np.float16), ref=q[:2].astype('>f8'))\n"
      "np.savez_compressed(d + '/compressed.npz', queries_descriptors=np.repeat(q, 50, axis=0),\n"
      "                    database_descriptors=np.asfortranarray(q.T))\n";
  std::ofstream(dir.path() / "make.py") << script;
  ASSERT_EQ(std::system(("/usr/bin/python3 " + (dir.path() / "make.py").string() + " " + dir.path().string()).c_str()),
            0);
  const NpzArchive plain = read_npz(dir.path() / "plain.npz");
  EXPECT_EQ(plain.names, (std::vector<std::string>{"query", "ref"}));
  ASSERT_EQ(plain.arrays.at("query").shape, (std::vector<std::size_t>{4, 3}));
  EXPECT_EQ(plain.arrays.at("query").item_size, 2u);
  EXPECT_EQ(plain.arrays.at("query").as_double(11), 11.0 / 8);
  EXPECT_EQ(plain.arrays.at("ref").as_double(5), 5.0 / 8);
  const NpzArchive compressed = read_npz(dir.path() / "compressed.npz");
  const NpyArray& many = compressed.arrays.at("queries_descriptors");
  ASSERT_EQ(many.shape, (std::vector<std::size_t>{200, 3}));
  EXPECT_EQ(many.as_double(199 * 3 + 2), 11.0 / 8);
  const NpyArray& transposed = compressed.arrays.at("database_descriptors");
  ASSERT_EQ(transposed.shape, (std::vector<std::size_t>{3, 4}));
  EXPECT_EQ(transposed.as_double(1 * 4 + 2), 7.0 / 8);  // q.T[1, 2] = q[2, 1]
}

TEST(Npz, BadFilesNameTheFileAndTheProblem) {
  TempDir dir;
  EXPECT_NE(error_of(dir.path() / "missing.npz").find("does not exist"), std::string::npos);
  EXPECT_NE(error_of(dir.path()).find("is a folder"), std::string::npos);
  const fs::path text = dir.path() / "text.npz";
  std::ofstream(text) << "query,refs\n0,1\n";
  std::string msg = error_of(text);
  EXPECT_NE(msg.find(text.string() + ": "), std::string::npos) << msg;
  EXPECT_NE(msg.find("npz"), std::string::npos) << msg;

  // An archive cut short: the zip directory at its end is gone, and so is half the member.
  const fs::path cut = dir.path() / "cut.npz";
  const float big[4096] = {};
  testing::write_npz(cut, {{"query.npy", testing::npy_file_bytes("<f4", {4096}, big, sizeof(big))}}, false);
  fs::resize_file(cut, fs::file_size(cut) / 2);
  msg = error_of(cut);
  EXPECT_NE(msg.find(cut.string() + ": "), std::string::npos) << msg;
  EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;

  const fs::path twice = dir.path() / "twice.npz";
  const auto m = members();
  testing::write_npz(twice, {m[0], m[0]}, true);
  EXPECT_NE(error_of(twice).find("array 'query': appears twice"), std::string::npos) << error_of(twice);
}

}  // namespace
}  // namespace vprbench
