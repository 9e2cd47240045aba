#include "vprbench/results/metric_table.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include <gtest/gtest.h>

namespace vprbench::results {
namespace {

TEST(MetricTable, KeysAreUniqueAndIdsFindTheirRow) {
  std::set<std::string> keys;
  for (int id = 0; id <= static_cast<int>(MetricId::kDescriptorBytes); ++id) {
    const MetricColumn& c = metric_column(static_cast<MetricId>(id));
    EXPECT_TRUE(keys.insert(c.key).second) << c.key;
    EXPECT_FALSE(c.label.empty()) << c.key;
    EXPECT_TRUE(c.get) << c.key;
  }
  EXPECT_EQ(metric_column(MetricId::kAucPr).label, "AUC-PR");
  EXPECT_EQ(metric_column(MetricId::kTmf).label, "TMF");
  EXPECT_EQ(metric_column(MetricId::kDescriptorBytes).direction, Direction::kLowerIsBetter);
  EXPECT_EQ(stored_metrics().size(), 11u);  // every Metrics value of results.json's "metrics" object
}

TEST(MetricTable, StoredMetricsReadTheirField) {
  RunRecord r;
  r.metrics.f1_max = MetricValue::of(0.75);
  EXPECT_EQ(*metric_column(MetricId::kF1Max).get(r).value, 0.75);
  r.metrics.recall_at_n[5] = MetricValue::of(0.5);
  EXPECT_EQ(*recall_at_column(5).get(r).value, 0.5);
  EXPECT_FALSE(recall_at_column(7).get(r).value);
  EXPECT_EQ(recall_at_column(7).label, "RecallRate@7");
}

TEST(MetricTable, DerivedColumnsSayWhyAValueIsMissing) {
  RunRecord r;
  r.timing.source = "precomputed file";
  EXPECT_EQ(metric_column(MetricId::kEncodeTime).get(r).undefined_reason, "not measured (precomputed file)");
  r.timing.encode_s_per_image = 0.002;
  EXPECT_EQ(*metric_column(MetricId::kEncodeTime).get(r).value, 0.002);
  EXPECT_EQ(metric_column(MetricId::kDescriptorBytes).get(r).undefined_reason,
            "descriptor size unknown (precomputed data)");
}

// Every metric key is spelled, as a string literal, in exactly one non-test source file: metric_table.cc. Every
// writer and reader takes it from the table, so a key renamed there is renamed everywhere. RecallRate@N's keys are
// made there from N, so "recall_at_1" .. "recall_at_100" are spelled nowhere.
#ifdef VPRBENCH_SOURCE_DIR
TEST(MetricTable, EachKeyIsSpelledInOneSourceFile) {
  namespace fs = std::filesystem;
  std::map<fs::path, std::string> sources;
  for (const auto& entry : fs::recursive_directory_iterator(fs::path(VPRBENCH_SOURCE_DIR) / "src")) {
    const fs::path& p = entry.path();
    const std::string name = p.filename().string();
    if (!entry.is_regular_file() || (p.extension() != ".cc" && p.extension() != ".h")) continue;
    if (name.size() > 8 && name.compare(name.size() - 8, 8, "_test.cc") == 0) continue;
    std::ifstream in(p);
    std::stringstream text;
    text << in.rdbuf();
    sources[p] = text.str();
  }
  ASSERT_GT(sources.size(), 100u);
  const auto files_spelling = [&](const std::string& key) {
    std::vector<std::string> files;
    for (const auto& [path, text] : sources)
      if (text.find("\"" + key + "\"") != std::string::npos) files.push_back(path.filename().string());
    return files;
  };
  // The descriptor cache (technique/, a layer below the table) keeps each image's encode time under its own
  // field "encode_s", which is no metric record.
  const std::map<std::string, std::set<std::string>> also_allowed{{"encode_s", {"descriptor_cache.cc"}}};
  std::vector<std::string> keys{recall_at_n_key()};
  for (int id = 0; id <= static_cast<int>(MetricId::kDescriptorBytes); ++id)
    keys.push_back(metric_column(static_cast<MetricId>(id)).key);
  for (const auto& key : keys) {
    std::vector<std::string> files = files_spelling(key);
    const auto allowed = also_allowed.find(key);
    if (allowed != also_allowed.end())
      files.erase(std::remove_if(files.begin(), files.end(),
                                 [&](const std::string& f) { return allowed->second.count(f) != 0; }),
                  files.end());
    EXPECT_EQ(files, std::vector<std::string>{"metric_table.cc"}) << key;
  }
  for (int n = 1; n <= 100; ++n)
    EXPECT_EQ(files_spelling(recall_at_column(n).key), std::vector<std::string>{}) << recall_at_column(n).key;
}
#endif

TEST(MetricTable, RefsByKeyRoundTripAndUnknownKeysAreNamed) {
  for (int id = 0; id <= static_cast<int>(MetricId::kDescriptorBytes); ++id) {
    const MetricRef ref = MetricRef::of(static_cast<MetricId>(id));
    EXPECT_EQ(metric_ref_of_key(column_of(ref).key, "--rank-by"), ref);
  }
  EXPECT_EQ(metric_ref_of_key("recall_at_25", "--rank-by"), MetricRef::recall_at(25));
  EXPECT_EQ(column_of(MetricRef::recall_at(25)).label, "RecallRate@25");
  EXPECT_EQ(short_label(MetricRef::recall_at(5)), "R@5");
  for (const char* bad : {"auc", "recall_at_0", "recall_at_", "recall_at_x", "recall_at_01"}) {
    try {
      (void)metric_ref_of_key(bad, "--rank-by");
      ADD_FAILURE() << bad << " was accepted";
    } catch (const std::exception& e) {
      EXPECT_EQ(std::string(e.what()).rfind(std::string("--rank-by: no metric '") + bad + "' (known: auc_pr, ", 0), 0u)
          << e.what();
    }
  }
}

}  // namespace
}  // namespace vprbench::results
