#pragma once
// gmberton's image names (VPR-datasets-downloader, VPR-methods-evaluation):
// "@utm_east@utm_north@utm_zone@utm_letter@lat@lon@pano_id@tile@heading@pitch@roll@height@timestamp@note@.jpg";
// only the first two fields are needed and required. VPR-methods-evaluation reads them as
// float(path.split("@")[1]) and [2].
#include <filesystem>
#include <string>

#include "vprbench/dataset/image_position.h"
#include "vprbench/dataset/radius_positives.h"

namespace vprbench {

// The UTM east/north of `image` from its file name. Throws vprbench::Error, one line naming the file and
// what is wrong (no leading '@', a missing field, a field that is not a finite number).
PlanarPoint utm_of_gmberton_name(const std::filesystem::path& image);

// Everything the name says about the position: east/north as utm_of_gmberton_name (strict), then zone, letter,
// lat, lon and heading where their fields hold a well-formed value. Those are optional, and nothing reads them
// for the ground truth, so an empty or malformed one is left unknown rather than refused.
ImagePosition position_of_gmberton_name(const std::filesystem::path& image);

// The name gmberton's downloader gives an image at `p`: "@0549619.67@4181226.85@10@S@037.77542@-122.51192@"
// + "@@<heading>@@@@@<note>@" + extension. East/north are zero-padded to 7 integer digits with 2 decimals, lat to
// 3 and lon to 4 with 5 decimals, heading as whole degrees 000..359 (his format; he truncates, this rounds, so
// that a name read and written again is the same name). Unknown fields are left empty. `note` (may be empty)
// goes in the note field, e.g. to tell apart two images taken at the same place.
std::string gmberton_image_name(const ImagePosition& p, const std::string& extension, const std::string& note = "");

}  // namespace vprbench
