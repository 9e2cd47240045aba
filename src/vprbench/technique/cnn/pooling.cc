#include "vprbench/technique/cnn/pooling.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "vprbench/core/error.h"

namespace vprbench::cnn {

std::string Pooling::name() const {
  switch (kind) {
    case Kind::kFlatten:
      return "flatten";
    case Kind::kAverage:
      return "gap";
    case Kind::kMax:
      return "mac";
    case Kind::kGem: {
      std::string text = std::to_string(p);
      text.erase(text.find_last_not_of('0') + 1);
      if (text.back() == '.') text.pop_back();
      return "gem:p=" + text;
    }
    case Kind::kRmac:
      return "rmac";
    case Kind::kSpp:
      return "spp";
    case Kind::kNetVlad:
      return "netvlad";
  }
  return "?";
}

Pooling parse_pooling(const std::string& text, const std::string& technique) {
  Pooling pooling;
  const std::string head = text.substr(0, text.find(':'));
  if (head == "flatten" || head == "none")
    pooling.kind = Pooling::Kind::kFlatten;
  else if (head == "gap" || head == "spoc" || head == "avg")
    pooling.kind = Pooling::Kind::kAverage;
  else if (head == "mac" || head == "max")
    pooling.kind = Pooling::Kind::kMax;
  else if (head == "gem")
    pooling.kind = Pooling::Kind::kGem;
  else if (head == "rmac")
    pooling.kind = Pooling::Kind::kRmac;
  else if (head == "spp")
    pooling.kind = Pooling::Kind::kSpp;
  else if (head == "netvlad")
    pooling.kind = Pooling::Kind::kNetVlad;
  else
    throw Error(technique + ": parameter 'pool' must be flatten, gap, mac, gem[:p=P], rmac, spp or netvlad, got '" +
                text + "'");
  if (head == "gem" && text.size() > 3) {
    const std::string rest = text.substr(4);
    if (rest.rfind("p=", 0) != 0) throw Error(technique + ": pooling '" + text + "': expected gem:p=<number>");
    try {
      std::size_t used = 0;
      pooling.p = std::stod(rest.substr(2), &used);
      if (used != rest.size() - 2 || !(pooling.p > 0)) throw std::invalid_argument("p");
    } catch (const std::exception&) {
      throw Error(technique + ": pooling '" + text + "': p must be a positive number");
    }
  } else if (head != "gem" && head != text) {
    throw Error(technique + ": pooling '" + text + "' takes no options");
  }
  return pooling;
}

cv::Mat channels_by_positions(const cv::Mat& features, int& h, int& w) {
  const int dims = features.dims;
  if (dims == 4 && features.size[0] == 1) {
    h = features.size[2];
    w = features.size[3];
    return cv::Mat(features.size[1], h * w, CV_32F, const_cast<uchar*>(features.ptr()));
  }
  if (dims == 3) {
    h = features.size[1];
    w = features.size[2];
    return cv::Mat(features.size[0], h * w, CV_32F, const_cast<uchar*>(features.ptr()));
  }
  // A flat output (1 x D, or 1 x D x 1 x 1): D channels of one position.
  h = w = 1;
  return cv::Mat(static_cast<int>(features.total()), 1, CV_32F, const_cast<uchar*>(features.ptr()));
}

cv::Mat pool_average(const cv::Mat& cxn) {
  cv::Mat out;
  cv::reduce(cxn, out, 1, cv::REDUCE_AVG, CV_32F);
  return out.reshape(1, 1);
}

cv::Mat pool_max(const cv::Mat& cxn) {
  cv::Mat out;
  cv::reduce(cxn, out, 1, cv::REDUCE_MAX, CV_32F);
  return out.reshape(1, 1);
}

cv::Mat pool_gem(const cv::Mat& cxn, double p) {
  // (mean of max(x, eps)^p)^(1/p): the clamp keeps the root real for negative activations (as in the
  // generalised-mean pooling of Radenovic et al.).
  constexpr double kEps = 1e-6;
  cv::Mat out(1, cxn.rows, CV_32F);
  for (int c = 0; c < cxn.rows; ++c) {
    const float* row = cxn.ptr<float>(c);
    double sum = 0;
    for (int i = 0; i < cxn.cols; ++i) sum += std::pow(std::max<double>(row[i], kEps), p);
    out.at<float>(0, c) = static_cast<float>(std::pow(sum / cxn.cols, 1.0 / p));
  }
  return out;
}

namespace {
// Per-channel max over rows [r0, r1) x cols [c0, c1) of a C x (H*W) map.
void region_max(const cv::Mat& cxn, int w, int r0, int r1, int c0, int c1, float* out, int stride) {
  for (int c = 0; c < cxn.rows; ++c) {
    const float* map = cxn.ptr<float>(c);
    float best = -INFINITY;
    for (int r = r0; r < r1; ++r)
      for (int k = c0; k < c1; ++k) best = std::max(best, map[r * w + k]);
    out[c * stride] = best;
  }
}

void l2_normalize_eps(cv::Mat& v, double eps) { v /= (cv::norm(v, cv::NORM_L2) + eps); }
}  // namespace

cv::Mat pool_rmac(const cv::Mat& cxn, int h, int w, int levels) {
  // Regions of Tolias et al. (ICLR 2016) as laid out by the cirtorch implementation: square regions of
  // side 2 min(H,W)/(l+1) at scales l = 1..L, ~40% overlap, with extra regions along the longer side.
  constexpr double kOverlap = 0.4, kEps = 1e-6;
  const int side = std::min(h, w);
  int extra_w = 0, extra_h = 0;
  if (h != w) {
    double best = INFINITY;
    int best_index = 0;
    for (int steps = 2; steps <= 7; ++steps) {
      const double b = static_cast<double>(std::max(h, w) - side) / (steps - 1);
      const double err =
          std::abs((static_cast<double>(side) * side - side * b) / (static_cast<double>(side) * side) - kOverlap);
      if (err < best) {
        best = err;
        best_index = steps - 2;
      }
    }
    (h < w ? extra_w : extra_h) = best_index + 1;
  }
  cv::Mat sum(1, cxn.rows, CV_32F);
  region_max(cxn, w, 0, h, 0, w, sum.ptr<float>(), 1);
  l2_normalize_eps(sum, kEps);
  cv::Mat region(1, cxn.rows, CV_32F);
  for (int l = 1; l <= levels; ++l) {
    const int wl = static_cast<int>(std::floor(2.0 * side / (l + 1)));
    if (wl == 0) continue;
    const int wl2 = static_cast<int>(std::floor(wl / 2.0 - 1));
    auto starts = [&](int length, int extra) {
      std::vector<int> out;
      const double b = (l + extra == 1) ? 0.0 : static_cast<double>(length - wl) / (l + extra - 1);
      for (int i = 0; i < l + extra; ++i) out.push_back(static_cast<int>(std::floor(wl2 + i * b)) - wl2);
      return out;
    };
    for (int r0 : starts(h, extra_h))
      for (int c0 : starts(w, extra_w)) {
        region_max(cxn, w, r0, std::min(h, r0 + wl), c0, std::min(w, c0 + wl), region.ptr<float>(), 1);
        l2_normalize_eps(region, kEps);
        sum += region;
      }
  }
  return sum;
}

cv::Mat pool_spp(const cv::Mat& cxn, int h, int w) {
  // The original's half-open slices on a 13 x 13 conv5 map, per pyramid level.
  static const std::array<std::vector<std::pair<int, int>>, 4> kOriginal = {{
      {{0, 13}},
      {{0, 6}, {7, 12}},
      {{0, 4}, {5, 8}, {9, 12}},
      {{0, 3}, {4, 6}, {7, 9}, {10, 12}},
  }};
  auto ranges = [&](int level, int length) {
    if (h == 13 && w == 13) return kOriginal[level - 1];
    std::vector<std::pair<int, int>> out;
    for (int i = 0; i < level; ++i)
      out.emplace_back(i * length / level, std::max(i * length / level + 1, ((i + 1) * length + level - 1) / level));
    return out;
  };
  cv::Mat out(1, cxn.rows * 30, CV_32F);
  float* values = out.ptr<float>();
  int region = 0;
  for (int level = 1; level <= 4; ++level)
    for (const auto& [r0, r1] : ranges(level, h))
      for (const auto& [c0, c1] : ranges(level, w)) region_max(cxn, w, r0, r1, c0, c1, values + region++, 30);
  return out;
}

cv::Mat pool_netvlad(const cv::Mat& cxn, const cv::Mat& centroids, const cv::Mat& weights, const cv::Mat& bias) {
  const int c = cxn.rows, n = cxn.cols, k = centroids.rows;
  if (centroids.cols != c)
    throw Error("netvlad: the cluster file has " + std::to_string(centroids.cols) + "-d centroids, the layer gives " +
                std::to_string(c) + " channels");
  // Each local descriptor (a column) is L2-normalised before assignment and aggregation.
  cv::Mat x = cxn.clone();
  for (int i = 0; i < n; ++i) {
    cv::Mat col = x.col(i);
    const double norm = cv::norm(col, cv::NORM_L2);
    if (norm > 1e-12) col /= norm;
  }
  cv::Mat logits = weights * x;  // K x N
  for (int j = 0; j < k; ++j) logits.row(j) += bias.at<float>(0, j);
  cv::Mat assign(k, n, CV_32F);
  for (int i = 0; i < n; ++i) {
    double top = -INFINITY;
    for (int j = 0; j < k; ++j) top = std::max<double>(top, logits.at<float>(j, i));
    double total = 0;
    for (int j = 0; j < k; ++j) total += std::exp(logits.at<float>(j, i) - top);
    for (int j = 0; j < k; ++j)
      assign.at<float>(j, i) = static_cast<float>(std::exp(logits.at<float>(j, i) - top) / total);
  }
  cv::Mat vlad = assign * x.t();  // K x C: sum_n a_kn x_n
  cv::Mat mass;
  cv::reduce(assign, mass, 1, cv::REDUCE_SUM, CV_32F);  // K x 1
  for (int j = 0; j < k; ++j) {
    cv::Mat row = vlad.row(j);
    row -= mass.at<float>(j, 0) * centroids.row(j);
    const double norm = cv::norm(row, cv::NORM_L2);  // intra-normalisation
    if (norm > 1e-12) row /= norm;
  }
  cv::Mat flat = vlad.reshape(1, 1).clone();
  l2_normalize(flat);
  return flat;
}

cv::Mat Pooling::apply(const cv::Mat& features) const {
  int h = 0, w = 0;
  const cv::Mat cxn = channels_by_positions(features, h, w);
  switch (kind) {
    case Kind::kFlatten:
      return cv::Mat(1, static_cast<int>(features.total()), CV_32F, const_cast<uchar*>(features.ptr())).clone();
    case Kind::kAverage:
      return pool_average(cxn);
    case Kind::kMax:
      return pool_max(cxn);
    case Kind::kGem:
      return pool_gem(cxn, p);
    case Kind::kRmac:
      return pool_rmac(cxn, h, w, rmac_levels);
    case Kind::kSpp:
      return pool_spp(cxn, h, w);
    case Kind::kNetVlad:
      return pool_netvlad(cxn, centroids, assign_weights, assign_bias);
  }
  return {};
}

void l2_normalize(cv::Mat& row) {
  const double norm = cv::norm(row, cv::NORM_L2);
  if (norm > 0) row /= norm;
}

}  // namespace vprbench::cnn
