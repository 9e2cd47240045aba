// `netvlad` (Arandjelovic et al. 2016): VGG16 conv5_3 + NetVLAD (K = 64) + whitening PCA to 4096, L2,
// dot product, from an ONNX export. Either the export holds the whole network (the default: its output is
// the 4096-d descriptor), or it stops at conv5_3 and the NetVLAD layer and the PCA come from files
// (clusters=, assign=, pca=). Queries and references are both fed as RGB (the original fed queries as BGR).
#include "vprbench/core/error.h"
#include "vprbench/technique/cnn/cnn_technique.h"
#include "vprbench/technique/cnn/spec_helpers.h"
#include "vprbench/technique/entries.h"

namespace vprbench {

TechniqueEntry netvlad_entry() {
  return {
      "netvlad", "VGG16 + NetVLAD (K=64) + whitening PCA 4096 (Pittsburgh-30k), from ONNX; L2, dot product",
      [](const TechniqueSpec&, SpecParams& params) -> std::unique_ptr<Technique> {
        using namespace cnn;
        CnnPipeline p = read_network_files(
            params, {.technique = "netvlad",
                     .where = "export the Pittsburgh-30k VGG16-NetVLAD weights to ONNX as docs/models.md shows",
                     .model = "models/netvlad/vgg16_netvlad_pitts30k.onnx",
                     .model_help = "ONNX export",
                     .has_config = false});
        p.output = params.get_string("layer", "", "output: empty = the export's output; conv5_3 with clusters=");
        p.preprocess.size = parse_size(params.get_string("size", "640x480", "input WIDTHxHEIGHT"), "size", "netvlad");
        p.preprocess.scale =
            parse_fraction(params.get_string("scale", "1/255", "multiplies the 0..255 pixels"), "scale", "netvlad");
        p.preprocess.mean =
            parse_triple(params.get_string("mean", "0.485/0.456/0.406", "RGB mean after scaling"), "mean", "netvlad");
        p.preprocess.std =
            parse_triple(params.get_string("std", "0.229/0.224/0.225", "RGB std after scaling"), "std", "netvlad");
        const std::string clusters =
            params.get_string("clusters", "", "NetVLAD centroids .npy (64, 512) when the export stops at conv5_3");
        const std::string assign = params.get_string("assign", "", "NetVLAD assignment weights|bias .npy (64, 513)");
        const double alpha = params.get_double("alpha", 100.0, "assignment sharpness without an assign file");
        p.pca_file = params.get_string("pca", "", "whitening PCA .npy (4096, 32768[+1])");
        p.pca_mean_file = params.get_string("pca_mean", "", "mean .npy subtracted before the PCA");
        finish_network_spec(params, p);
        p.preprocess.interpolation = 2;  // cv::INTER_CUBIC, as the original
        p.preprocess.rgb = true;
        if (!clusters.empty()) {
          p.pooling.kind = Pooling::Kind::kNetVlad;
          read_netvlad_clusters(clusters, assign, alpha, p.pooling.centroids, p.pooling.assign_weights,
                                p.pooling.assign_bias);
        }
        return std::make_unique<CnnTechnique>(std::move(p));
      }};
}

}  // namespace vprbench
