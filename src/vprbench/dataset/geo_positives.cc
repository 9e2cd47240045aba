#include "vprbench/dataset/geo_positives.h"

#include <faiss/IndexFlat.h>
#include <faiss/impl/AuxIndexStructures.h>

#include <algorithm>
#include <cmath>

namespace vprbench {

std::vector<std::vector<int>> geo_positives_within(const std::vector<PlanarPosition>& refs,
                                                   const std::vector<PlanarPosition>& queries, double radius_m) {
  std::vector<std::vector<int>> positives(queries.size());
  if (refs.empty() || queries.empty() || !(radius_m >= 0)) return positives;
  // Centre on the mean so that float32 keeps centimetres: UTM northings are ~5e6 m, whose float32 step is 0.5 m.
  double mean_e = 0, mean_n = 0;
  for (const auto& p : refs) mean_e += p.easting, mean_n += p.northing;
  mean_e /= static_cast<double>(refs.size());
  mean_n /= static_cast<double>(refs.size());
  double extent = 0;  // largest centred coordinate, which bounds float32's error on squared distances
  auto centred = [&](const std::vector<PlanarPosition>& points) {
    std::vector<float> xy(points.size() * 2);
    for (std::size_t i = 0; i < points.size(); ++i) {
      const double e = points[i].easting - mean_e, n = points[i].northing - mean_n;
      extent = std::max({extent, std::abs(e), std::abs(n)});
      xy[2 * i] = static_cast<float>(e);
      xy[2 * i + 1] = static_cast<float>(n);
    }
    return xy;
  };
  const std::vector<float> ref_xy = centred(refs), query_xy = centred(queries);
  // Faiss may compute |x|^2 + |y|^2 - 2xy in float32, whose error grows with extent^2: widen the search by
  // that bound (and a metre), then decide each candidate exactly in double below.
  const double margin = 1.0 + 1e-6 * radius_m;
  const double search_sq = (radius_m + margin) * (radius_m + margin) + 16.0 * extent * extent * 1.2e-7;
  faiss::IndexFlatL2 index(2);
  index.add(static_cast<faiss::Index::idx_t>(refs.size()), ref_xy.data());
  faiss::RangeSearchResult result(static_cast<faiss::Index::idx_t>(queries.size()));
  index.range_search(static_cast<faiss::Index::idx_t>(queries.size()), query_xy.data(), static_cast<float>(search_sq),
                     &result);
  const double radius_sq = radius_m * radius_m;
  for (std::size_t q = 0; q < queries.size(); ++q) {
    for (std::size_t k = result.lims[q]; k < result.lims[q + 1]; ++k) {
      const auto r = static_cast<std::size_t>(result.labels[k]);
      const double de = refs[r].easting - queries[q].easting, dn = refs[r].northing - queries[q].northing;
      if (de * de + dn * dn <= radius_sq) positives[q].push_back(static_cast<int>(r));
    }
    std::sort(positives[q].begin(), positives[q].end());
  }
  return positives;
}

}  // namespace vprbench
