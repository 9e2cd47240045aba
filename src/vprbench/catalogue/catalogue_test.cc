#include "vprbench/catalogue/catalogue.h"

#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <sstream>

#include "vprbench/catalogue/datasets_json.h"
#include "vprbench/catalogue/sha256.h"
#include "vprbench/testing/test_support.h"

namespace vprbench::catalogue {
namespace {

using testing::error_of;

const char* kOneEntry = R"({"datasets": [{"name": "A", "description": "d", "format": "vprbench-template",
  "access": "direct", "urls": ["http://127.0.0.1/a.tar.gz"], "size_bytes": 10, "licence": null, "sha256": null}]})";

std::string with_replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

TEST(CatalogueBuiltin, ListsTheTwelveVprBenchDatasetsAndTheModernSets) {
  std::set<std::string> names;
  for (const auto& entry : builtin_catalogue()) names.insert(entry.name);
  // The paper's Table 1 and the modern evaluation sets.
  for (const char* name : {"GardensPoint", "ESSEX3IN1", "SPEDTest", "Cross-Seasons", "Synthia", "Nordland", "Corridor",
                           "17-Places", "Living-room", "Tokyo247", "Pittsburgh", "INRIA-Holidays", "Pitts30k",
                           "Tokyo247-test", "MSLS-val", "SF-XL-test", "StLucia", "SVOX", "Nordland-test"})
    EXPECT_TRUE(names.count(name)) << name;
  EXPECT_EQ(builtin_catalogue().size(), 19u);
  std::size_t vpr_bench = 0;
  for (const auto& entry : builtin_catalogue()) vpr_bench += entry.format == "vprbench-template" ? 1 : 0;
  EXPECT_EQ(vpr_bench, 12u);
}

TEST(CatalogueBuiltin, EmbeddedCopyIsTheCheckedInFile) {
  std::ifstream in(std::filesystem::path(VPRBENCH_SOURCE_DIR) / "data" / "datasets.json");
  ASSERT_TRUE(in);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), std::string(kDatasetsJson)) << "re-run cmake after editing data/datasets.json";
}

TEST(CatalogueParse, ReadsAnEntryAndNullsAsUnknown) {
  const auto entries = parse_catalogue(kOneEntry, "t.json");
  ASSERT_EQ(entries.size(), 1u);
  EXPECT_EQ(entries[0].urls.front(), "http://127.0.0.1/a.tar.gz");
  EXPECT_EQ(entries[0].size_bytes.value(), 10u);
  EXPECT_FALSE(entries[0].sha256.has_value());
  EXPECT_FALSE(entries[0].licence.has_value());
  EXPECT_EQ(size_text(std::nullopt), "unknown");
  EXPECT_EQ(size_text(10), "10 B");
  EXPECT_EQ(size_text(3u * 1024 * 1024 / 2), "1.5 MiB");
}

TEST(CatalogueParse, StrictErrorsNameTheFileAndField) {
  EXPECT_EQ(
      error_of([] { parse_catalogue(with_replaced(kOneEntry, R"("sha256": null)", R"("sha256": "abc")"), "t.json"); }),
      "t.json: datasets[0].sha256: must be 64 lower-case hex digits or null (unknown)");
  EXPECT_EQ(error_of([] { parse_catalogue(with_replaced(kOneEntry, R"("size_bytes": 10, )", ""), "t.json"); }),
            "t.json: datasets[0]: missing field \"size_bytes\"");
  EXPECT_EQ(error_of([] { parse_catalogue(with_replaced(kOneEntry, R"("direct")", R"("ftp")"), "t.json"); }),
            "t.json: datasets[0].access: \"ftp\" is not one of direct, share, request, login, script");
  EXPECT_EQ(error_of([] {
              parse_catalogue(with_replaced(kOneEntry, R"("size_bytes": 10)", R"("size_bytes": "1 GB")"), "t.json");
            }),
            "t.json: datasets[0].size_bytes: must be a whole number of bytes or null");
  EXPECT_NE(error_of([] { parse_catalogue("{", "t.json"); }).find("t.json: not valid JSON"), std::string::npos);
}

TEST(CatalogueFind, IsCaseInsensitiveAndAnUnknownNameListsTheKnown) {
  EXPECT_EQ(find_dataset(builtin_catalogue(), "corridor").name, "Corridor");
  const auto error = error_of([] { find_dataset(builtin_catalogue(), "Atlantis"); });
  EXPECT_EQ(error.rfind("dataset \"Atlantis\" is not in the catalogue (known: GardensPoint, ", 0), 0u) << error;
  EXPECT_EQ(error.find('\n'), std::string::npos);
}

TEST(Sha256, MatchesTheFips180Vectors) {
  EXPECT_EQ(sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  testing::TempDir dir;
  const auto file = dir.path() / "million-a";
  std::ofstream(file, std::ios::binary) << std::string(1000000, 'a');
  EXPECT_EQ(sha256_file_hex(file), "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

}  // namespace
}  // namespace vprbench::catalogue
