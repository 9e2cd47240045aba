// `cnn`: any ONNX / Caffe / TensorFlow network, one layer, a pooling, optional PCA and projection.
#include "vprbench/core/error.h"
#include "vprbench/technique/cnn/cnn_technique.h"
#include "vprbench/technique/cnn/spec_helpers.h"
#include "vprbench/technique/entries.h"

namespace vprbench {

TechniqueEntry cnn_entry() {
  return {
      "cnn",
      "any ONNX/Caffe/TensorFlow network: a layer, a pooling (flatten, gap, mac, gem, rmac, spp, netvlad), PCA, L2",
      [](const TechniqueSpec&, SpecParams& params) -> std::unique_ptr<Technique> {
        using namespace cnn;
        CnnPipeline p = read_network_files(
            params, {.technique = "cnn",
                     .where = "a model file you exported; docs/techniques.md shows how",
                     .model_help = "model file: .onnx, .caffemodel (with config=.prototxt) or .pb",
                     .config_help = "network definition for Caffe (.prototxt) or TensorFlow (.pbtxt)"});
        p.output = params.get_string("layer", "", "output layer (ONNX/TF) or blob (Caffe) to read; empty = the last");
        p.preprocess.size = parse_size(params.get_string("size", "224x224", "input WIDTHxHEIGHT"), "size", "cnn");
        const std::string colour =
            params.get_string("colour", "rgb", "channel order fed to the network: rgb, bgr or gray");
        if (colour != "rgb" && colour != "bgr" && colour != "gray")
          throw Error("cnn: parameter 'colour' must be rgb, bgr or gray, got '" + colour + "'");
        p.preprocess.rgb = colour == "rgb";
        p.preprocess.gray = colour == "gray";
        p.preprocess.scale =
            parse_fraction(params.get_string("scale", "1/255", "multiplies the 0..255 pixels"), "scale", "cnn");
        p.preprocess.mean = parse_triple(
            params.get_string("mean", "0", "per-channel mean after scaling, in network order (a/b/c)"), "mean", "cnn");
        p.preprocess.std = parse_triple(
            params.get_string("std", "1", "per-channel std after scaling, in network order (a/b/c)"), "std", "cnn");
        const std::string mean_file =
            params.get_string("mean_file", "", "per-pixel mean: .npy (C,H,W) or Caffe .binaryproto");
        p.preprocess.interpolation =
            parse_interpolation(params.get_string("interp", "linear", "resize: linear, cubic, area, nearest"), "cnn");
        p.preprocess.resize_float =
            params.get_bool("resize_float", false, "resize float values (Caffe Transformer) instead of 8-bit pixels");
        p.preprocess.equalize_y = params.get_bool("equalize", false, "YUV histogram equalisation of Y first");
        p.pooling = parse_pooling(
            params.get_string("pool", "flatten", "flatten, gap, mac, gem[:p=3], rmac, spp, netvlad"), "cnn");
        const std::string clusters = params.get_string("clusters", "", "netvlad: centroids .npy (K, C)");
        const std::string assign = params.get_string("assign", "", "netvlad: assignment weights|bias .npy (K, C+1)");
        const double alpha = params.get_double("alpha", 100.0, "netvlad: assignment sharpness without an assign file");
        p.pca_file = params.get_string("pca", "", "PCA/whitening .npy (D_out, D_in[+1]) applied after pooling");
        p.pca_mean_file = params.get_string("pca_mean", "", "mean .npy (D_in) subtracted before the PCA");
        p.project_dims = params.get_int("project", 0, "Gaussian random projection to this many dims (0 = none)");
        p.project_seed = static_cast<std::uint32_t>(params.get_int("seed", 0, "projection seed (numpy legacy randn)"));
        p.l2 = params.get_bool("l2", true, "L2-normalise the descriptor");
        const std::string score = params.get_string("score", "dot", "dot or l1");
        if (score != "dot" && score != "l1")
          throw Error("cnn: parameter 'score' must be dot or l1, got '" + score + "'");
        p.score = score == "l1" ? Score::kL1 : Score::kDot;
        finish_network_spec(params, p);
        if (p.network.model.empty())
          throw Error("cnn: parameter 'model' is required (an .onnx, .caffemodel or .pb file)");
        if (!mean_file.empty()) p.preprocess.mean_image = read_mean_file(mean_file);
        if (p.pooling.kind == Pooling::Kind::kNetVlad) {
          if (clusters.empty()) throw Error("cnn: pool=netvlad needs clusters=<centroids .npy>");
          read_netvlad_clusters(clusters, assign, alpha, p.pooling.centroids, p.pooling.assign_weights,
                                p.pooling.assign_bias);
        }
        return std::make_unique<CnnTechnique>(std::move(p));
      }};
}

}  // namespace vprbench
