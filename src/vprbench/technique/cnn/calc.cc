// `calc` (Merrill & Huang 2018): the CALC auto-encoder's `descriptor` blob (1064 dims), L2, dot product.
#include "vprbench/technique/cnn/cnn_technique.h"
#include "vprbench/technique/cnn/spec_helpers.h"
#include "vprbench/technique/entries.h"

namespace vprbench {

TechniqueEntry calc_entry() {
  return {"calc", "CALC convolutional auto-encoder (Caffe) 'descriptor' blob, 1064 dims, L2, dot product",
          [](const TechniqueSpec&, SpecParams& params) -> std::unique_ptr<Technique> {
            using namespace cnn;
            CnnPipeline p =
                read_network_files(params, {.technique = "calc",
                                            .where = "the authors' release: http://udel.edu/~nmerrill/calc.tar.gz",
                                            .model = "models/calc/calc.caffemodel",
                                            .config = "models/calc/deploy.prototxt"});
            p.output = params.get_string("layer", "descriptor", "blob to read");
            p.network.truncate_after_blob = p.output;
            finish_network_spec(params, p);
            // YUV equalisation, grey, cubic resize of the 8-bit image to 160 x 120, raw scale 1/255.
            p.preprocess.size = {160, 120};
            p.preprocess.interpolation = 2;  // cv::INTER_CUBIC
            p.preprocess.equalize_y = true;
            p.preprocess.gray = true;
            p.preprocess.scale = 1.0 / 255.0;
            p.pooling.kind = Pooling::Kind::kFlatten;
            return std::make_unique<CnnTechnique>(std::move(p));
          }};
}

}  // namespace vprbench
