#include "vprbench/dataset/image_position.h"

#include <cmath>

#include "vprbench/dataset/utm_projection.h"

namespace vprbench {

std::vector<PlanarPoint> planar_points_of(const std::vector<ImagePosition>& positions) {
  std::vector<PlanarPoint> points;
  points.reserve(positions.size());
  for (const auto& p : positions) points.push_back(PlanarPoint{p.utm_east, p.utm_north, p.heading_deg});
  return points;
}

std::string utm_band_letter(double lat_deg, double lon_deg, int zone) {
  if (zone == 0) return lat_deg >= 0 ? (lon_deg < 0 ? "Y" : "Z") : (lon_deg < 0 ? "A" : "B");
  // Eight-degree bands from 80 S, letters without I and O; X spans 72..84 N (twelve degrees).
  static const char kBands[] = "CDEFGHJKLMNPQRSTUVWX";
  int band = static_cast<int>(std::floor((lat_deg + 80.0) / 8.0));
  if (band < 0) band = 0;
  if (band > 19) band = 19;
  return std::string(1, kBands[band]);
}

ImagePosition position_of_wgs84(double lat_deg, double lon_deg) {
  const UtmPosition utm = utm_of_wgs84(lat_deg, lon_deg);
  ImagePosition p;
  p.utm_east = utm.east;
  p.utm_north = utm.north;
  p.utm_zone = utm.zone;
  p.utm_letter = utm_band_letter(lat_deg, lon_deg, utm.zone);
  p.lat_deg = lat_deg;
  p.lon_deg = lon_deg;
  return p;
}

}  // namespace vprbench
