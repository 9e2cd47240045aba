// --to gmberton: gmberton's VPR-datasets-downloader layout names every image by its position
// (database/@east@north@zone@letter@lat@lon@...@.jpg, queries/ likewise), and its readers derive the ground truth
// from the names (positives within 25 m). Any geo-tagged source can be written (Dataset::positions); one without
// coordinates is refused, rather than invent positions.
#include <cstdio>
#include <set>

#include "vprbench/core/error.h"
#include "vprbench/dataset/gmberton_names.h"
#include "vprbench/dataset/radius_positives.h"
#include "vprbench/dataset/writers/entries.h"

namespace vprbench {

namespace {

namespace fs = std::filesystem;

constexpr double kGmbertonWriterRadiusM = 25.0;  // what VPR-methods-evaluation reads the names with

// Places one side's images under `folder` and returns the positions as the names now say them (rounded to the
// names' precision). Two images at the same place get their source index in the note field, so that neither
// replaces the other.
std::vector<PlanarPoint> write_gmberton_side(const std::vector<fs::path>& images,
                                             const std::vector<ImagePosition>& positions, const fs::path& folder,
                                             bool copy) {
  std::set<std::string> used;
  std::vector<PlanarPoint> written;
  for (std::size_t i = 0; i < images.size(); ++i) {
    const std::string extension = images[i].extension().string();
    std::string name = gmberton_image_name(positions[i], extension);
    if (!used.insert(name).second) {
      name = gmberton_image_name(positions[i], extension, std::string("vprbench").append(std::to_string(i)));
      used.insert(name);
    }
    place_dataset_image(images[i], folder / name, copy);
    written.push_back(utm_of_gmberton_name(name));
  }
  return written;
}

std::size_t write_gmberton(const Dataset& dataset, const fs::path& out, const DatasetWriteOptions& options) {
  if (!dataset.positions)
    throw Error(dataset.root.string() +
                ": cannot write the gmberton layout: its file names carry each image's UTM "
                "coordinates (@east@north@zone@letter@lat@lon@), and this dataset (layout " +
                dataset.layout + ") has no coordinates; convert it --to vprbench or --to csv instead");
  if (!dataset.has_images())
    throw Error(dataset.root.string() + ": cannot write the gmberton layout: the dataset has no images (layout " +
                dataset.layout + " read its ground truth alone), and that layout is made of image files");
  const DatasetPositions& p = *dataset.positions;
  if (p.queries.size() != dataset.query_images.size() || p.refs.size() != dataset.ref_images.size())
    throw Error(dataset.root.string() + ": internal mismatch between the images and their positions");
  const auto refs = write_gmberton_side(dataset.ref_images, p.refs, out / "database", options.copy_images);
  const auto queries = write_gmberton_side(dataset.query_images, p.queries, out / "queries", options.copy_images);
  // The written set's positives are whatever lies within 25 m of the names: say so when the source's differ (a
  // --positive-radius, a dbStruct's posDistThr, a --heading-threshold), rather than change the metrics unseen.
  const auto derived = refs_within_radius(refs, queries, kGmbertonWriterRadiusM);
  std::size_t differ = 0;
  for (std::size_t q = 0; q < derived.size(); ++q) {
    const std::vector<int> none;
    const auto& source = q < dataset.ground_truth.refs.size() ? dataset.ground_truth.refs[q] : none;
    if (derived[q] != source) ++differ;
  }
  if (differ)
    std::fprintf(stderr,
                 "vprbench: warning: %s: %zu of %zu queries have other positives within %g m of the written names "
                 "than in the source's ground truth (read the written set with the source's --positive-radius)\n",
                 dataset.root.c_str(), differ, derived.size(), kGmbertonWriterRadiusM);
  return dataset.query_images.size() + dataset.ref_images.size();
}

}  // namespace

DatasetWriter gmberton_writer() {
  return {"gmberton", "gmberton's VPR-datasets-downloader layout (needs a geo-tagged source)",
          "database/ and queries/ with images named @east@north@zone@letter@lat@lon@@@heading@@@@@@.<ext> (links or "
          "--copy)",
          write_gmberton};
}

}  // namespace vprbench
