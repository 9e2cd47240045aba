// `alexnet` (Suenderhauf et al. 2015, as in VPR-Bench): BVLC AlexNet conv3 after ReLU, Gaussian random
// projection to 1064 dims with numpy's np.random.seed(0) matrix, L2, dot product.
#include "vprbench/core/error.h"
#include "vprbench/technique/cnn/cnn_technique.h"
#include "vprbench/technique/cnn/spec_helpers.h"
#include "vprbench/technique/entries.h"

namespace vprbench {

TechniqueEntry alexnet_entry() {
  return {"alexnet", "BVLC AlexNet conv3 (Caffe) + Gaussian random projection to 1064 dims, L2, dot product",
          [](const TechniqueSpec&, SpecParams& params) -> std::unique_ptr<Technique> {
            using namespace cnn;
            CnnPipeline p = read_network_files(
                params, {.technique = "alexnet",
                         .where = "BVLC model zoo: http://dl.caffe.berkeleyvision.org/bvlc_alexnet.caffemodel",
                         .model = "models/alexnet/bvlc_alexnet.caffemodel",
                         .config = "models/alexnet/deploy.prototxt"});
            p.output = params.get_string("layer", "conv3", "blob to read (after its in-place ReLU)");
            p.network.truncate_after_blob = p.output;
            p.project_dims = params.get_int("project", 1064, "random projection dims (0 = none)");
            p.project_seed = static_cast<std::uint32_t>(params.get_int("seed", 0, "np.random.seed of the projection"));
            // The original's Caffe batch held 10 copies of the image and projected all of them; copies=10
            // gives its exact matrix (summed column blocks), at ~10x the set-up time.
            p.project_copies = params.get_int("copies", 1, "1, or 10 for the original's exact projection");
            finish_network_spec(params, p);
            // YUV equalisation, cubic resize of the 8-bit image to 227, then caffe.io.Transformer's
            // channel swap (BGR -> RGB) and raw scale 1/255, no mean.
            p.preprocess.size = {227, 227};
            p.preprocess.interpolation = 2;  // cv::INTER_CUBIC
            p.preprocess.equalize_y = true;
            p.preprocess.rgb = true;
            p.preprocess.scale = 1.0 / 255.0;
            p.pooling.kind = Pooling::Kind::kFlatten;
            if (p.project_copies < 1) throw Error("alexnet: parameter 'copies' must be at least 1");
            return std::make_unique<CnnTechnique>(std::move(p));
          }};
}

}  // namespace vprbench
