#include "vprbench/testing/synthetic_results.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "vprbench/results/per_query_csv.h"
#include "vprbench/results/results_json.h"

namespace vprbench::testing {

namespace {

struct QueryResult {
  int top1 = 0;
  double score = 0;
  bool correct = false;
  std::vector<int> gt;
};

std::vector<int> truth_of(int q, int refs, bool true_negative) {
  std::vector<int> gt;
  if (true_negative) return gt;
  for (int r = std::max(0, q - 2); r <= std::min(refs - 1, q + 2); ++r) gt.push_back(r);
  return gt;
}

results::RunRecord synthetic_run(const SyntheticOptions::Dataset& ds, const std::string& technique, int index,
                                 std::mt19937& rng, const std::string& dataset_root,
                                 std::vector<QueryResult>& queries) {
  std::uniform_real_distribution<double> u(0, 1);
  const int nq = ds.queries, first_tn = ds.queries - ds.true_negatives;
  // Quality rises and falls across techniques so the best is not always the last column.
  const double quality = 0.35 + 0.55 * std::fabs(std::sin(1.3 * index + 0.7 + 0.2 * ds.queries));
  queries.assign(static_cast<std::size_t>(nq), {});
  for (int q = 0; q < nq; ++q) {
    auto& r = queries[static_cast<std::size_t>(q)];
    const bool tn = q >= first_tn;
    r.gt = truth_of(q, ds.queries, tn);
    // Runs of hard queries (every 17th stretch) make the gap histogram look like a trajectory's.
    const double difficulty = (q / 9) % 4 == 3 ? 0.35 : 0.0;
    r.correct = !tn && u(rng) < quality - difficulty;
    r.top1 = r.correct ? q : (q + 7 + static_cast<int>(u(rng) * 40)) % ds.queries;
    r.score = r.correct ? 0.45 + 0.4 * u(rng) * (0.6 + quality) : 0.25 + 0.45 * u(rng);
  }

  results::RunRecord run;
  Metrics& m = run.metrics;
  // PR curve over the top-1 scores: predicted positive when score >= t; recall over the correct queries.
  std::vector<int> order(static_cast<std::size_t>(nq));
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return queries[a].score > queries[b].score; });
  const int positives =
      static_cast<int>(std::count_if(queries.begin(), queries.end(), [](auto& r) { return r.correct; }));
  const int negatives_tn = ds.true_negatives;
  Curve roc{{0.0}, {0.0}, {2.0}};
  int tp = 0, fp = 0, tn_seen = 0;
  double auc_pr = 0, prev_r = 0, prev_p = 1, auc_roc = 0, prev_f = 0, prev_t = 0;
  for (int k : order) {
    const auto& r = queries[static_cast<std::size_t>(k)];
    (r.correct ? tp : fp) += 1;
    if (r.gt.empty()) ++tn_seen;
    const double rec = positives ? static_cast<double>(tp) / positives : 0, prec = static_cast<double>(tp) / (tp + fp);
    m.pr.x.push_back(rec);
    m.pr.y.push_back(prec);
    m.pr.thresholds.push_back(r.score);
    auc_pr += (rec - prev_r) * (prec + prev_p) / 2;
    prev_r = rec;
    prev_p = prec;
    if (negatives_tn > 0 && positives > 0 && (r.correct || r.gt.empty())) {
      const double f = static_cast<double>(tn_seen) / negatives_tn, t = static_cast<double>(tp) / positives;
      roc.x.push_back(f);
      roc.y.push_back(t);
      roc.thresholds.push_back(r.score);
      auc_roc += (f - prev_f) * (t + prev_t) / 2;
      prev_f = f;
      prev_t = t;
    }
  }
  const double accuracy = static_cast<double>(positives) / std::max(1, first_tn);
  const double tau = 2.0 + 4 * u(rng);  // how fast RecallRate@N saturates
  for (int n = 1; n <= 20; ++n)
    m.recall_at_n[n] = MetricValue::of(std::min(1.0, accuracy + (1 - accuracy) * (1 - std::exp(-(n - 1) / tau))));
  m.recall_at_n[1] = MetricValue::of(accuracy);

  int last = -1;
  for (int q = 0; q < nq; ++q) {
    if (!queries[static_cast<std::size_t>(q)].correct) continue;
    if (last >= 0) {
      m.tp_gaps.push_back(q - last);
      ++m.tp_gap_histogram[q - last];
    }
    last = q;
  }
  m.auc_pr = MetricValue::of(auc_pr);
  m.accuracy = MetricValue::of(accuracy);
  m.recall_at_100_precision = MetricValue::of(0.1 * quality);
  m.recall_at_95_precision = MetricValue::of(0.2 * quality);
  m.extended_precision = MetricValue::of(0.5 * (m.pr.y.front() + 0.1 * quality));
  m.f1_max = MetricValue::of(0.5 + 0.4 * quality);
  m.map = MetricValue::of(0.4 + 0.5 * quality);
  m.pcu = MetricValue::undefined("synthetic run");
  m.rmf = MetricValue::of(positives / 3);
  m.tmf = MetricValue::of(positives);
  if (negatives_tn > 0) {
    m.auc_roc = MetricValue::of(auc_roc);
    m.roc = std::move(roc);
  } else {
    m.auc_roc = MetricValue::undefined("no true negatives in the ground truth");
  }
  // Timings spread over three orders of magnitude; one technique without timing, as precomputed data can be.
  const bool untimed = index == 7;
  if (!untimed) {
    run.timing.encode_s_per_image = 0.005 * std::pow(10.0, 2.8 * std::fmod(0.37 * index + 0.1, 1.0));
    run.timing.match_s_per_pair = 3e-6 * std::pow(10.0, 3.2 * std::fmod(0.61 * index + 0.3, 1.0));
  }
  run.timing.source = untimed ? "precomputed file without timings" : "synthetic";
  run.dataset = {ds.name,
                 dataset_root + "/synthetic_datasets/" + ds.name,
                 static_cast<std::size_t>(nq),
                 static_cast<std::size_t>(ds.queries),
                 static_cast<std::size_t>(ds.true_negatives),
                 true,
                 "ground_truth.csv",
                 0,
                 {}};
  run.technique = {technique, "synthetic:" + technique + ",seed=" + std::to_string(index)};
  run.protocol = "standard";
  run.per_query_csv = "per_query/" + ds.name + "/" + technique + ".csv";
  run.notes = {"synthetic data: not a measurement"};
  if (index % 4 != 2) {
    const std::size_t dims = 256u << (index % 5);
    run.descriptor = DescriptorInfo{dims, dims * 4, "float32", ""};
  }
  return run;
}

std::vector<results::PerQueryRow> per_query_rows_of(const std::vector<QueryResult>& queries) {
  std::vector<results::PerQueryRow> rows;
  for (std::size_t q = 0; q < queries.size(); ++q)
    rows.push_back({q, queries[q].top1, queries[q].score, queries[q].correct, queries[q].gt, {}, {}, std::nullopt});
  return rows;
}

// A recognisable picture per place: a colour gradient that drifts along the route, with the index written on it.
cv::Mat place_image(int index, bool query) {
  cv::Mat img(120, 160, CV_8UC3);
  for (int y = 0; y < img.rows; ++y)
    for (int x = 0; x < img.cols; ++x)
      img.at<cv::Vec3b>(y, x) = cv::Vec3b(static_cast<uchar>((index * 9 + x) % 256), static_cast<uchar>((y * 2) % 256),
                                          static_cast<uchar>((index * 23 + (query ? 40 : 0)) % 256));
  cv::putText(img, std::to_string(index), {10, 70}, cv::FONT_HERSHEY_SIMPLEX, 1.4, cv::Scalar(255, 255, 255), 3);
  return img;
}

}  // namespace

std::vector<std::string> synthetic_technique_names(int count) {
  static const std::vector<std::string> paper{"HOG",  "CoHOG",   "AlexNet",    "AMOSNet", "HybridNet",
                                              "CALC", "NetVLAD", "RegionVLAD", "AP-GeM",  "DenseVLAD"};
  std::vector<std::string> names;
  for (int i = 0; i < count; ++i)
    names.push_back(i < static_cast<int>(paper.size()) ? paper[static_cast<std::size_t>(i)]
                                                       : "Technique" + std::to_string(i + 1));
  return names;
}

results::ResultsDocument synthetic_document(const SyntheticOptions& options, const std::string& dataset_root,
                                            const std::filesystem::path& csv_outdir) {
  std::mt19937 rng(options.seed);
  results::ResultsDocument doc;
  doc.vprbench_version = "0.1.0";
  doc.created_utc = "2026-01-01T00:00:00Z";
  doc.command = "synthetic_results (test data, not a measurement)";
  doc.machine = {{"hostname", "synthetic"}, {"cpu", "none"}, {"cores", 2}, {"os", "none"}};
  doc.protocol = "standard";
  doc.complete = true;
  std::vector<QueryResult> queries;
  const auto names = synthetic_technique_names(options.techniques);
  for (const auto& ds : options.datasets)
    for (int t = 0; t < options.techniques; ++t) {
      doc.runs.push_back(synthetic_run(ds, names[static_cast<std::size_t>(t)], t, rng, dataset_root, queries));
      if (!csv_outdir.empty())
        results::write_per_query_csv(csv_outdir / doc.runs.back().per_query_csv, per_query_rows_of(queries));
    }
  return doc;
}

nlohmann::json synthetic_results(const SyntheticOptions& options, const std::string& dataset_root) {
  return results::to_json(synthetic_document(options, dataset_root, {}));
}

void write_synthetic_outdir(const std::filesystem::path& outdir, const SyntheticOptions& options, bool images) {
  const results::ResultsDocument doc = synthetic_document(options, outdir.string(), outdir);
  if (images) {
    for (const auto& ds : options.datasets) {
      const auto root = outdir / "synthetic_datasets" / ds.name;
      std::filesystem::create_directories(root / "query");
      std::filesystem::create_directories(root / "ref");
      for (int i = 0; i < ds.queries; ++i) {
        cv::imwrite((root / "query" / (std::to_string(i) + ".png")).string(), place_image(i, true));
        cv::imwrite((root / "ref" / (std::to_string(i) + ".png")).string(), place_image(i, false));
      }
    }
  }
  results::write_results_json(outdir / "results.json", doc);
}

}  // namespace vprbench::testing
