#include "vprbench/technique/descriptor_cache.h"

#include <gtest/gtest.h>

#include <fstream>

#include "vprbench/testing/test_support.h"

namespace vprbench {
namespace {

namespace fs = std::filesystem;

void cache_test_write(const fs::path& file, const std::string& bytes) {
  std::ofstream(file, std::ios::binary) << bytes;
}

Descriptor dense_row(float base, int dims) {
  Descriptor d;
  d.values = cv::Mat(1, dims, CV_32F);
  for (int j = 0; j < dims; ++j) d.values.at<float>(0, j) = base + static_cast<float>(j);
  return d;
}

TEST(DescriptorCache, FingerprintIsFnv1a64OfTheBytesAndTheirCount) {
  testing::TempDir dir;
  // FNV-1a 64 reference values: offset basis for no bytes, af63dc4c8601ec8c for "a" (the published test vectors).
  cache_test_write(dir.path() / "empty", "");
  cache_test_write(dir.path() / "a", "a");
  EXPECT_EQ(image_fingerprint(dir.path() / "empty"), "fnv1a64:cbf29ce484222325:0");
  EXPECT_EQ(image_fingerprint(dir.path() / "a"), "fnv1a64:af63dc4c8601ec8c:1");
  EXPECT_NE(testing::error_of([&] { image_fingerprint(dir.path() / "missing"); }).find("missing"), std::string::npos);
}

TEST(DescriptorCache, KeyDependsOnSpecAndVersion) {
  EXPECT_EQ(cache_key_name("hog", "hog:cell=8", "1.0"), cache_key_name("hog", "hog:cell=8", "1.0"));
  EXPECT_NE(cache_key_name("hog", "hog:cell=8", "1.0"), cache_key_name("hog", "hog:cell=16", "1.0"));
  EXPECT_NE(cache_key_name("hog", "hog:cell=8", "1.0"), cache_key_name("hog", "hog:cell=8", "1.1"));
  EXPECT_EQ(cache_key_name("hog", "hog:cell=8", "1.0").rfind("hog-", 0), 0u);
}

TEST(DescriptorCache, DenseChunksRoundTripAcrossReopening) {
  testing::TempDir dir;
  {
    DescriptorCache cache(dir.path(), "t", "t:x=1", "9.9");
    EXPECT_EQ(cache.size(), 0u);
    cache.write_chunk({{"fp-a", dense_row(1, 4), 0.5, 0.1, ""}, {"fp-b", dense_row(10, 4), 0.25, 0.2, "truncated"}},
                      "eval");
    cache.write_chunk({{"fp-c", dense_row(100, 4), 0.125, 0.3, ""}}, "eval");
  }
  DescriptorCache cache(dir.path(), "t", "t:x=1", "9.9");
  EXPECT_EQ(cache.size(), 3u);
  EXPECT_TRUE(cache.contains("fp-b"));
  const auto got = cache.load({"fp-c", "fp-a", "fp-b"});
  ASSERT_EQ(got.size(), 3u);
  EXPECT_EQ(got[0].descriptor.values.at<float>(0, 3), 103.0f);
  EXPECT_EQ(got[1].descriptor.values.at<float>(0, 0), 1.0f);
  EXPECT_EQ(got[2].descriptor.values.cols, 4);
  EXPECT_EQ(got[2].descriptor.values.type(), CV_32F);
  EXPECT_EQ(got[2].encode_s, 0.25);
  EXPECT_EQ(got[2].decode_s, 0.2);
  EXPECT_EQ(got[2].damage, "truncated");
  EXPECT_TRUE(got[2].descriptor.weights.empty());
  EXPECT_NE(testing::error_of([&] { cache.load({"fp-z"}); }).find("fp-z"), std::string::npos);
}

TEST(DescriptorCache, MultiRowDescriptorsKeepTheirRowsAndWeights) {
  testing::TempDir dir;
  Descriptor a, b;
  a.values = (cv::Mat_<float>(2, 3) << 1, 2, 3, 4, 5, 6);
  a.weights = (cv::Mat_<double>(1, 2) << 0.5, 0.25);
  b.values = (cv::Mat_<float>(3, 3) << 7, 8, 9, 10, 11, 12, 13, 14, 15);
  b.weights = (cv::Mat_<double>(1, 3) << 1, 0, 1);
  {
    DescriptorCache cache(dir.path(), "cohog", "cohog:et=0.5", "1");
    cache.write_chunk({{"a", a, 1, 1, ""}, {"b", b, 2, 2, ""}}, "eval");
  }
  DescriptorCache cache(dir.path(), "cohog", "cohog:et=0.5", "1");
  const auto got = cache.load({"b", "a"});
  EXPECT_EQ(cv::norm(got[0].descriptor.values, b.values, cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::norm(got[1].descriptor.values, a.values, cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::norm(got[0].descriptor.weights, b.weights, cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::norm(got[1].descriptor.weights, a.weights, cv::NORM_INF), 0.0);
  EXPECT_EQ(got[1].descriptor.weights.type(), CV_64F);
}

TEST(DescriptorCache, AChunkWithoutItsIndexDoesNotCount) {
  testing::TempDir dir;
  fs::path folder;
  {
    DescriptorCache cache(dir.path(), "t", "t", "1");
    cache.write_chunk({{"a", dense_row(1, 2), 1, 1, ""}}, "eval");
    folder = cache.folder();
  }
  // A writer killed between its arrays and its index leaves arrays alone: what a killed run looks like.
  for (const auto& e : fs::directory_iterator(folder))
    if (e.path().extension() == ".json" && e.path().filename() != "key.json") fs::remove(e.path());
  DescriptorCache cache(dir.path(), "t", "t", "1");
  EXPECT_EQ(cache.size(), 0u);
}

TEST(DescriptorCache, ShardsMustBeCompleteAndMatchTheImages) {
  testing::TempDir dir;
  const std::vector<std::string> prints = {"p0", "p1", "p2", "p3", "p4"};
  const fs::path key = dir.path() / cache_key_name("hog", "hog", "1");
  fs::create_directories(key);
  auto marker = [&](std::size_t i, std::size_t n, const std::string& spec = "hog") {
    ShardMarker m{spec, "1", "corridor", i, n, prints.size(), 0, 0, {}};
    std::tie(m.begin, m.end) = shard_range(i, n, prints.size());
    m.fingerprints.assign(prints.begin() + static_cast<long>(m.begin), prints.begin() + static_cast<long>(m.end));
    return m;
  };
  // No shard at all: an ordinary cache, nothing to check.
  EXPECT_EQ(testing::error_of([&] { check_cache_shards(dir.path(), key, "hog", "1", "corridor", prints); }), "");
  write_shard_marker(key, marker(0, 3));
  write_shard_marker(key, marker(2, 3));
  const auto missing = testing::error_of([&] { check_cache_shards(dir.path(), key, "hog", "1", "corridor", prints); });
  EXPECT_NE(missing.find("missing shards 1/3"), std::string::npos) << missing;
  EXPECT_EQ(missing.find('\n'), std::string::npos);
  write_shard_marker(key, marker(1, 3));
  EXPECT_EQ(testing::error_of([&] { check_cache_shards(dir.path(), key, "hog", "1", "corridor", prints); }), "");
  // An image changed since its shard was encoded.
  auto changed = prints;
  changed[3] = "p3-new";
  const auto stale = testing::error_of([&] { check_cache_shards(dir.path(), key, "hog", "1", "corridor", changed); });
  EXPECT_NE(stale.find("shard 2/3 image 3 has another content"), std::string::npos) << stale;
  // Another spec (or version) for the same dataset: named.
  const fs::path other = dir.path() / cache_key_name("hog", "hog:cell=16", "1");
  const auto wrong =
      testing::error_of([&] { check_cache_shards(dir.path(), other, "hog:cell=16", "1", "corridor", prints); });
  EXPECT_NE(wrong.find("no shards of 'hog:cell=16' (vprbench 1)"), std::string::npos) << wrong;
  EXPECT_NE(wrong.find("encoded with 'hog' (vprbench 1)"), std::string::npos) << wrong;
  // Another dataset is not concerned.
  EXPECT_EQ(testing::error_of([&] { check_cache_shards(dir.path(), other, "hog:cell=16", "1", "nordland", prints); }),
            "");
}

TEST(DescriptorCache, ShardRangesCoverEveryImageOnce) {
  std::size_t next = 0;
  for (std::size_t i = 0; i < 7; ++i) {
    const auto [begin, end] = shard_range(i, 7, 20);
    EXPECT_EQ(begin, next);
    next = end;
  }
  EXPECT_EQ(next, 20u);
}

}  // namespace
}  // namespace vprbench
