#include "vprbench/results/per_query_csv.h"

#include <cmath>
#include <fstream>

#include <gtest/gtest.h>

#include "vprbench/core/error.h"
#include "vprbench/testing/test_support.h"

namespace vprbench::results {
namespace {

TEST(PerQueryCsv, RowsFromRankingsAndRoundTrip) {
  GroundTruth gt;
  gt.refs = {{0, 1}, {}, {2}};
  std::vector<QueryRanking> rankings(3);
  rankings[0].top1_ref = 1;
  rankings[0].top1_score = 0.123456789012345678;
  rankings[0].top_refs = {1, 0, 2};
  rankings[0].top_scores = {0.123456789012345678, 0.1, -std::numeric_limits<double>::infinity()};
  rankings[0].gt_ranks = {0, 1};
  rankings[1].top1_ref = 0;
  rankings[1].top1_score = 0.5;
  rankings[2].top1_ref = -1;  // no finite score
  rankings[2].top1_score = -std::numeric_limits<double>::infinity();
  const auto rows = per_query_rows(rankings, gt, 2);  // keep the 2 best
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_TRUE(rows[0].correct);
  EXPECT_FALSE(rows[1].correct);  // a true negative is never correct
  EXPECT_FALSE(rows[2].correct);
  EXPECT_TRUE(std::isnan(rows[2].score));
  EXPECT_EQ(rows[0].top_refs, (std::vector<int>{1, 0}));
  EXPECT_EQ(rows[0].top_scores.size(), 2u);

  testing::TempDir dir;
  const auto file = dir.path() / "q.csv";
  write_per_query_csv(file, rows);
  std::ifstream in(file);
  std::string header, first;
  std::getline(in, header);
  std::getline(in, first);
  EXPECT_EQ(header, "query,top1_ref,score,correct,ground_truth,top_refs,top_scores,ground_truth_ranks");
  EXPECT_EQ(first, "0,1,0.12345678901234568,1,0 1,1 0,0.12345678901234568 0.10000000000000001,0 1");
  const auto back = read_per_query_csv(file);
  ASSERT_EQ(back.size(), rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    EXPECT_EQ(back[i].query, rows[i].query);
    EXPECT_EQ(back[i].top1_ref, rows[i].top1_ref);
    EXPECT_TRUE(back[i].score == rows[i].score || (std::isnan(back[i].score) && std::isnan(rows[i].score)));
    EXPECT_EQ(back[i].correct, rows[i].correct);
    EXPECT_EQ(back[i].ground_truth, rows[i].ground_truth);
    EXPECT_EQ(back[i].top_refs, rows[i].top_refs);
    EXPECT_EQ(back[i].top_scores, rows[i].top_scores);
    EXPECT_EQ(back[i].ground_truth_ranks, rows[i].ground_truth_ranks);
  }
  EXPECT_EQ(back[0].ground_truth_ranks, (std::vector<std::size_t>{0, 1}));
  EXPECT_EQ(back[1].ground_truth_ranks, std::vector<std::size_t>{});  // a true negative has none to rank
  EXPECT_FALSE(back[2].ground_truth_ranks.has_value());               // its ranking recorded none for its ref
}

TEST(PerQueryCsv, RanksThatDoNotFitTheGroundTruthAreRefused) {
  testing::TempDir dir;
  const auto file = dir.path() / "bad.csv";
  std::ofstream(file) << "query,top1_ref,score,correct,ground_truth,top_refs,top_scores,ground_truth_ranks\n"
                         "0,3,0.5,1,2 3,3,0.5,0\n";
  EXPECT_EQ(testing::error_of([&] { read_per_query_csv(file); }),
            file.string() + ": line 2: ground_truth_ranks holds 1 ranks for 2 ground-truth refs");
  std::ofstream(file) << "query,top1_ref,score,correct,ground_truth,top_refs,top_scores,ground_truth_ranks\n"
                         "0,3,0.5,1,2 3,3,0.5,4 1\n";
  EXPECT_EQ(testing::error_of([&] { read_per_query_csv(file); }),
            file.string() + ": line 2: ground_truth_ranks is not ascending");
}

TEST(PerQueryCsv, ReadsFilesOfTheFirstFiveColumns) {
  testing::TempDir dir;
  const auto file = dir.path() / "old.csv";
  std::ofstream(file) << "query,top1_ref,score,correct,ground_truth\n0,3,0.5,1,2 3\n1,-1,nan,0,\n";
  const auto rows = read_per_query_csv(file);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].ground_truth, (std::vector<int>{2, 3}));
  EXPECT_TRUE(rows[0].top_refs.empty());
  EXPECT_EQ(rows[1].top1_ref, -1);
  EXPECT_TRUE(std::isnan(rows[1].score));
}

TEST(PerQueryCsv, MalformedLinesNameFileAndLine) {
  testing::TempDir dir;
  const auto file = dir.path() / "bad.csv";
  std::ofstream(file) << "query,top1_ref,score,correct,ground_truth\n0,1,0.5,1,1\n1,x,0.5,0,\n";
  try {
    read_per_query_csv(file);
    FAIL();
  } catch (const Error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(file.string() + ": line 3: top1_ref \"x\""), std::string::npos) << msg;
  }
}

}  // namespace
}  // namespace vprbench::results
