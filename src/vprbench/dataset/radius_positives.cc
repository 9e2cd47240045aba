#include "vprbench/dataset/radius_positives.h"

#include <faiss/IndexFlat.h>
#include <faiss/impl/AuxIndexStructures.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>

#include "vprbench/core/error.h"

namespace vprbench {

double heading_difference_deg(double a, double b) {
  double d = std::fmod(std::fabs(a - b), 360.0);
  return d > 180.0 ? 360.0 - d : d;
}

std::vector<std::vector<int>> refs_within_radius(const std::vector<PlanarPoint>& refs,
                                                 const std::vector<PlanarPoint>& queries, double radius_m,
                                                 std::optional<double> heading_threshold_deg) {
  if (!(radius_m >= 0.0) || !std::isfinite(radius_m))
    throw Error("--positive-radius: must be a finite distance >= 0 metres");
  std::vector<std::vector<int>> out(queries.size());
  if (refs.empty() || queries.empty()) return out;
  // Centre in double: see the header (float32 precision on UTM coordinates).
  double mean_east = 0.0, mean_north = 0.0;
  for (const auto* side : {&refs, &queries})
    for (const auto& p : *side) mean_east += p.east, mean_north += p.north;
  const double count = static_cast<double>(refs.size() + queries.size());
  mean_east /= count;
  mean_north /= count;
  const auto centred = [&](const std::vector<PlanarPoint>& points) {
    std::vector<float> xy(points.size() * 2);
    for (std::size_t i = 0; i < points.size(); ++i) {
      xy[2 * i] = static_cast<float>(points[i].east - mean_east);
      xy[2 * i + 1] = static_cast<float>(points[i].north - mean_north);
    }
    return xy;
  };
  const std::vector<float> ref_xy = centred(refs), query_xy = centred(queries);
  faiss::IndexFlatL2 index(2);
  index.add(static_cast<faiss::Index::idx_t>(refs.size()), ref_xy.data());
  // Faiss keeps distances (squared, float32) strictly below its radius: widen it so that no candidate at
  // the boundary is lost to rounding, then decide each in double.
  // Each centred coordinate is off by at most half a float32 step of the largest one, so a distance by at most
  // 2 * sqrt(2) * that: the slack covers it however wide the set.
  double largest = 0.0;
  for (const auto* side : {&refs, &queries})
    for (const auto& p : *side)
      largest = std::max({largest, std::fabs(p.east - mean_east), std::fabs(p.north - mean_north)});
  // Faiss also computes the squared distance as |x|^2 + |y|^2 - 2 x.y in float32, whose cancellation error grows
  // with the square of the set's extent: widen the squared radius by a bound on that too.
  const double slack = 1e-3 + radius_m * 1e-4 + 4.0 * largest * std::numeric_limits<float>::epsilon();
  const double cancellation = 16.0 * largest * largest * std::numeric_limits<float>::epsilon();
  const float search_radius = static_cast<float>((radius_m + slack) * (radius_m + slack) + cancellation);
  faiss::RangeSearchResult result(static_cast<faiss::Index::idx_t>(queries.size()));
  index.range_search(static_cast<faiss::Index::idx_t>(queries.size()), query_xy.data(), search_radius, &result);
  for (std::size_t q = 0; q < queries.size(); ++q) {
    auto& row = out[q];
    for (std::size_t j = result.lims[q]; j < result.lims[q + 1]; ++j) {
      const auto r = static_cast<std::size_t>(result.labels[j]);
      const double de = refs[r].east - queries[q].east, dn = refs[r].north - queries[q].north;
      if (std::sqrt(de * de + dn * dn) > radius_m) continue;
      if (heading_threshold_deg) {
        if (!refs[r].heading_deg || !queries[q].heading_deg) continue;
        if (heading_difference_deg(*refs[r].heading_deg, *queries[q].heading_deg) > *heading_threshold_deg) continue;
      }
      row.push_back(static_cast<int>(r));
    }
    std::sort(row.begin(), row.end());
  }
  return out;
}

std::vector<std::vector<int>> refs_beyond(const std::vector<std::vector<int>>& wide,
                                          const std::vector<std::vector<int>>& narrow) {
  std::vector<std::vector<int>> out(wide.size());
  for (std::size_t q = 0; q < wide.size(); ++q) {
    static const std::vector<int> kNoRefs;
    const auto& n = q < narrow.size() ? narrow[q] : kNoRefs;
    std::set_difference(wide[q].begin(), wide[q].end(), n.begin(), n.end(), std::back_inserter(out[q]));
  }
  return out;
}

}  // namespace vprbench
