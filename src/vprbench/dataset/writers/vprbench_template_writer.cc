// --to vprbench: VPR-Bench's template, DIR/query/<i>.<ext>, DIR/ref/<j>.<ext> (links or copies, numbered in the
// order the source layout gave them) and ground_truth_new.npy, readable by numpy, VPR-Bench and vprbench.
#include "vprbench/dataset/writers/entries.h"

namespace vprbench {

namespace {

std::size_t write_template(const Dataset& dataset, const std::filesystem::path& out,
                           const DatasetWriteOptions& options) {
  for (std::size_t i = 0; i < dataset.query_images.size(); ++i)
    place_dataset_image(dataset.query_images[i], out / "query" / indexed_image_name(i, dataset.query_images[i]),
                        options.copy_images);
  for (std::size_t j = 0; j < dataset.ref_images.size(); ++j)
    place_dataset_image(dataset.ref_images[j], out / "ref" / indexed_image_name(j, dataset.ref_images[j]),
                        options.copy_images);
  // A dataset of ground truth alone (no images) becomes ground_truth_new.npy alone: what users of other
  // tools need to evaluate with VPR-Bench.
  write_vprbench_ground_truth(out / "ground_truth_new.npy", dataset.ground_truth);
  return dataset.query_images.size() + dataset.ref_images.size();
}

}  // namespace

DatasetWriter vprbench_template_writer() {
  return {"vprbench", "VPR-Bench's template, as its code and vprbench read it",
          "query/<i>.<ext>, ref/<j>.<ext> (7-digit zero-padded, links or --copy) and ground_truth_new.npy",
          write_template};
}

}  // namespace vprbench
