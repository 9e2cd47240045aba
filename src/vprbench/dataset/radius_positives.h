#pragma once
// Ground truth of geo-tagged layouts (gmberton, GPS CSV): every reference within a radius of the query, on
// planar (UTM) coordinates in metres, found with Faiss rather than an O(Q x R) loop.
#include <optional>
#include <vector>

namespace vprbench {

struct PlanarPoint {
  double east = 0.0, north = 0.0;       // metres (UTM)
  std::optional<double> heading_deg{};  // compass heading, when the layout has one
};

// refs[q] = sorted indices of `refs` within `radius_m` (distance <= radius_m, as scikit-learn's
// radius_neighbors counts it) of queries[q]; when `heading_threshold_deg` is given, also with
// |heading difference| (wrapped to 0..180) <= the threshold (points without a heading then never match).
//
// Faiss searches in float32, and UTM coordinates are ~1e5-1e7 m, where float32 steps are 3-50 cm: the points are
// first centred on the mean of all of them (in double), which brings them to the span of the set (a few km:
// steps of about a millimetre). Faiss runs with a radius widened by more than that rounding can move a distance,
// and its candidates are then checked in double, so the boundary is exact (within double precision).
std::vector<std::vector<int>> refs_within_radius(const std::vector<PlanarPoint>& refs,
                                                 const std::vector<PlanarPoint>& queries, double radius_m,
                                                 std::optional<double> heading_threshold_deg = std::nullopt);

// |a - b| on the compass, wrapped to 0..180 degrees.
double heading_difference_deg(double a, double b);

// The refs of `wide` that are not in `narrow` (both rows sorted): the soft ground truth's extra refs.
std::vector<std::vector<int>> refs_beyond(const std::vector<std::vector<int>>& wide,
                                          const std::vector<std::vector<int>>& narrow);

}  // namespace vprbench
