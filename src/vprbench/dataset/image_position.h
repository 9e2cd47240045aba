#pragma once
// Where each image of a geo-tagged dataset was taken, kept on the Dataset (dataset.h) so that writers such as
// `convert --to gmberton` can name images by it and later tools can use it, rather than only turning it into
// ground truth.
#include <optional>
#include <string>
#include <vector>

#include "vprbench/dataset/radius_positives.h"

namespace vprbench {

struct ImagePosition {
  double utm_east = 0.0, utm_north = 0.0;  // metres, the planar position every geo layout has
  // 1..60, or 0 for UPS (GeographicLib's convention); nullopt where the layout does not say (a dbStruct .mat
  // gives bare UTM metres; MSLS without raw.csv).
  std::optional<int> utm_zone;
  std::string utm_letter;                  // the latitude band, "C".."X" (UPS: A, B, Y, Z); "" when unknown
  std::optional<double> lat_deg, lon_deg;  // WGS84, where known (GPS CSV, MSLS raw.csv, gmberton names)
  std::optional<double> heading_deg;       // compass degrees, where known
};

// One position per image, in the order of Dataset::query_images and ref_images (or of the ground truth's rows
// and the map when the images are absent).
struct DatasetPositions {
  std::vector<ImagePosition> queries, refs;
};

// The planar points (east, north, heading) that the radius search uses.
std::vector<PlanarPoint> planar_points_of(const std::vector<ImagePosition>& positions);

// A WGS84 point projected into UTM (UPS near the poles) in its standard zone, with its band letter, lat and lon.
// Callers check the range (|lat| <= 90, |lon| <= 180) first.
ImagePosition position_of_wgs84(double lat_deg, double lon_deg);

// The latitude band letter of a point in `zone` (0 = UPS, where the letter depends on the hemisphere and the
// longitude): "C" for 80..72 S up to "X" for 72..84 N.
std::string utm_band_letter(double lat_deg, double lon_deg, int zone);

}  // namespace vprbench
