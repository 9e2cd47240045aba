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
        PreprocessParams input = read_preprocess_params(params, "cnn");
        PoolingParams pooling = read_pooling_params(params, "cnn");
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
        load_preprocess_files(input);
        load_pooling_files(pooling, "cnn");
        p.preprocess = std::move(input.preprocess);
        p.pooling = std::move(pooling.pooling);
        return std::make_unique<CnnTechnique>(std::move(p));
      }};
}

}  // namespace vprbench
