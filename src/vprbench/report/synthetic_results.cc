#include "vprbench/report/synthetic_results.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "vprbench/io/atomic_file.h"

namespace vprbench::report {

namespace {

using nlohmann::json;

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

json run_json(const SyntheticOptions::Dataset& ds, const std::string& technique, int index, std::mt19937& rng,
              const std::string& dataset_root, std::vector<QueryResult>& queries) {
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

  // PR curve over the top-1 scores: predicted positive when score >= t; recall over the correct queries.
  std::vector<int> order(static_cast<std::size_t>(nq));
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return queries[a].score > queries[b].score; });
  const int positives = static_cast<int>(std::count_if(queries.begin(), queries.end(), [](auto& r) { return r.correct; }));
  const int negatives_tn = ds.true_negatives;
  json recall = json::array(), precision = json::array(), thresholds = json::array();
  json fpr = json::array({0.0}), tpr = json::array({0.0}), roc_thr = json::array({2.0});
  int tp = 0, fp = 0, tn_seen = 0;
  double auc_pr = 0, prev_r = 0, prev_p = 1, auc_roc = 0, prev_f = 0, prev_t = 0;
  for (int k : order) {
    const auto& r = queries[static_cast<std::size_t>(k)];
    (r.correct ? tp : fp) += 1;
    if (r.gt.empty()) ++tn_seen;
    const double rec = positives ? static_cast<double>(tp) / positives : 0, prec = static_cast<double>(tp) / (tp + fp);
    recall.push_back(rec);
    precision.push_back(prec);
    thresholds.push_back(r.score);
    auc_pr += (rec - prev_r) * (prec + prev_p) / 2;
    prev_r = rec;
    prev_p = prec;
    if (negatives_tn > 0 && positives > 0 && (r.correct || r.gt.empty())) {
      const double f = static_cast<double>(tn_seen) / negatives_tn, t = static_cast<double>(tp) / positives;
      fpr.push_back(f);
      tpr.push_back(t);
      roc_thr.push_back(r.score);
      auc_roc += (f - prev_f) * (t + prev_t) / 2;
      prev_f = f;
      prev_t = t;
    }
  }
  const double accuracy = static_cast<double>(positives) / std::max(1, first_tn);
  json recall_at_n = json::object();
  const double tau = 2.0 + 4 * u(rng);  // how fast RecallRate@N saturates
  for (int n = 1; n <= 20; ++n)
    recall_at_n[std::to_string(n)] = std::min(1.0, accuracy + (1 - accuracy) * (1 - std::exp(-(n - 1) / tau)));
  recall_at_n["1"] = accuracy;

  json gaps = json::array(), histogram = json::object();
  std::map<int, int> hist;
  int last = -1;
  for (int q = 0; q < nq; ++q) {
    if (!queries[static_cast<std::size_t>(q)].correct) continue;
    if (last >= 0) {
      gaps.push_back(q - last);
      ++hist[q - last];
    }
    last = q;
  }
  for (const auto& [g, c] : hist) histogram[std::to_string(g)] = c;

  json metrics = {{"auc_pr", auc_pr},
                  {"accuracy", accuracy},
                  {"recall_at_n", recall_at_n},
                  {"recall_at_100_precision", 0.1 * quality},
                  {"recall_at_95_precision", 0.2 * quality},
                  {"extended_precision", 0.5 * (precision.front().get<double>() + 0.1 * quality)},
                  {"f1_max", 0.5 + 0.4 * quality},
                  {"map", 0.4 + 0.5 * quality},
                  {"pcu", nullptr},
                  {"rmf", positives / 3},
                  {"tmf", positives},
                  {"undefined", json::object({{"pcu", "synthetic run"}})}};
  json curves = {{"pr", {{"recall", recall}, {"precision", precision}, {"thresholds", thresholds}}},
                 {"tp_gaps", {{"gaps", gaps}, {"histogram", histogram}}}};
  if (negatives_tn > 0) {
    metrics["auc_roc"] = auc_roc;
    curves["roc"] = {{"fpr", fpr}, {"tpr", tpr}, {"thresholds", roc_thr}};
  } else {
    metrics["auc_roc"] = nullptr;
    metrics["undefined"]["auc_roc"] = "no true negatives in the ground truth";
  }
  // Timings spread over three orders of magnitude; one technique without timing, as precomputed data can be.
  const double encode = 0.005 * std::pow(10.0, 2.8 * std::fmod(0.37 * index + 0.1, 1.0));
  const double match = 3e-6 * std::pow(10.0, 3.2 * std::fmod(0.61 * index + 0.3, 1.0));
  const bool untimed = index == 7;
  json timing = {{"encode_s_per_image", untimed ? json(nullptr) : json(encode)},
                 {"match_s_per_pair", untimed ? json(nullptr) : json(match)},
                 {"match_s_per_pair_float64", nullptr},
                 {"decode_s_per_image", nullptr},
                 {"model_load_s", nullptr},
                 {"encode_wall_s", nullptr},
                 {"match_wall_s", nullptr},
                 {"source", untimed ? "precomputed file without timings" : "synthetic"}};
  json run = {{"dataset",
               {{"name", ds.name},
                {"path", dataset_root + "/synthetic_datasets/" + ds.name},
                {"queries", nq},
                {"refs", ds.queries},
                {"true_negatives", ds.true_negatives},
                {"ground_truth_file", "ground_truth.csv"},
                {"ground_truth_dropped_refs", 0}}},
              {"technique", {{"name", technique}, {"spec", "synthetic:" + technique + ",seed=" + std::to_string(index)}}},
              {"protocol", "standard"},
              {"metrics", metrics},
              {"timing", timing},
              {"curves", curves},
              {"per_query_csv", "per_query/" + ds.name + "/" + technique + ".csv"},
              {"notes", json::array({"synthetic data: not a measurement"})}};
  if (index % 4 != 2) {
    const int dims = 256 << (index % 5);
    run["descriptor"] = {{"dims", dims}, {"bytes", dims * 4}, {"dtype", "float32"}, {"note", ""}};
  }
  return run;
}

std::string per_query_csv_text(const std::vector<QueryResult>& queries) {
  std::string csv = "query,top1_ref,score,correct,ground_truth\n";
  for (std::size_t q = 0; q < queries.size(); ++q) {
    const auto& r = queries[q];
    csv += std::to_string(q) + "," + std::to_string(r.top1) + "," + std::to_string(r.score) + "," +
           (r.correct ? "1" : "0") + ",";
    for (std::size_t i = 0; i < r.gt.size(); ++i) {
      if (i) csv += ' ';
      csv += std::to_string(r.gt[i]);
    }
    csv += "\n";
  }
  return csv;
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
  static const std::vector<std::string> paper{"HOG",     "CoHOG",   "AlexNet",    "AMOSNet", "HybridNet",
                                              "CALC",    "NetVLAD", "RegionVLAD", "AP-GeM",  "DenseVLAD"};
  std::vector<std::string> names;
  for (int i = 0; i < count; ++i)
    names.push_back(i < static_cast<int>(paper.size()) ? paper[static_cast<std::size_t>(i)] : "Technique" + std::to_string(i + 1));
  return names;
}

nlohmann::json synthetic_results(const SyntheticOptions& options, const std::string& dataset_root) {
  std::mt19937 rng(options.seed);
  json runs = json::array();
  std::vector<QueryResult> scratch;
  const auto names = synthetic_technique_names(options.techniques);
  for (const auto& ds : options.datasets)
    for (int t = 0; t < options.techniques; ++t)
      runs.push_back(run_json(ds, names[static_cast<std::size_t>(t)], t, rng, dataset_root, scratch));
  return {{"vprbench_version", "0.1.0"},
          {"created_utc", "2026-01-01T00:00:00Z"},
          {"command", "synthetic_results (test data, not a measurement)"},
          {"machine", {{"hostname", "synthetic"}, {"cpu", "none"}, {"cores", 2}, {"os", "none"}}},
          {"protocol", "standard"},
          {"runs", runs}};
}

void write_synthetic_outdir(const std::filesystem::path& outdir, const SyntheticOptions& options, bool images) {
  // Same generator, same seed: regenerate per-query outcomes alongside the JSON so the CSVs match it.
  std::mt19937 rng(options.seed);
  json runs = json::array();
  std::vector<QueryResult> queries;
  const auto names = synthetic_technique_names(options.techniques);
  for (const auto& ds : options.datasets) {
    for (int t = 0; t < options.techniques; ++t) {
      runs.push_back(run_json(ds, names[static_cast<std::size_t>(t)], t, rng, outdir.string(), queries));
      write_file_atomically(outdir / runs.back()["per_query_csv"].get<std::string>(), per_query_csv_text(queries));
    }
    if (images) {
      const auto root = outdir / "synthetic_datasets" / ds.name;
      std::filesystem::create_directories(root / "query");
      std::filesystem::create_directories(root / "ref");
      for (int i = 0; i < ds.queries; ++i) {
        cv::imwrite((root / "query" / (std::to_string(i) + ".png")).string(), place_image(i, true));
        cv::imwrite((root / "ref" / (std::to_string(i) + ".png")).string(), place_image(i, false));
      }
    }
  }
  json doc = synthetic_results(options, outdir.string());
  doc["runs"] = runs;
  write_file_atomically(outdir / "results.json", doc.dump(1));
}

}  // namespace vprbench::report
