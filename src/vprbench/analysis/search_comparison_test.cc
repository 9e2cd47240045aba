// compare_search_runs on hand-made records: the lost Recall@N and the speed-ups are worked out by hand, and
// runs that differ in more than their search are refused in one line.
#include "vprbench/analysis/search_comparison.h"

#include <gtest/gtest.h>

#include "vprbench/testing/test_support.h"

namespace vprbench::analysis {
namespace {

results::RunRecord search_run(std::map<int, double> recall, double match_wall_s) {
  results::RunRecord run;
  run.dataset.name = "pitts";
  run.dataset.queries = 100;
  run.technique.name = "netvlad";
  run.technique.spec = "precomputed:desc";
  run.protocol = "standard";
  for (const auto& [n, v] : recall) run.metrics.recall_at_n[n] = MetricValue::of(v);
  run.timing.match_wall_s = match_wall_s;
  return run;
}

TEST(SearchComparison, LostRecallAndSpeedUpsAgainstTheExactRun) {
  const results::RunRecord exact = search_run({{1, 0.90}, {5, 0.97}, {10, 0.99}}, 12.0);
  results::RunRecord ivf = search_run({{1, 0.85}, {5, 0.95}, {10, 0.99}}, 3.5);
  ivf.search.backend = "faiss";
  ivf.search.factory = "IVF64,Flat";
  ivf.search.parameters = {{"nprobe", "4"}};
  ivf.search.train_s = 1.0;
  ivf.search.add_s = 0.5;
  ivf.search.search_s = 1.5;
  // The Faiss run lists R@20 as undefined (beyond its top K): only the N both have are compared.
  ivf.metrics.recall_at_n[20] = MetricValue::undefined("beyond the top 10");
  const SearchComparison c = compare_search_runs({{"faiss_out", &ivf}, {"exact_out", &exact}});
  EXPECT_EQ(c.baseline, 1u);
  EXPECT_EQ(c.recall_at, (std::vector<int>{1, 5, 10}));
  ASSERT_EQ(c.rows.size(), 2u);
  const SearchComparisonRow& f = c.rows[0];
  EXPECT_EQ(f.search, "faiss:IVF64,Flat;nprobe=4");
  EXPECT_NEAR(*f.recall_lost[0], 0.05, 1e-12);
  EXPECT_NEAR(*f.recall_lost[1], 0.02, 1e-12);
  EXPECT_NEAR(*f.recall_lost[2], 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(*f.search_s, 3.0);              // train + add + search, not the recorded match wall
  EXPECT_DOUBLE_EQ(*f.speedup, 4.0);               // 12 / 3
  EXPECT_DOUBLE_EQ(*f.speedup_queries_only, 8.0);  // 12 / 1.5
  EXPECT_EQ(compare_search_runs({{"faiss_out", &ivf}, {"exact_out", &exact}}, {10, 5, 20}).recall_at,
            (std::vector<int>{5, 10}));  // 20 is not in every run
  const std::string none = testing::error_of([&] {
    compare_search_runs({{"faiss_out", &ivf}, {"exact_out", &exact}}, {20, 50});
  });
  EXPECT_EQ(none, "compare-search: none of the asked Recall@N (20,50) is reported by every evaluation");
  const SearchComparisonRow& e = c.rows[1];
  EXPECT_EQ(e.search, "exact");
  EXPECT_DOUBLE_EQ(*e.speedup, 1.0);
  EXPECT_FALSE(e.query_s.has_value());
  EXPECT_DOUBLE_EQ(*e.recall_lost[0], 0.0);
}

TEST(SearchComparison, RefusesRunsThatDifferInMoreThanTheSearch) {
  const results::RunRecord exact = search_run({{1, 0.9}}, 1.0);
  results::RunRecord other_spec = search_run({{1, 0.9}}, 1.0);
  other_spec.technique.spec = "precomputed:other";
  const std::string e1 = testing::error_of([&] { compare_search_runs({{"a", &exact}, {"b", &other_spec}}); });
  EXPECT_EQ(e1,
            "compare-search: b has technique spec 'precomputed:other' but a has 'precomputed:desc': only the search "
            "may differ");
  results::RunRecord faiss = search_run({{1, 0.9}}, 1.0);
  faiss.search.backend = "faiss";
  const std::string e2 = testing::error_of([&] { compare_search_runs({{"a", &faiss}, {"b", &faiss}}); });
  EXPECT_NE(e2.find("none of the 2 evaluations was searched exactly"), std::string::npos) << e2;
  const std::string e3 = testing::error_of([&] { compare_search_runs({{"a", &exact}}); });
  EXPECT_NE(e3.find("needs at least two evaluations"), std::string::npos) << e3;
}

}  // namespace
}  // namespace vprbench::analysis
