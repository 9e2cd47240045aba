#pragma once
#include <vector>

// Positives by distance for the geo-tagged layouts (dbStruct .mat, MSLS; gmberton and GPS CSV share the idea):
// a reference is a positive of a query when it lies within a radius of it on a metric plane such as UTM.
namespace vprbench {

struct PlanarPosition {
  double easting = 0;   // metres
  double northing = 0;  // metres
};

// For each query, the indices of every ref whose Euclidean distance is <= radius_m, sorted. Candidates come
// from a Faiss range search (IndexFlatL2 on mean-centred float32 coordinates, with a margin for float32's
// rounding) and each is kept only when its exact double distance is within the radius, so the result equals
// an exact O(QR) comparison (sklearn's radius_neighbors, also <=) without doing one.
std::vector<std::vector<int>> geo_positives_within(const std::vector<PlanarPosition>& refs,
                                                   const std::vector<PlanarPosition>& queries, double radius_m);

}  // namespace vprbench
