// The generator end to end on a small synthetic source dataset: determinism (byte-identical files whatever
// the threads), the keyframe at every axis's zero step, layout.json against the agreed schema, the built-in
// namings' file names, variations.csv, and the refusals of --out.
#include "vprbench/dataset/variations/make_variations.h"

#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "vprbench/core/error.h"
#include "vprbench/dataset/synthetic_dataset.h"
#include "vprbench/testing/test_support.h"

namespace vprbench {
namespace {

namespace fs = std::filesystem;

std::string read_all(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

// Every file under `root`, by its path relative to root, with its bytes.
std::map<std::string, std::string> files_under(const fs::path& root) {
  std::map<std::string, std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(root))
    if (entry.is_regular_file()) files[fs::relative(entry.path(), root).generic_string()] = read_all(entry.path());
  return files;
}

// 8 places of the synthetic route, 96 x 72 PNG: textured, so that every variation shows.
fs::path synthetic_source(const fs::path& dir) {
  SyntheticDatasetOptions options;
  options.frames = 8;
  options.width = 96;
  options.height = 72;
  write_synthetic_dataset(dir / "route", options);
  return dir / "route";
}

MakeVariationsOptions options_for(const fs::path& from, const fs::path& out) {
  MakeVariationsOptions options;
  options.from = from;
  options.out = out;
  options.threads = 2;
  return options;
}

std::vector<std::string> csv_lines(const fs::path& file) {
  std::ifstream in(file);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

class MakeVariations : public ::testing::Test {
 protected:
  testing::TempDir dir;
  fs::path source = synthetic_source(dir.path());
};

TEST_F(MakeVariations, SameOptionsGiveByteIdenticalSetsWhateverTheThreads) {
  MakeVariationsOptions one = options_for(source, dir.path() / "one");
  one.threads = 1;
  MakeVariationsOptions two = options_for(source, dir.path() / "two");
  two.threads = 3;
  const MakeVariationsSummary summary = make_variations(one);
  make_variations(two);
  const auto a = files_under(dir.path() / "one"), b = files_under(dir.path() / "two");
  EXPECT_EQ(a.size(), summary.images + 2);  // + variations.csv and layout.json
  ASSERT_EQ(a.size(), b.size());
  for (const auto& [name, bytes] : a) {
    ASSERT_TRUE(b.count(name)) << name;
    EXPECT_TRUE(bytes == b.at(name)) << name << " differs between the two runs";
  }
  // Another seed changes the noisy images and nothing else (but the seed in layout.json).
  MakeVariationsOptions other = options_for(source, dir.path() / "other");
  other.seed = 2;
  make_variations(other);
  const auto c = files_under(dir.path() / "other");
  for (const auto& [name, bytes] : a) {
    const bool noisy = name.find("/noise_") != std::string::npos;
    if (noisy || name == "layout.json" || name == "variations.csv") {
      if (noisy) {
        EXPECT_FALSE(bytes == c.at(name)) << name;
      }
    } else {
      EXPECT_TRUE(bytes == c.at(name)) << name;
    }
  }
}

TEST_F(MakeVariations, LayoutJsonFollowsTheSchemaAndStartsEveryAxisAtTheKeyframe) {
  const fs::path out = dir.path() / "set";
  const MakeVariationsSummary summary = make_variations(options_for(source, out));
  EXPECT_EQ(summary.place_a, 2u);  // 8 refs: R / 4 and 3 R / 4
  EXPECT_EQ(summary.place_b, 6u);
  std::ifstream in(out / "layout.json");
  const auto layout = nlohmann::json::parse(in);
  EXPECT_EQ(layout.at("format"), "vprbench-variations");
  EXPECT_EQ(layout.at("version"), 1);
  EXPECT_EQ(layout.at("name"), "route-variations");
  const std::string keyframe = layout.at("keyframe");
  std::set<std::string> names;
  for (const auto& axis : layout.at("axes")) {
    names.insert(axis.at("name").get<std::string>());
    EXPECT_TRUE(axis.at("unit").is_string());
    ASSERT_GE(axis.at("steps").size(), 2u);
    EXPECT_EQ(axis.at("steps")[0].at("same"), keyframe) << axis.at("name");
    for (const auto& step : axis.at("steps")) {
      EXPECT_TRUE(step.at("value").is_number());
      for (const char* key : {"same", "different"}) {
        const std::string path = step.at(key);
        EXPECT_FALSE(fs::path(path).is_absolute()) << path;
        EXPECT_EQ(path.find(".."), std::string::npos) << path;
        EXPECT_EQ(path.find('\\'), std::string::npos) << path;
        EXPECT_TRUE(fs::is_regular_file(out / path)) << path;
      }
    }
  }
  for (const char* axis :
       {"yaw", "pitch", "forward", "lateral", "exposure", "gamma", "light", "colour-temperature", "noise"})
    EXPECT_TRUE(names.count(axis)) << axis;
  EXPECT_EQ(layout.at("source").at("place_a").at("ref"), 2);
  EXPECT_EQ(layout.at("source").at("seed"), 1);

  // The keyframe is place A's photograph, pixel for pixel, and B's base is place B's.
  const cv::Mat key = cv::imread((out / keyframe).string()), ref2 = cv::imread((source / "ref" / "2.png").string());
  EXPECT_EQ(cv::norm(key, ref2, cv::NORM_INF), 0);
  const cv::Mat b = cv::imread((out / "B/base.png").string()), ref6 = cv::imread((source / "ref" / "6.png").string());
  EXPECT_EQ(cv::norm(b, ref6, cv::NORM_INF), 0);
  // A varied image is varied.
  EXPECT_GT(cv::norm(cv::imread((out / "A/yaw_05.png").string()), key, cv::NORM_L1), 0);

  // variations.csv: one row per image written, with every parameter.
  const auto lines = csv_lines(out / "variations.csv");
  ASSERT_FALSE(lines.empty());
  EXPECT_EQ(lines[0],
            "place,file,axis,value,label,yaw_deg,pitch_deg,forward_m,lateral_m,zoom,ev,gamma,light_azimuth_deg,"
            "light_elevation_deg,kelvin,snr_db,noise_seed");
  EXPECT_EQ(lines.size(), summary.images + 1);
  std::size_t on_disk = 0;
  for (const auto& entry : fs::recursive_directory_iterator(out))
    on_disk += entry.is_regular_file() && entry.path().extension() == ".png";
  EXPECT_EQ(on_disk, summary.images);
  bool found = false;
  for (const auto& line : lines)
    if (line.rfind("A,A/forward_02.png,forward,1,forward+1m,0,0,1,0,", 0) == 0) found = true;
  EXPECT_TRUE(found) << "no row for A/forward_02.png with forward 1 m";
}

TEST_F(MakeVariations, PointFeaturesNamingWritesTheAxesImages) {
  MakeVariationsOptions options = options_for(source, dir.path() / "pf");
  options.plan.naming = VariationNaming::kPointFeatures;
  const MakeVariationsSummary summary = make_variations(options);
  EXPECT_EQ(summary.images, 2u * 137);
  for (const char* file : {"SET001/Img001_01.bmp", "SET001/Img119_01.bmp", "SET001/Img001_19.bmp",
                           "SET002/Img050_01.bmp", "SET002/Img001_02.bmp", "variations.csv", "variations.json"})
    EXPECT_TRUE(fs::is_regular_file(dir.path() / "pf" / file)) << file;
  EXPECT_FALSE(fs::exists(dir.path() / "pf" / "SET001/Img002_02.bmp"));
  EXPECT_FALSE(fs::exists(dir.path() / "pf" / "layout.json"));
  std::size_t bmps = 0;
  for (const auto& entry : fs::recursive_directory_iterator(dir.path() / "pf"))
    bmps += entry.path().extension() == ".bmp";
  EXPECT_EQ(bmps, 2u * 137);
  std::ifstream in(dir.path() / "pf" / "variations.json");
  const auto about = nlohmann::json::parse(in);
  EXPECT_EQ(about.at("naming"), "pointfeatures");
  EXPECT_EQ(about.at("keyframe"), "SET001/Img001_01.bmp");
}

TEST_F(MakeVariations, PointFeaturesFullGridWritesAll119By19) {
  MakeVariationsOptions options = options_for(source, dir.path() / "grid");
  options.plan.naming = VariationNaming::kPointFeatures;
  options.plan.full_grid = true;
  options.width = 24;
  options.height = 18;
  EXPECT_EQ(make_variations(options).images, 2u * 119 * 19);
  EXPECT_TRUE(fs::is_regular_file(dir.path() / "grid" / "SET002" / "Img077_13.bmp"));
  EXPECT_EQ(cv::imread((dir.path() / "grid" / "SET002" / "Img077_13.bmp").string()).size(), cv::Size(24, 18));
}

TEST_F(MakeVariations, QutAndMitNamings) {
  MakeVariationsOptions qut = options_for(source, dir.path() / "qut");
  qut.plan.naming = VariationNaming::kQutMultilane;
  EXPECT_EQ(make_variations(qut).images, 30u);
  for (int i = 0; i < 15; ++i)
    for (const char* place : {"Place1", "Place2"})
      EXPECT_TRUE(fs::is_regular_file(dir.path() / "qut" / place / (std::to_string(i) + ".jpg"))) << place << i;
  MakeVariationsOptions mit = options_for(source, dir.path() / "mit");
  mit.plan.naming = VariationNaming::kMitMultiIllum;
  EXPECT_EQ(make_variations(mit).images, 50u);
  for (int k = 0; k < 25; ++k)
    for (const char* room : {"room1", "room2"})
      EXPECT_TRUE(fs::is_regular_file(dir.path() / "mit" / room / ("dir_" + std::to_string(k) + "_mip2.jpg")));
}

TEST_F(MakeVariations, RefusesANonEmptyOutUnlessItIsAnEarlierSetAndForced) {
  const fs::path out = dir.path() / "out";
  fs::create_directories(out);
  std::ofstream(out / "notes.txt") << "mine";
  try {
    make_variations(options_for(source, out));
    FAIL() << "wrote into a non-empty folder";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("not empty"), std::string::npos) << e.what();
  }
  MakeVariationsOptions forced = options_for(source, out);
  forced.force = true;
  EXPECT_THROW(make_variations(forced), Error);  // not a set make-dataset wrote
  EXPECT_TRUE(fs::exists(out / "notes.txt"));

  // An empty folder is fine; a second run over the finished set needs --force, which replaces it.
  const fs::path set = dir.path() / "set";
  fs::create_directories(set);
  MakeVariationsOptions first = options_for(source, set);
  first.plan.axes = {"yaw"};
  make_variations(first);
  EXPECT_THROW(make_variations(first), Error);
  MakeVariationsOptions again = options_for(source, set);
  again.plan.axes = {"gamma"};
  again.force = true;
  make_variations(again);
  EXPECT_TRUE(fs::exists(set / "A" / "gamma_01.png"));
  EXPECT_FALSE(fs::exists(set / "A" / "yaw_01.png"));
  for (const auto& entry : fs::directory_iterator(dir.path()))
    EXPECT_EQ(entry.path().filename().string().find(".partial-"), std::string::npos) << entry.path();
}

TEST_F(MakeVariations, RefusesBadPlacesAndSources) {
  MakeVariationsOptions options = options_for(source, dir.path() / "x");
  options.place_a = 3;
  options.place_b = 3;
  EXPECT_THROW(make_variations(options), Error);
  options.place_b = 8;  // refs are 0..7
  EXPECT_THROW(make_variations(options), Error);
  options = options_for(dir.path() / "nowhere", dir.path() / "x");
  EXPECT_THROW(make_variations(options), Error);
  EXPECT_FALSE(fs::exists(dir.path() / "x"));
}

TEST(MakeVariationsCorridor, BuildsTheLayoutJsonSetFromCorridor) {
  VPRBENCH_REQUIRE_SHARED(corridor, "datasets/corridor");
  testing::TempDir dir;
  MakeVariationsOptions options = options_for(corridor, dir.path() / "corridor-variations");
  const MakeVariationsSummary summary = make_variations(options);
  EXPECT_EQ(summary.place_a, 27u);  // 111 refs: 111 / 4 and 3 * 111 / 4
  EXPECT_EQ(summary.place_b, 83u);
  EXPECT_EQ(cv::Size(summary.width, summary.height), cv::Size(160, 120));
  std::ifstream in(dir.path() / "corridor-variations" / "layout.json");
  const auto layout = nlohmann::json::parse(in);
  EXPECT_EQ(layout.at("axes").size(), 9u);
  const cv::Mat key = cv::imread((dir.path() / "corridor-variations" / "A" / "base.png").string());
  const cv::Mat ref = cv::imread((corridor / "ref" / "27.jpg").string());
  EXPECT_EQ(cv::norm(key, ref, cv::NORM_INF), 0);
}

}  // namespace
}  // namespace vprbench
