// --to gmberton: gmberton's VPR-datasets-downloader layout names every image by its UTM coordinates
// (database/@east@north@zone@letter@lat@lon@...@.jpg, queries/ likewise), and its readers derive the ground
// truth from them. A Dataset carries no coordinates yet (the geo-tagged readers will add them), so no source
// can be written in this layout: the writer says why, once, rather than invent positions.
#include "vprbench/core/error.h"
#include "vprbench/dataset/writers/entries.h"

namespace vprbench {

namespace {

std::size_t write_gmberton(const Dataset& dataset, const std::filesystem::path&, const DatasetWriteOptions&) {
  throw Error(dataset.root.string() +
              ": cannot write the gmberton layout: its file names carry each image's UTM "
              "coordinates (@east@north@zone@letter@lat@lon@), and this dataset (layout " +
              dataset.layout + ") has no coordinates; convert it --to vprbench or --to csv instead");
}

}  // namespace

DatasetWriter gmberton_writer() {
  return {"gmberton", "gmberton's VPR-datasets-downloader layout (needs a source with UTM coordinates)",
          "database/ and queries/ with images named @east@north@zone@letter@lat@lon@@.jpg", write_gmberton};
}

}  // namespace vprbench
