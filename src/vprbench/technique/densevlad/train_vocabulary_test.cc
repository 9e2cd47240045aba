#include "vprbench/technique/densevlad/train_vocabulary.h"

#include <algorithm>
#include <fstream>
#include <sstream>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <gtest/gtest.h>

#include "vprbench/core/error.h"
#include "vprbench/technique/densevlad/densevlad.h"
#include "vprbench/testing/test_support.h"

namespace vprbench::densevlad {
namespace {

// A small dataset folder of textured images (random blobs, one seed per image).
void write_textured_dataset(const std::filesystem::path& dir, int per_folder) {
  for (const char* part : {"query", "ref"}) {
    std::filesystem::create_directories(dir / part);
    for (int i = 0; i < per_folder; ++i) {
      cv::Mat img(48, 64, CV_8UC3, cv::Scalar(90, 90, 90));
      cv::RNG rng(static_cast<uint64_t>(i * 2 + (part[0] == 'r')) + 1);
      for (int k = 0; k < 25; ++k)
        cv::circle(img, {rng.uniform(0, 64), rng.uniform(0, 48)}, rng.uniform(2, 9),
                   cv::Scalar(rng.uniform(0, 255), rng.uniform(0, 255), rng.uniform(0, 255)), cv::FILLED);
      cv::imwrite((dir / part / (std::to_string(i) + ".png")).string(), img);
    }
  }
}

TrainVocabularyOptions small_options(const std::filesystem::path& dataset) {
  TrainVocabularyOptions o;
  o.datasets = {dataset};
  o.words = 8;
  o.dims = 64;
  o.max_descriptors = 4000;
  o.seed = 3;
  o.sift.image_width = 64;
  o.sift.image_height = 48;
  o.sift.bin_sizes = {3, 4};
  o.sift.step = 3;
  o.threads = 2;
  return o;
}

std::string slurp(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(TrainVocabulary, SmallDatasetDeterministicAndReadable) {
  testing::TempDir dir;
  write_textured_dataset(dir.path() / "ds", 6);
  const auto options = small_options(dir.path() / "ds");
  const TrainVocabularyResult a = train_vocabulary(options);
  EXPECT_EQ(a.images, 12u);
  EXPECT_LE(a.descriptors_sampled, 4000u);
  EXPECT_GE(a.descriptors_sampled, 8u);
  EXPECT_EQ(a.model.words(), 8);
  // 12 images give at most 11 whitened dims, and the notes say so.
  EXPECT_EQ(a.model.output_dims(), 11);
  ASSERT_EQ(a.notes.size(), 1u);
  EXPECT_NE(a.notes[0].find("kept 11 of the 64"), std::string::npos) << a.notes[0];

  write_vocabulary(dir.path() / "a.dvlad", a.model);
  const TrainVocabularyResult b = train_vocabulary(options);
  write_vocabulary(dir.path() / "b.dvlad", b.model);
  EXPECT_EQ(slurp(dir.path() / "a.dvlad"), slurp(dir.path() / "b.dvlad")) << "same seed, different bytes";

  auto other = options;
  other.seed = 4;
  write_vocabulary(dir.path() / "c.dvlad", train_vocabulary(other).model);
  EXPECT_NE(slurp(dir.path() / "a.dvlad"), slurp(dir.path() / "c.dvlad"));

  const DenseVladModel read = read_vocabulary(dir.path() / "a.dvlad");
  EXPECT_EQ(read.sift.bin_sizes, (std::vector<int>{3, 4}));
  EXPECT_NE(read.provenance.find("\"seed\":3"), std::string::npos) << read.provenance;
}

TEST(TrainVocabulary, MaxImagesTakesASeededSubsetInOrder) {
  std::vector<std::filesystem::path> images;
  for (int i = 0; i < 50; ++i) images.emplace_back(std::to_string(i) + ".png");
  EXPECT_EQ(subsample_images(images, 0, 1), images);   // 0 = all
  EXPECT_EQ(subsample_images(images, 50, 1), images);  // not below their number
  const auto a = subsample_images(images, 10, 1);
  ASSERT_EQ(a.size(), 10u);
  EXPECT_EQ(subsample_images(images, 10, 1), a) << "same seed, different subset";
  EXPECT_NE(subsample_images(images, 10, 2), a);
  std::vector<int> indices;
  for (const auto& p : a) indices.push_back(std::stoi(p.stem().string()));
  EXPECT_TRUE(std::is_sorted(indices.begin(), indices.end()));                   // the listing's order
  EXPECT_EQ(std::adjacent_find(indices.begin(), indices.end()), indices.end());  // no repeats

  testing::TempDir dir;
  write_textured_dataset(dir.path() / "d", 6);
  TrainVocabularyOptions o = small_options(dir.path() / "d");
  o.max_images = 5;
  const TrainVocabularyResult r = train_vocabulary(o);
  EXPECT_EQ(r.images, 5u);
  EXPECT_EQ(r.images_listed, 12u);
  EXPECT_EQ(r.model.output_dims(), 4);  // 5 images span 4 whitened dims
  ASSERT_FALSE(r.notes.empty());
  EXPECT_NE(r.notes[0].find("5 of the 12 images"), std::string::npos) << r.notes[0];
}

TEST(TrainVocabulary, BadInputIsOneLine) {
  testing::TempDir dir;
  auto o = small_options(dir.path() / "missing");
  EXPECT_THROW(train_vocabulary(o), Error);
  std::filesystem::create_directories(dir.path() / "empty" / "query");
  o = small_options(dir.path() / "empty");
  try {
    train_vocabulary(o);
    FAIL() << "no error for a dataset without images";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("no images"), std::string::npos) << e.what();
  }
  o.datasets.clear();
  EXPECT_THROW(train_vocabulary(o), Error);
  o = small_options(dir.path());
  o.words = 1;
  EXPECT_THROW(train_vocabulary(o), Error);
}

}  // namespace
}  // namespace vprbench::densevlad
