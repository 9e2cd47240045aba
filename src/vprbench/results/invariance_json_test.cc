// invariance.json: the header and keys of docs/results-format.md, a write -> read round trip of every field
// (NaN as null and back, an absent limit and shoelace), and one clear error naming the file and the place for
// bad documents.
#include "vprbench/results/invariance_json.h"

#include <cmath>
#include <fstream>

#include <gtest/gtest.h>

#include "vprbench/core/error.h"
#include "vprbench/testing/invariance_sample.h"
#include "vprbench/testing/test_support.h"

namespace vprbench::results {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// Equal, NaN equal to NaN.
void expect_same(double a, double b, const std::string& what) {
  if (std::isnan(a))
    EXPECT_TRUE(std::isnan(b)) << what << ": " << b;
  else
    EXPECT_EQ(a, b) << what;
}

void expect_same(const std::optional<double>& a, const std::optional<double>& b, const std::string& what) {
  ASSERT_EQ(a.has_value(), b.has_value()) << what;
  if (a) expect_same(*a, *b, what);
}

void expect_same_point(const InvariancePoint& a, const InvariancePoint& b, const std::string& where,
                       bool with_images = true) {
  expect_same(a.value, b.value, where + ".value");
  EXPECT_EQ(a.label, b.label) << where;
  if (with_images) {
    EXPECT_EQ(a.same_image, b.same_image) << where;
    EXPECT_EQ(a.different_image, b.different_image) << where;
  }
  expect_same(a.same_raw, b.same_raw, where + ".same_raw");
  expect_same(a.different_raw, b.different_raw, where + ".different_raw");
  expect_same(a.same, b.same, where + ".same");
  expect_same(a.different, b.different, where + ".different");
  expect_same(a.margin, b.margin, where + ".margin");
  EXPECT_EQ(a.same_missing, b.same_missing) << where;
  EXPECT_EQ(a.different_missing, b.different_missing) << where;
}

json read_json(const fs::path& file) {
  std::ifstream in(file);
  return json::parse(in);
}

void write(const fs::path& file, const std::string& text) { std::ofstream(file, std::ios::binary) << text; }

TEST(InvarianceJson, RoundTripKeepsEveryField) {
  const InvarianceDocument d = testing::sample_invariance_document();
  testing::TempDir dir;
  const fs::path file = dir.path() / "invariance.json";
  write_invariance_json(d, file);
  const InvarianceDocument back = read_invariance_json(file);

  EXPECT_EQ(back.vprbench_version, d.vprbench_version);
  EXPECT_EQ(back.created_utc, d.created_utc);
  EXPECT_EQ(back.command, d.command);
  EXPECT_EQ(back.protocol, d.protocol);
  EXPECT_EQ(back.machine, d.machine);
  EXPECT_EQ(back.complete, d.complete);
  ASSERT_EQ(back.sets.size(), 2u);
  for (std::size_t i = 0; i < d.sets.size(); ++i) {
    EXPECT_EQ(back.sets[i].name, d.sets[i].name);
    EXPECT_EQ(back.sets[i].path, d.sets[i].path);
    EXPECT_EQ(back.sets[i].layout, d.sets[i].layout);
    EXPECT_EQ(back.sets[i].keyframe, d.sets[i].keyframe);
    EXPECT_EQ(back.sets[i].images, d.sets[i].images);
    EXPECT_EQ(back.sets[i].missing_images, d.sets[i].missing_images);
  }
  ASSERT_EQ(back.runs.size(), 4u);
  for (std::size_t r = 0; r < d.runs.size(); ++r) {
    const InvarianceRun& a = d.runs[r];
    const InvarianceRun& b = back.runs[r];
    const std::string where = "runs[" + std::to_string(r) + "]";
    EXPECT_EQ(b.set, a.set) << where;
    EXPECT_EQ(b.technique.name, a.technique.name) << where;
    EXPECT_EQ(b.technique.spec, a.technique.spec) << where;
    expect_same(a.self_score, b.self_score, where + ".self_score");
    expect_same(a.timing.encode_s_per_image, b.timing.encode_s_per_image, where + ".t_e");
    expect_same(a.timing.match_s_per_pair, b.timing.match_s_per_pair, where + ".t_m");
    expect_same(a.timing.match_s_per_pair_float64, b.timing.match_s_per_pair_float64, where + ".t_m64");
    expect_same(a.timing.decode_s_per_image, b.timing.decode_s_per_image, where + ".decode");
    expect_same(a.timing.model_load_s, b.timing.model_load_s, where + ".model_load");
    expect_same(a.timing.encode_wall_s, b.timing.encode_wall_s, where + ".encode_wall");
    expect_same(a.timing.match_wall_s, b.timing.match_wall_s, where + ".match_wall");
    EXPECT_EQ(b.timing.source, a.timing.source) << where;
    EXPECT_EQ(b.notes, a.notes) << where;
    ASSERT_EQ(b.axes.size(), a.axes.size()) << where;
    for (std::size_t x = 0; x < a.axes.size(); ++x) {
      const std::string at = where + ".axes[" + std::to_string(x) + "]";
      EXPECT_EQ(b.axes[x].axis, a.axes[x].axis) << at;
      EXPECT_EQ(b.axes[x].unit, a.axes[x].unit) << at;
      expect_same(a.axes[x].area_between, b.axes[x].area_between, at + ".area_between");
      EXPECT_EQ(b.axes[x].limit, a.axes[x].limit) << at;
      expect_same(a.axes[x].shoelace, b.axes[x].shoelace, at + ".shoelace");
      EXPECT_EQ(b.axes[x].missing_images, a.axes[x].missing_images) << at;
      ASSERT_EQ(b.axes[x].points.size(), a.axes[x].points.size()) << at;
      for (std::size_t i = 0; i < a.axes[x].points.size(); ++i)
        expect_same_point(a.axes[x].points[i], b.axes[x].points[i], at + ".points[" + std::to_string(i) + "]");
    }
  }
}

// The sample covers what the round trip must carry: a limit and none, shoelace present and absent, NaN.
TEST(InvarianceJson, SampleCoversTheCases) {
  const InvarianceDocument d = testing::sample_invariance_document();
  bool limit = false, no_limit = false, shoelace = false, no_shoelace = false, nan_raw = false, missing = false;
  for (const auto& run : d.runs)
    for (const auto& axis : run.axes) {
      (axis.limit ? limit : no_limit) = true;
      (axis.shoelace ? shoelace : no_shoelace) = true;
      for (const auto& p : axis.points) {
        nan_raw |= std::isnan(p.same_raw);
        missing |= p.different_missing;
      }
    }
  EXPECT_TRUE(limit && no_limit && shoelace && no_shoelace && nan_raw && missing);
}

TEST(InvarianceJson, KeysOfTheFormat) {
  const InvarianceDocument d = testing::sample_invariance_document();
  testing::TempDir dir;
  write_invariance_json(d, dir.path() / "i.json");
  const json j = read_json(dir.path() / "i.json");
  EXPECT_EQ(j.at("format"), "vprbench-invariance");
  EXPECT_EQ(j.at("version"), 1);
  for (const char* key : {"vprbench_version", "created_utc", "command", "machine", "protocol", "complete"})
    EXPECT_TRUE(j.contains(key)) << key;
  const json& yaw = j.at("runs")[0].at("axes")[0];
  EXPECT_EQ(yaw.at("axis"), "yaw");
  EXPECT_EQ(yaw.at("steps"), 10);
  EXPECT_TRUE(yaw.at("area_between").is_null());  // NaN
  EXPECT_TRUE(yaw.at("points")[5].at("same_raw").is_null());
  // Construction: same_i = 1 - 0.1 i against a top different of 0.29 first falls to it or below at i = 8
  // (0.2 <= 0.29), the step of value 20 deg.
  EXPECT_EQ(yaw.at("limit"), 8);
  EXPECT_EQ(yaw.at("limit_value"), 20);
  EXPECT_EQ(yaw.at("shoelace"), 0);
  // CoHOG's exposure axis: no limit, no shoelace key.
  const json& exposure = j.at("runs")[1].at("axes")[1];
  EXPECT_TRUE(exposure.at("limit").is_null());
  EXPECT_FALSE(exposure.contains("limit_value"));
  EXPECT_FALSE(exposure.contains("shoelace"));
}

TEST(InvarianceJson, ShoelaceNullReadsBackAsNaN) {
  InvarianceDocument d = testing::sample_invariance_document();
  d.runs[0].axes[1].shoelace = std::nan("");
  testing::TempDir dir;
  write_invariance_json(d, dir.path() / "i.json");
  const auto back = read_invariance_json(dir.path() / "i.json");
  ASSERT_TRUE(back.runs[0].axes[1].shoelace.has_value());
  EXPECT_TRUE(std::isnan(*back.runs[0].axes[1].shoelace));
}

TEST(InvarianceJson, FindAndTechniques) {
  const InvarianceDocument d = testing::sample_invariance_document();
  EXPECT_EQ(d.techniques(), (std::vector<std::string>{"HOG", "CoHOG"}));
  ASSERT_NE(d.find("corridor-variations", "CoHOG"), nullptr);
  EXPECT_EQ(d.find("corridor-variations", "CoHOG")->technique.spec, "cohog:et=0.4");
  EXPECT_EQ(d.find("corridor-variations", "NetVLAD"), nullptr);
}

// Each bad document gives one Error naming the file and, where there is one, the place.
class InvarianceJsonBad : public ::testing::Test {
 protected:
  testing::TempDir dir;
  fs::path file = dir.path() / "invariance.json";

  json good() {
    write_invariance_json(testing::sample_invariance_document(), file);
    return read_json(file);
  }

  void expect_text_error(const std::string& text, const std::string& must_contain) {
    write(file, text);
    try {
      (void)read_invariance_json(file);
      ADD_FAILURE() << "no error for: " << must_contain;
    } catch (const Error& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(file.string()), std::string::npos) << what;
      EXPECT_NE(what.find(must_contain), std::string::npos) << what;
      EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    }
  }
  void expect_error(const json& j, const std::string& must_contain) { expect_text_error(j.dump(), must_contain); }
};

TEST_F(InvarianceJsonBad, NotJson) { expect_text_error("{\"format\": \"vprbench-invariance\", ", "not valid JSON"); }

TEST_F(InvarianceJsonBad, MissingFile) {
  try {
    (void)read_invariance_json(dir.path() / "absent.json");
    ADD_FAILURE();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("absent.json: cannot open"), std::string::npos) << e.what();
  }
}

TEST_F(InvarianceJsonBad, NotAnObject) { expect_text_error("[1, 2]", "top level: expected a JSON object"); }

TEST_F(InvarianceJsonBad, WrongFormatTag) {
  json j = good();
  j["format"] = "vprbench-results";
  expect_error(j, "format: \"vprbench-results\" is not \"vprbench-invariance\"");
  j.erase("format");
  expect_error(j, "top level: missing \"format\"");
}

TEST_F(InvarianceJsonBad, NewerVersion) {
  json j = good();
  j["version"] = 2;
  expect_error(j, "version: 2 is not a version this vprbench reads (1)");
}

TEST_F(InvarianceJsonBad, MistypedFields) {
  json j = good();
  j["runs"][0]["axes"][1]["points"][3]["same"] = "0.5";
  expect_error(j, "runs[0].axes[1].points[3].same: expected a number or null");
  j = good();
  j["complete"] = "yes";
  expect_error(j, "complete: expected true or false");
  j = good();
  j["runs"][1]["axes"][0]["limit"] = -1;
  expect_error(j, "runs[1].axes[0].limit: expected a non-negative integer");
  j = good();
  j["runs"][1]["axes"][0]["limit"] = 10;
  expect_error(j, "runs[1].axes[0].limit: step 10 is past the last of the 10 points");
  j = good();
  j["sets"][0]["images"] = 2.5;
  expect_error(j, "sets[0].images: expected a non-negative integer");
  j = good();
  j["runs"][0]["timing"]["encode_s_per_image"] = true;
  expect_error(j, "runs[0].timing.encode_s_per_image: expected a number or null");
  j = good();
  j["runs"][0]["notes"][1] = 3;
  expect_error(j, "runs[0].notes[1]: expected a string");
}

TEST_F(InvarianceJsonBad, MissingFields) {
  json j = good();
  j["runs"][2]["axes"][0]["points"][0].erase("margin");
  expect_error(j, "runs[2].axes[0].points[0]: missing \"margin\"");
  j = good();
  j.erase("runs");
  expect_error(j, "top level: missing \"runs\"");
  j = good();
  j["runs"][0]["axes"][0]["steps"] = 9;
  expect_error(j, "runs[0].axes[0].steps: says 9 but \"points\" holds 10");
}

TEST_F(InvarianceJsonBad, InconsistentNames) {
  json j = good();
  j["runs"][0]["set"] = "elsewhere";
  expect_error(j, "runs[0].set: \"elsewhere\" is not one of \"sets\"");
  j = good();
  j["runs"][1]["technique"]["name"] = "HOG";
  expect_error(j, "runs[1]: technique \"HOG\" appears twice on set \"corridor-variations\"");
  j = good();
  j["sets"][1]["name"] = "corridor-variations";
  expect_error(j, "sets[1]: set \"corridor-variations\" appears twice");
  j = good();
  j["runs"][0]["axes"][1]["axis"] = "yaw";
  expect_error(j, "runs[0].axes[1]: axis \"yaw\" appears twice");
  j = good();
  j["protocol"] = "paper";
  expect_error(j, "protocol: \"paper\" is not \"standard\" or \"vprbench\"");
}

}  // namespace
}  // namespace vprbench::results
