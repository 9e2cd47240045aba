#pragma once
// WGS84 latitude/longitude to UTM (UPS near the poles) through GeographicLib, in each point's standard zone.

namespace vprbench {

struct UtmPosition {
  int zone = 0;  // 1..60, 0 = UPS
  bool northp = true;
  double east = 0.0, north = 0.0;  // metres
};

// Throws GeographicLib::GeographicErr outside its domain; callers check the range first.
UtmPosition utm_of_wgs84(double lat_deg, double lon_deg);

}  // namespace vprbench
