// results.json's "search" object: written for a Faiss run only, read back field for field, refused when malformed.
#include <fstream>

#include <gtest/gtest.h>

#include "vprbench/core/error.h"
#include "vprbench/results/results_json.h"
#include "vprbench/testing/cli_support.h"
#include "vprbench/testing/test_support.h"

namespace vprbench::results {
namespace {

TEST(SearchRecordJson, FaissRunRoundTripsAndExactWritesNothing) {
  testing::TempDir dir;
  ResultsDocument doc;
  doc.protocol = "standard";
  RunRecord exact;
  exact.dataset.name = "d";
  exact.technique.name = "a";
  exact.protocol = "standard";
  RunRecord faiss = exact;
  faiss.technique.name = "b";
  faiss.search.backend = "faiss";
  faiss.search.factory = "IVF1024,Flat";
  faiss.search.parameters = {{"nprobe", "16"}};
  faiss.search.metric = "inner product";
  faiss.search.top_k = 20;
  faiss.search.train_s = 1.5;
  doc.runs = {exact, faiss};
  write_results_json(dir.path() / "results.json", doc);
  std::ifstream in(dir.path() / "results.json");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text.find("\"search\""), text.rfind("\"search\""));  // once: the Faiss run's
  const ResultsDocument back = read_results_json(dir.path() / "results.json");
  EXPECT_TRUE(back.runs[0].search.exact());
  const SearchRecord& s = back.runs[1].search;
  EXPECT_EQ(s.backend, "faiss");
  EXPECT_EQ(s.factory, "IVF1024,Flat");
  EXPECT_EQ(s.parameters, faiss.search.parameters);
  EXPECT_EQ(s.metric, "inner product");
  EXPECT_EQ(s.top_k, 20u);
  EXPECT_EQ(s.train_s, 1.5);
  EXPECT_FALSE(s.add_s);

  std::string bad = text;
  bad.replace(bad.find("\"faiss\""), 7, "\"annoy\"");
  testing::write_text(dir.path() / "bad.json", bad);
  const std::string e = testing::error_of([&] { read_results_json(dir.path() / "bad.json"); });
  EXPECT_NE(e.find("bad.json"), std::string::npos) << e;
  EXPECT_NE(e.find("search.backend"), std::string::npos) << e;
}

}  // namespace
}  // namespace vprbench::results
