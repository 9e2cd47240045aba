// `amosnet` and `hybridnet` (Chen et al. 2017; one code, two sets of weights): conv5 after ReLU, max-pooled
// over the original's 30-region spatial pyramid (256 x 30), scored by L1.
#include "vprbench/core/error.h"
#include "vprbench/technique/cnn/cnn_technique.h"
#include "vprbench/technique/cnn/spec_helpers.h"
#include "vprbench/technique/entries.h"

namespace vprbench {

namespace {
TechniqueEntry chen_entry(const std::string& name, const std::string& weights, const std::string& mean,
                          const std::string& summary) {
  return {name, summary, [=](const TechniqueSpec&, SpecParams& params) -> std::unique_ptr<Technique> {
            using namespace cnn;
            CnnPipeline p = read_network_files(
                params, {.technique = name,
                         .where = "the authors' release (Chen et al. 2017), linked from VPR-Bench's must_downloads.txt",
                         .model = "models/" + name + "/" + weights,
                         .config = "models/" + name + "/deploy.prototxt"});
            const std::string mean_file =
                params.get_string("mean", "models/" + name + "/" + mean, "mean .npy (3, 256, 256), BGR");
            p.output = params.get_string("layer", "conv5", "blob to read (after its in-place ReLU)");
            p.network.truncate_after_blob = p.output;
            finish_network_spec(params, p);
            // caffe.io.Transformer: bilinear resize of the float image to 227, BGR, x255 (of /255), minus the
            // mean resized bilinearly from 256 x 256.
            p.preprocess.size = {227, 227};
            p.preprocess.interpolation = 1;  // cv::INTER_LINEAR
            p.preprocess.resize_float = true;
            p.preprocess.rgb = false;
            p.preprocess.scale = 1.0;
            if (!std::filesystem::is_regular_file(mean_file))
              throw Error(mean_file + ": mean file not found for " + name +
                          " (VPR-Bench ships it beside the prototxt; see docs/models.md)");
            p.preprocess.mean_image = read_mean_file(mean_file);
            p.pooling.kind = Pooling::Kind::kSpp;
            p.l2 = false;
            p.score = Score::kL1;
            return std::make_unique<CnnTechnique>(std::move(p));
          }};
}
}  // namespace

TechniqueEntry amosnet_entry() {
  return chen_entry("amosnet", "AmosNet.caffemodel", "amosnet_mean.npy",
                    "AMOSNet conv5 (Caffe), 30-region spatial pyramid max pooling, L1 score");
}

TechniqueEntry hybridnet_entry() {
  return chen_entry("hybridnet", "HybridNet.caffemodel", "hybridnet_mean.npy",
                    "HybridNet conv5 (Caffe), 30-region spatial pyramid max pooling, L1 score");
}

}  // namespace vprbench
