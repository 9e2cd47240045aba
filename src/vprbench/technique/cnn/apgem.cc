// `apgem` (Revaud et al. 2019): ResNet101 with generalised-mean pooling trained with the AP loss, 2048
// dims, from an ONNX export, 640 x 480 input. The export may end with the descriptor (the default) or at
// the last residual block (layer=..., then pool=gem:p=3 here; pca= adds the learned whitening).
#include "vprbench/technique/cnn/cnn_technique.h"
#include "vprbench/technique/cnn/spec_helpers.h"
#include "vprbench/technique/entries.h"

namespace vprbench {

TechniqueEntry apgem_entry() {
  return {"apgem", "ResNet101-AP-GeM (2048 dims) from ONNX, 640x480, L2, dot product",
          [](const TechniqueSpec&, SpecParams& params) -> std::unique_ptr<Technique> {
            using namespace cnn;
            CnnPipeline p = read_network_files(
                params,
                {.technique = "apgem",
                 .where = "naver/deep-image-retrieval's Resnet-101-AP-GeM.pt, exported to ONNX as docs/models.md shows",
                 .model = "models/apgem/Resnet-101-AP-GeM.onnx",
                 .model_help = "ONNX export",
                 .has_config = false});
            p.output = params.get_string("layer", "", "output: empty = the export's descriptor");
            p.pooling = parse_pooling(
                params.get_string("pool", "flatten", "flatten for a descriptor output; gem:p=3 for a feature map"),
                "apgem");
            p.preprocess.size = parse_size(params.get_string("size", "640x480", "input WIDTHxHEIGHT"), "size", "apgem");
            p.preprocess.scale =
                parse_fraction(params.get_string("scale", "1/255", "multiplies the 0..255 pixels"), "scale", "apgem");
            p.preprocess.mean =
                parse_triple(params.get_string("mean", "0.485/0.456/0.406", "RGB mean after scaling"), "mean", "apgem");
            p.preprocess.std =
                parse_triple(params.get_string("std", "0.229/0.224/0.225", "RGB std after scaling"), "std", "apgem");
            p.pca_file = params.get_string("pca", "", "whitening .npy (2048, 2048[+1]) after pooling");
            finish_network_spec(params, p);
            p.preprocess.interpolation = 1;  // cv::INTER_LINEAR
            p.preprocess.rgb = true;
            return std::make_unique<CnnTechnique>(std::move(p));
          }};
}

}  // namespace vprbench
