// refs_within_radius against an exact double O(QR) comparison, on hand cases and on random cities with
// UTM-sized coordinates and wide extents, where a float32-only search would misjudge points near the radius.
#include "vprbench/dataset/radius_positives.h"

#include <gtest/gtest.h>

#include <random>

namespace vprbench {
namespace {

std::vector<std::vector<int>> geo_positives_brute_force(const std::vector<PlanarPoint>& refs,
                                                        const std::vector<PlanarPoint>& queries, double r) {
  std::vector<std::vector<int>> out(queries.size());
  for (std::size_t q = 0; q < queries.size(); ++q)
    for (std::size_t i = 0; i < refs.size(); ++i) {
      const double de = refs[i].east - queries[q].east, dn = refs[i].north - queries[q].north;
      if (de * de + dn * dn <= r * r) out[q].push_back(static_cast<int>(i));
    }
  return out;
}

TEST(GeoPositives, HandCasesIncludeTheBoundary) {
  // 3-4-5 triangles: (3,4) is exactly 5 away from the origin.
  const std::vector<PlanarPoint> refs = {{500000, 4000000}, {500003, 4000004}, {500006, 4000008}};
  const std::vector<PlanarPoint> queries = {{500000, 4000000}, {500100, 4000100}};
  EXPECT_EQ(refs_within_radius(refs, queries, 5.0), (std::vector<std::vector<int>>{{0, 1}, {}}));
  EXPECT_EQ(refs_within_radius(refs, queries, 4.999), (std::vector<std::vector<int>>{{0}, {}}));
  EXPECT_EQ(refs_within_radius(refs, queries, 10.0), (std::vector<std::vector<int>>{{0, 1, 2}, {}}));
  EXPECT_EQ(refs_within_radius({}, queries, 5.0), (std::vector<std::vector<int>>{{}, {}}));
  EXPECT_TRUE(refs_within_radius(refs, {}, 5.0).empty());
}

TEST(GeoPositives, EqualsExactComparisonOnRandomCities) {
  std::mt19937_64 rng(12);
  for (const double extent : {2000.0, 60000.0}) {
    std::uniform_real_distribution<double> coord(-extent, extent);
    std::vector<PlanarPoint> refs(3000), queries(300);
    for (auto& p : refs) p = {585000 + coord(rng), 4477000 + coord(rng)};
    // Queries at exactly 25 m and at 25 m +- 1 mm from a ref, and anywhere.
    std::uniform_int_distribution<std::size_t> pick(0, refs.size() - 1);
    for (std::size_t i = 0; i < queries.size(); ++i) {
      const auto& r = refs[pick(rng)];
      const double d = i % 3 == 0 ? 25.0 : i % 3 == 1 ? 25.001 : 24.999;
      queries[i] = i % 4 == 3 ? PlanarPoint{585000 + coord(rng), 4477000 + coord(rng)}
                              : PlanarPoint{r.east + d * 0.6, r.north + d * 0.8};
    }
    EXPECT_EQ(refs_within_radius(refs, queries, 25.0), geo_positives_brute_force(refs, queries, 25.0))
        << "extent " << extent;
  }
}

}  // namespace
}  // namespace vprbench
