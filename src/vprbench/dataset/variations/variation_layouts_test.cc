// The variation-set layouts: each built-in naming detected from a folder the test builds (empty files: no
// image is decoded here), its steps, values and paths; the other-SET rule of pointfeatures; layout.json read
// strictly; and the errors of detection.
#include "vprbench/dataset/variations/variation_layouts.h"

#include <gtest/gtest.h>

#include <fstream>

#include "vprbench/core/error.h"
#include "vprbench/testing/test_support.h"

namespace vprbench {
namespace {

namespace fs = std::filesystem;
using vprbench::testing::TempDir;

void touch(const fs::path& file) {
  fs::create_directories(file.parent_path());
  std::ofstream(file) << "";
}

void write(const fs::path& file, const std::string& text) {
  fs::create_directories(file.parent_path());
  std::ofstream(file) << text;
}

using testing::error_of;

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

TEST(VariationLayouts, TableListsEachLayoutOnce) {
  std::vector<std::string> names;
  for (const auto& layout : variation_layouts()) {
    names.push_back(layout.name);
    EXPECT_TRUE(!layout.description.empty() && !layout.looks_for.empty()) << layout.name;
  }
  EXPECT_EQ(names, (std::vector<std::string>{"pointfeatures", "qut-multilane", "mit-multiillum", "layout.json"}));
}

TEST(VariationLayouts, PointFeaturesNamingWithSet004AsTheOriginal) {
  TempDir dir;
  const fs::path root = dir.path() / "pf";
  touch(root / "SET001/Img001_01.bmp");  // the keyframe: the only file that must exist
  fs::create_directories(root / "SET002");
  fs::create_directories(root / "SET004");
  fs::create_directories(root / "SET007");

  const VariationSet set = load_variation_set(root);
  EXPECT_EQ(set.layout, "pointfeatures");
  EXPECT_EQ(set.name, "pf");
  EXPECT_EQ(set.root, root);
  EXPECT_EQ(set.keyframe, "SET001/Img001_01.bmp");
  ASSERT_EQ(set.axes.size(), 2u);

  const VariationAxis& viewpoint = set.axes[0];
  EXPECT_EQ(viewpoint.name, "viewpoint");
  EXPECT_EQ(viewpoint.unit, "position");
  ASSERT_EQ(viewpoint.steps.size(), 119u);
  EXPECT_EQ(viewpoint.steps[0].value, 1.0);
  EXPECT_EQ(viewpoint.steps[0].same_image, "SET001/Img001_01.bmp");  // step 1 is the keyframe itself
  EXPECT_EQ(viewpoint.steps[0].different_image, "SET004/Img001_01.bmp");
  EXPECT_EQ(viewpoint.steps[11].value, 12.0);
  EXPECT_EQ(viewpoint.steps[11].label, "Img012_01");
  EXPECT_EQ(viewpoint.steps[11].same_image, "SET001/Img012_01.bmp");
  EXPECT_EQ(viewpoint.steps[118].value, 119.0);
  EXPECT_EQ(viewpoint.steps[118].different_image, "SET004/Img119_01.bmp");

  const VariationAxis& illumination = set.axes[1];
  EXPECT_EQ(illumination.name, "illumination");
  EXPECT_EQ(illumination.unit, "state");
  ASSERT_EQ(illumination.steps.size(), 19u);
  EXPECT_EQ(illumination.steps[0].same_image, "SET001/Img001_01.bmp");
  EXPECT_EQ(illumination.steps[4].value, 5.0);
  EXPECT_EQ(illumination.steps[4].label, "Img001_05");
  EXPECT_EQ(illumination.steps[4].same_image, "SET001/Img001_05.bmp");
  EXPECT_EQ(illumination.steps[18].different_image, "SET004/Img001_19.bmp");
}

TEST(VariationLayouts, PointFeaturesOtherSetIsTheNextAfterSet001WithoutSet004) {
  TempDir dir;
  const fs::path root = dir.path();
  touch(root / "SET001/Img001_01.bmp");
  fs::create_directories(root / "SET000");  // before SET001 in name order
  fs::create_directories(root / "SET009");
  fs::create_directories(root / "SET003");
  fs::create_directories(root / "notaset");
  touch(root / "SET002");  // a file, not a folder: not a SET
  EXPECT_EQ(load_variation_set(root).axes[0].steps[0].different_image, "SET003/Img001_01.bmp");

  // Only a SET before SET001: wrap round to it.
  fs::remove_all(root / "SET003");
  fs::remove_all(root / "SET009");
  EXPECT_EQ(load_variation_set(root).axes[1].steps[2].different_image, "SET000/Img001_03.bmp");

  // No second SET: an error naming the folder.
  fs::remove_all(root / "SET000");
  EXPECT_EQ(error_of([&] { load_variation_set(root); }),
            root.string() + ": pointfeatures needs a second SETnnn folder for the different place, found only SET001");
}

TEST(VariationLayouts, QutMultilaneNaming) {
  TempDir dir;
  const fs::path root = dir.path() / "qut";
  touch(root / "Place1/0.jpg");
  fs::create_directories(root / "Place2");
  const VariationSet set = load_variation_set(root);
  EXPECT_EQ(set.layout, "qut-multilane");
  EXPECT_EQ(set.keyframe, "Place1/0.jpg");
  ASSERT_EQ(set.axes.size(), 1u);
  EXPECT_EQ(set.axes[0].name, "viewpoint");
  EXPECT_EQ(set.axes[0].unit, "position");
  ASSERT_EQ(set.axes[0].steps.size(), 15u);
  for (int i = 0; i < 15; ++i) {
    const VariationStep& step = set.axes[0].steps[static_cast<std::size_t>(i)];
    EXPECT_EQ(step.value, static_cast<double>(i));
    const std::string image = std::to_string(i) + ".jpg";
    EXPECT_EQ(step.same_image, "Place1/" + image);
    EXPECT_EQ(step.different_image, "Place2/" + image);
  }

  // Half a set is this layout's, which names what is missing.
  fs::remove_all(root / "Place2");
  EXPECT_EQ(error_of([&] { load_variation_set(root); }),
            (root / "Place2").string() + ": is not a folder (qut-multilane: Place2/ holds the different place)");
}

TEST(VariationLayouts, MitMultiIllumNamingTakesTheFirstTwoRoomsInNameOrder) {
  TempDir dir;
  const fs::path root = dir.path() / "mit";
  touch(root / "kitchen/dir_0_mip2.jpg");
  touch(root / "bedroom/dir_0_mip2.jpg");
  touch(root / "office/dir_0_mip2.jpg");
  fs::create_directories(root / "attic");  // no dir_0_mip2.jpg: not a room
  const VariationSet set = load_variation_set(root);
  EXPECT_EQ(set.layout, "mit-multiillum");
  EXPECT_EQ(set.keyframe, "bedroom/dir_0_mip2.jpg");
  ASSERT_EQ(set.axes.size(), 1u);
  EXPECT_EQ(set.axes[0].name, "illumination");
  EXPECT_EQ(set.axes[0].unit, "flash direction");
  ASSERT_EQ(set.axes[0].steps.size(), 25u);
  EXPECT_EQ(set.axes[0].steps[0].same_image, "bedroom/dir_0_mip2.jpg");
  EXPECT_EQ(set.axes[0].steps[24].value, 24.0);
  EXPECT_EQ(set.axes[0].steps[24].label, "dir_24");
  EXPECT_EQ(set.axes[0].steps[24].same_image, "bedroom/dir_24_mip2.jpg");
  EXPECT_EQ(set.axes[0].steps[24].different_image, "kitchen/dir_24_mip2.jpg");

  fs::remove_all(root / "kitchen");
  fs::remove_all(root / "office");
  EXPECT_EQ(error_of([&] { load_variation_set(root); }),
            root.string() + ": mit-multiillum needs two room folders holding dir_0_mip2.jpg, found only bedroom/");
}

const char* const kGoodLayout = R"({
  "format": "vprbench-variations", "version": 1, "name": "corridor-variations",
  "keyframe": "A/keyframe.png",
  "axes": [
    {"name": "yaw", "unit": "deg",
     "steps": [{"value": 0, "label": "yaw+0", "same": "A/yaw_00.png", "different": "B/yaw_00.png"},
               {"value": 7.5, "same": "./A//yaw_01.png", "different": "B/yaw_01.png"},
               {"value": -2, "same": "A/yaw_02.png", "different": "B/yaw_02.png"}]},
    {"name": "exposure", "unit": "EV",
     "steps": [{"value": 1, "same": "A/ev.png", "different": "B/ev.png"}]}
  ],
  "source": {"from": "corridor", "seed": 7}
})";

TEST(VariationLayouts, LayoutJsonReadsAxesInTheGivenOrder) {
  TempDir dir;
  const fs::path root = dir.path() / "gen";
  write(root / "layout.json", kGoodLayout);
  touch(root / "A/keyframe.png");  // no step image exists: not an error at load
  const VariationSet set = load_variation_set(root);
  EXPECT_EQ(set.layout, "layout.json");
  EXPECT_EQ(set.name, "gen");
  EXPECT_EQ(set.keyframe, "A/keyframe.png");
  ASSERT_EQ(set.axes.size(), 2u);
  EXPECT_EQ(set.axes[0].name, "yaw");
  EXPECT_EQ(set.axes[0].unit, "deg");
  ASSERT_EQ(set.axes[0].steps.size(), 3u);
  EXPECT_EQ(set.axes[0].steps[0].label, "yaw+0");
  EXPECT_EQ(set.axes[0].steps[0].same_image, "A/yaw_00.png");
  EXPECT_EQ(set.axes[0].steps[1].value, 7.5);
  EXPECT_EQ(set.axes[0].steps[1].label, "");
  EXPECT_EQ(set.axes[0].steps[1].same_image, "A/yaw_01.png");  // normalised
  EXPECT_EQ(set.axes[0].steps[2].value, -2.0);                 // not sorted: kept in order
  EXPECT_EQ(set.axes[1].name, "exposure");
  EXPECT_EQ(set.axes[1].steps[0].different_image, "B/ev.png");
  EXPECT_EQ(set.resolve(set.keyframe), root / "A/keyframe.png");
}

// The problem of loading a layout.json folder whose file is `text` (keyframe present): the error message
// after "<dir>/layout.json: ", or the whole message marked when it does not start by naming the file.
std::string layout_json_problem(const std::string& text) {
  TempDir dir;
  write(dir.path() / "layout.json", text);
  touch(dir.path() / "A/keyframe.png");
  const std::string message = error_of([&] { load_variation_set(dir.path()); });
  const std::string prefix = (dir.path() / "layout.json").string() + ": ";
  if (message.rfind(prefix, 0) != 0) return "NOT NAMING THE FILE: " + message;
  return message.substr(prefix.size());
}

// kGoodLayout with `from` replaced by `to` (which must be there once).
std::string good_layout_with(const std::string& from, const std::string& to) {
  std::string text = kGoodLayout;
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

TEST(VariationLayouts, LayoutJsonErrorsNameTheFileTheFieldAndTheProblem) {
  const std::string bad_json = layout_json_problem("{\"format\": ");
  EXPECT_EQ(bad_json.rfind("not valid JSON (", 0), 0u) << bad_json;
  EXPECT_EQ(bad_json.find('\n'), std::string::npos) << bad_json;

  struct Case {
    std::string from, to, expected;  // expected: the message after "<file>: "
  };
  const std::vector<Case> cases = {
      {"\"format\": \"vprbench-variations\", ", "", "missing field \"format\""},
      {"\"vprbench-variations\"", "\"other\"", "format: \"other\" is not \"vprbench-variations\""},
      {"\"version\": 1", "\"version\": 2", "version: version 2 is not supported (this vprbench reads version 1)"},
      {"\"version\": 1", "\"version\": \"1\"", "version: expected an integer, found string"},
      {"\"name\": \"corridor-variations\"", "\"name\": 3", "name: expected a string, found number"},
      {"\"keyframe\": \"A/keyframe.png\",", "", "missing field \"keyframe\""},
      {"\"keyframe\": \"A/keyframe.png\"", "\"keyframe\": \"../A/keyframe.png\"",
       "keyframe: \"../A/keyframe.png\" escapes the folder of layout.json (\"..\")"},
      {"\"A/yaw_00.png\"", "\"/tmp/yaw_00.png\"",
       "axes[0].steps[0].same: \"/tmp/yaw_00.png\" is absolute (paths are relative to the folder of layout.json)"},
      {"\"B/yaw_01.png\"", "\"B/../../yaw_01.png\"",
       "axes[0].steps[1].different: \"B/../../yaw_01.png\" escapes the folder of layout.json (\"..\")"},
      {"\"B/yaw_01.png\"", "\"B\\\\yaw_01.png\"",
       "axes[0].steps[1].different: \"B\\yaw_01.png\" has a backslash (paths use forward slashes)"},
      {"\"B/yaw_01.png\"", "\"\"", "axes[0].steps[1].different: empty path"},
      {"\"value\": 7.5", "\"value\": \"7.5\"", "axes[0].steps[1].value: expected a number, found string"},
      {"\"value\": 7.5, ", "", "axes[0].steps[1]: missing field \"value\""},
      {"\"label\": \"yaw+0\"", "\"label\": null", "axes[0].steps[0].label: expected a string, found null"},
      {"\"unit\": \"EV\"", "\"unit\": [\"EV\"]", "axes[1].unit: expected a string, found array"},
      {"\"name\": \"exposure\"", "\"name\": \"yaw\"", "axes[1].name: axis \"yaw\" appears twice"},
      {"\"name\": \"exposure\"", "\"name\": \"\"", "axes[1].name: empty axis name"},
      {"[{\"value\": 1, \"same\": \"A/ev.png\", \"different\": \"B/ev.png\"}]", "[]",
       "axes[1].steps: axis \"exposure\" has no steps"},
  };
  for (const auto& c : cases) EXPECT_EQ(layout_json_problem(good_layout_with(c.from, c.to)), c.expected);
  EXPECT_EQ(layout_json_problem("[1, 2]"), "expected an object, found array");
  EXPECT_EQ(layout_json_problem(R"({"format": "vprbench-variations", "version": 1, "keyframe": "A/keyframe.png",
                                  "axes": []})"),
            "axes: no axes");
  EXPECT_EQ(layout_json_problem(R"({"format": "vprbench-variations", "version": 1, "keyframe": "A/keyframe.png",
                                  "axes": {"name": "yaw"}})"),
            "axes: expected an array, found object");
  EXPECT_EQ(layout_json_problem(R"({"format": "vprbench-variations", "version": 1, "keyframe": "A/keyframe.png",
                                  "axes": [{"name": "yaw", "unit": "deg", "steps": [7]}]})"),
            "axes[0].steps[0]: expected an object, found number");
}

TEST(VariationLayouts, MissingKeyframeIsAnErrorNamingTheFile) {
  TempDir dir;
  write(dir.path() / "layout.json", kGoodLayout);
  EXPECT_EQ(error_of([&] { load_variation_set(dir.path()); }),
            (dir.path() / "A/keyframe.png").string() + ": keyframe not found");
  fs::create_directories(dir.path() / "A/keyframe.png");
  EXPECT_EQ(error_of([&] { load_variation_set(dir.path()); }),
            (dir.path() / "A/keyframe.png").string() + ": keyframe is not a file");

  TempDir pf;
  fs::create_directories(pf.path() / "SET001");
  fs::create_directories(pf.path() / "SET004");
  EXPECT_EQ(error_of([&] { load_variation_set(pf.path()); }),
            (pf.path() / "SET001/Img001_01.bmp").string() + ": keyframe not found");
}

TEST(VariationLayouts, DetectionErrors) {
  TempDir dir;
  // None fits: every layout and what it looks for.
  touch(dir.path() / "notes.txt");
  const std::string none = error_of([&] { load_variation_set(dir.path()); });
  EXPECT_EQ(none.rfind(dir.path().string() + ": no known variation-set layout fits this folder (", 0), 0u) << none;
  for (const auto& layout : variation_layouts())
    EXPECT_TRUE(contains(none, layout.name + ": " + layout.looks_for)) << none;

  // Two fit: both named.
  write(dir.path() / "layout.json", kGoodLayout);
  touch(dir.path() / "A/keyframe.png");
  fs::create_directories(dir.path() / "SET001");
  EXPECT_EQ(error_of([&] { load_variation_set(dir.path()); }),
            dir.path().string() +
                ": fits more than one variation-set layout (pointfeatures and layout.json); name one with --layout "
                "or remove the files of the other");
  // Forcing one reads the folder that way.
  EXPECT_EQ(load_variation_set(dir.path(), "layout.json").layout, "layout.json");
  EXPECT_EQ(error_of([&] { load_variation_set(dir.path(), "qut-multilane"); }),
            (dir.path() / "Place1").string() + ": is not a folder (qut-multilane: Place1/ holds the same place)");

  // An unknown forced name: the known names.
  EXPECT_EQ(error_of([&] { load_variation_set(dir.path(), "dtu"); }),
            "unknown variation-set layout 'dtu' (known: pointfeatures, qut-multilane, mit-multiillum and layout.json)");

  // Not a folder.
  EXPECT_EQ(error_of([&] { load_variation_set(dir.path() / "nowhere"); }),
            (dir.path() / "nowhere").string() + ": variation set folder not found");
  EXPECT_EQ(error_of([&] { load_variation_set(dir.path() / "notes.txt"); }),
            (dir.path() / "notes.txt").string() + ": is not a folder (a variation set is a folder)");
}

}  // namespace
}  // namespace vprbench
