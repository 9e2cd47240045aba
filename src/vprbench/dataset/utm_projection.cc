#include "vprbench/dataset/utm_projection.h"

#include <GeographicLib/UTMUPS.hpp>

namespace vprbench {

UtmPosition utm_of_wgs84(double lat_deg, double lon_deg) {
  UtmPosition p;
  GeographicLib::UTMUPS::Forward(lat_deg, lon_deg, p.zone, p.northp, p.east, p.north);
  return p;
}

}  // namespace vprbench
