// scikit-learn as an independent oracle: random cases (several seeds, with ties and true negatives) are
// written to a file, /usr/bin/python3 computes the reference figures with sklearn/numpy, and ours must
// agree to 1e-12 (and the vprbench PR / ROC curves point by point). Skips visibly when /usr/bin/python3 with
// scikit-learn is not installed.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "vprbench/metrics/metrics.h"
#include "vprbench/metrics/numeric.h"
#include "vprbench/testing/test_support.h"

namespace vprbench {
namespace {

constexpr const char* kPython = "/usr/bin/python3";

// Reads "case<TAB>name<TAB>value" lines; "nan" marks a figure sklearn cannot give for that case.
constexpr const char* kOracle = R"PY(
import sys
import numpy as np
from sklearn.metrics import precision_recall_curve, roc_curve, auc, roc_auc_score, average_precision_score

cases = {}
for line in open(sys.argv[1]):
    c, s, correct, has_match = line.split()
    cases.setdefault(int(c), []).append((float(s), int(correct), int(has_match)))
out = open(sys.argv[2], "w")
for c, rows in sorted(cases.items()):
    s = np.array([r[0] for r in rows]); m = np.array([r[1] for r in rows]); h = np.array([r[2] for r in rows])
    def put(name, value):
        out.write("%d\t%s\t%s\n" % (c, name, " ".join(repr(float(v)) for v in np.atleast_1d(value))))
    put("numpy_sum", np.add.reduce(s))
    if m.sum() > 0:
        p, r, t = precision_recall_curve(m, s)
        put("vprbench_auc_pr", auc(r, p))
        put("vprbench_pr_recall", r); put("vprbench_pr_precision", p); put("vprbench_pr_thresholds", t)
        p0 = p[-2]
        put("vprbench_ep", (p0 + (0 if p0 < 1 else r[min(np.argwhere(p == 1))][0])) / 2)
        put("standard_auc_pr", average_precision_score(m, s) * m.sum() / h.sum())
    if 0 < m.sum() < len(m):
        put("vprbench_auc_roc", roc_auc_score(m, s))
        fpr, tpr, t = roc_curve(m, s)
        put("vprbench_roc_fpr", fpr); put("vprbench_roc_tpr", tpr); put("vprbench_roc_thresholds", t)
    if 0 < h.sum() < len(h):
        # Standard ROC: positives = queries with a match, negatives = true negatives; a wrong top-1 on a
        # query with a match is never detected correctly, i.e. it scores below everything.
        s2 = np.where((m == 1) | (h == 0), s, s.min() - 1)
        put("standard_auc_roc", roc_auc_score(h, s2))
)PY";

struct RandomCase {
  std::vector<QueryRanking> rankings;
  GroundTruth gt;
};

// Two refs: a query with a match has ground truth {0}; its top-1 is 0 when correct, 1 when wrong.
RandomCase make_case(unsigned seed) {
  std::mt19937 rng(seed);
  const std::size_t q = std::uniform_int_distribution<std::size_t>(2, 400)(rng);
  const bool coarse = seed % 2 == 0;  // coarse scores: many ties
  const double p_new_place = seed % 3 == 0 ? 0.0 : 0.3;
  const double p_correct = std::uniform_real_distribution<double>(0.2, 0.9)(rng);
  std::uniform_real_distribution<double> u(0, 1);
  RandomCase c;
  for (std::size_t i = 0; i < q; ++i) {
    QueryRanking r;
    const bool new_place = u(rng) < p_new_place;
    const bool correct = !new_place && u(rng) < p_correct;
    double score = u(rng) + (correct ? 0.3 : 0.0);
    if (coarse) score = std::round(score * 10) / 10;
    r.top1_score = score;
    r.top1_ref = correct ? 0 : 1;
    if (!new_place) r.gt_ranks = {correct ? 0u : 1u};
    c.gt.refs.push_back(new_place ? std::vector<int>{} : std::vector<int>{0});
    c.rankings.push_back(r);
  }
  return c;
}

TEST(MetricsSklearn, AgreesWithScikitLearnOnRandomCases) {
  const std::string probe = std::string(kPython) + " -c 'import sklearn, numpy' >/dev/null 2>&1";
  if (std::system(probe.c_str()) != 0)
    GTEST_SKIP() << kPython << " with scikit-learn and numpy not found; skipping the sklearn oracle";
  testing::TempDir dir;
  const auto script = dir.path() / "oracle.py", input = dir.path() / "cases.txt", output = dir.path() / "out.txt";
  std::ofstream(script) << kOracle;
  constexpr unsigned kSeeds = 24;
  std::vector<RandomCase> cases;
  {
    std::ofstream in(input);
    char line[128];
    for (unsigned seed = 0; seed < kSeeds; ++seed) {
      cases.push_back(make_case(seed));
      const auto& c = cases.back();
      for (std::size_t i = 0; i < c.rankings.size(); ++i) {
        std::snprintf(line, sizeof line, "%u %.17g %d %d\n", seed, c.rankings[i].top1_score,
                      c.rankings[i].top1_ref == 0 ? 1 : 0, c.gt.refs[i].empty() ? 0 : 1);
        in << line;
      }
    }
  }
  const std::string command =
      std::string(kPython) + " " + script.string() + " " + input.string() + " " + output.string();
  ASSERT_EQ(std::system(command.c_str()), 0) << command;

  std::vector<Metrics> vprbench, standard;
  for (const auto& c : cases) {
    MetricsOptions options;
    options.protocol = Protocol::kVprBench;
    vprbench.push_back(compute_metrics(c.rankings, c.gt, 2, {}, options));
    options.protocol = Protocol::kStandard;
    standard.push_back(compute_metrics(c.rankings, c.gt, 2, {}, options));
  }
  std::ifstream results(output);
  std::size_t compared = 0, roc_standard = 0;
  for (std::string line; std::getline(results, line);) {
    std::stringstream ss(line);
    unsigned seed;
    std::string name;
    ss >> seed >> name;
    std::vector<double> values;
    for (double v; ss >> v;) values.push_back(v);
    ASSERT_FALSE(values.empty()) << line;
    const double expected = values.front();
    ASSERT_LT(seed, kSeeds) << line;
    const auto got = [&](const MetricValue& v) {
      EXPECT_TRUE(v.value.has_value()) << "seed " << seed << " " << name << ": " << v.undefined_reason;
      return v.value.value_or(std::numeric_limits<double>::quiet_NaN());
    };
    const auto expect_curve = [&](const std::vector<double>& ours_curve) {
      ASSERT_EQ(ours_curve.size(), values.size()) << "seed " << seed << " " << name;
      for (std::size_t i = 0; i < values.size(); ++i)
        EXPECT_NEAR(ours_curve[i], values[i], 1e-12) << "seed " << seed << " " << name << " [" << i << "]";
      ++compared;
    };
    if (name == "vprbench_pr_recall") {
      expect_curve(vprbench[seed].pr.x);
      continue;
    }
    if (name == "vprbench_pr_precision") {
      expect_curve(vprbench[seed].pr.y);
      continue;
    }
    if (name == "vprbench_pr_thresholds") {
      expect_curve(vprbench[seed].pr.thresholds);
      continue;
    }
    if (name == "vprbench_roc_fpr") {
      expect_curve(vprbench[seed].roc.x);
      continue;
    }
    if (name == "vprbench_roc_tpr") {
      expect_curve(vprbench[seed].roc.y);
      continue;
    }
    if (name == "vprbench_roc_thresholds") {
      expect_curve(vprbench[seed].roc.thresholds);
      continue;
    }
    double ours = 0;
    if (name == "numpy_sum") {
      std::vector<double> scores;
      for (const auto& r : cases[seed].rankings) scores.push_back(r.top1_score);
      EXPECT_EQ(metrics_detail::numpy_sum(scores), expected) << "seed " << seed;  // bit for bit
      ++compared;
      continue;
    }
    if (name == "vprbench_auc_pr")
      ours = got(vprbench[seed].auc_pr);
    else if (name == "vprbench_ep")
      ours = got(vprbench[seed].extended_precision);
    else if (name == "vprbench_auc_roc")
      ours = got(vprbench[seed].auc_roc);
    else if (name == "standard_auc_pr")
      ours = got(standard[seed].auc_pr);
    else if (name == "standard_auc_roc")
      ours = got(standard[seed].auc_roc), ++roc_standard;
    else
      ADD_FAILURE() << "unknown figure " << name;
    EXPECT_NEAR(ours, expected, 1e-12) << "seed " << seed << " " << name;
    ++compared;
  }
  // Every seed gives a numpy sum and (random p_correct > 0.2 with q >= 2 is not guaranteed) most give
  // the rest; a silent oracle must not pass.
  EXPECT_GT(compared, kSeeds * 8);
  EXPECT_GT(roc_standard, kSeeds / 2);
}

}  // namespace
}  // namespace vprbench
