#pragma once
// gmberton's image names (VPR-datasets-downloader, VPR-methods-evaluation):
// "@utm_east@utm_north@utm_zone@utm_letter@lat@lon@pano_id@tile@heading@pitch@roll@height@timestamp@note@.jpg";
// only the first two fields are needed and required. VPR-methods-evaluation reads them as
// float(path.split("@")[1]) and [2].
#include <filesystem>

#include "vprbench/dataset/radius_positives.h"

namespace vprbench {

// The UTM east/north of `image` from its file name. Throws vprbench::Error, one line naming the file and
// what is wrong (no leading '@', a missing field, a field that is not a finite number).
PlanarPoint utm_of_gmberton_name(const std::filesystem::path& image);

}  // namespace vprbench
