// `torchscript`: a TorchScript module on libtorch, with the pre-processing and poolings of `cnn`.
#include "vprbench/technique/torchscript/torchscript.h"

#include <chrono>

#include "vprbench/core/error.h"
#include "vprbench/technique/cnn/spec_helpers.h"
#include "vprbench/technique/entries.h"
#include "vprbench/technique/torchscript/torch_model.h"

namespace vprbench {
namespace torchscript {

namespace {
// Runs of the module at build time: the profiling executor of TorchScript optimises the graph after its
// first runs, which must not fall in the timed encode.
constexpr int kTorchWarmUpRuns = 3;
}  // namespace

TorchScriptTechnique::TorchScriptTechnique(TorchScriptPipeline pipeline) : pipeline_(std::move(pipeline)) {
  const auto start = std::chrono::steady_clock::now();
  model_ = std::make_unique<TorchModel>(pipeline_.model);
  const cv::Mat probe(pipeline_.preprocess.size, CV_8UC3, cv::Scalar(128, 128, 128));
  const cv::Mat blob = pipeline_.preprocess.blob(probe);
  cv::Mat output;
  for (int i = 0; i < kTorchWarmUpRuns; ++i) output = model_->forward(blob);
  // The output's shape is checked against the pooling here, so that a wrong pooling fails with one line
  // before any image is read.
  const cv::Mat row = describe_output(output);
  if (!pipeline_.pca_file.empty())
    pca_ = cnn::read_linear_map(pipeline_.pca_file, pipeline_.pca_mean_file, static_cast<int>(row.total()));
  load_s_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

TorchScriptTechnique::~TorchScriptTechnique() = default;

cv::Mat TorchScriptTechnique::model_output(const cv::Mat& blob) const {
  // One intra-op thread per worker of the encode pool: the images are already spread over our threads, and
  // t_e is a single-thread time (libtorch's setting is per thread under OpenMP, so each worker sets it once).
  thread_local bool single_thread = false;
  if (!single_thread) {
    TorchModel::set_threads(1);
    single_thread = true;
  }
  return model_->forward(blob);
}

cv::Mat TorchScriptTechnique::describe_output(const cv::Mat& output) const {
  cv::Mat row = pool_model_output(output, pipeline_.pooling, pipeline_.tokens, pipeline_.model);
  if (!pca_.empty()) row = pca_.apply(row);
  if (pipeline_.l2) cnn::l2_normalize(row);
  return row;
}

Descriptor TorchScriptTechnique::encode(const cv::Mat& bgr) const {
  Descriptor d;
  d.values = describe_output(model_output(input_blob(bgr)));
  return d;
}

void TorchScriptTechnique::match_one(const Descriptor& query, const std::vector<Descriptor>& refs, double* out_row,
                                     Protocol) const {
  // Dot product (cosine of L2-normalised rows), accumulated in float64.
  const std::size_t n = query.values.total();
  auto dot = [n](const auto* q, const auto* r) {
    double acc = 0;
    for (std::size_t i = 0; i < n; ++i) acc += static_cast<double>(q[i]) * static_cast<double>(r[i]);
    return acc;
  };
  for (std::size_t k = 0; k < refs.size(); ++k) {
    const cv::Mat& ref = refs[k].values;
    if (ref.total() != n || ref.depth() != query.values.depth())
      throw Error("torchscript: descriptors of different sizes cannot be compared");
    out_row[k] = query.values.depth() == CV_64F ? dot(query.values.ptr<double>(), ref.ptr<double>())
                                                : dot(query.values.ptr<float>(), ref.ptr<float>());
  }
}

Descriptor TorchScriptTechnique::to_float64(const Descriptor& descriptor) const {
  Descriptor d;
  descriptor.values.convertTo(d.values, CV_64F);
  return d;
}

TechniqueOutput TorchScriptTechnique::evaluate(const Dataset& dataset, const RunContext& context) {
  TechniqueOutput output = ImageTechnique::evaluate(dataset, context);
  output.timing.model_load_s = load_s_;
  return output;
}

}  // namespace torchscript

TechniqueEntry torchscript_entry() {
  return {
      "torchscript",
      "a TorchScript model (torch.jit.trace/script) on libtorch: the cnn pre-processing and poolings, ViT tokens, L2",
      [](const TechniqueSpec&, SpecParams& params) -> std::unique_ptr<Technique> {
        using namespace torchscript;
        TorchScriptPipeline p;
        p.model = params.get_string("model", "", "TorchScript file written by torch.jit.save (.pt)");
        cnn::PreprocessParams input = cnn::read_preprocess_params(params, "torchscript");
        cnn::PoolingParams pooling = cnn::read_pooling_params(params, "torchscript");
        const std::string tokens =
            params.get_string("tokens", "none", "(N, T, C) token outputs: none, cls, mean or gem[:p=3]");
        const int skip = params.get_int("skip_tokens", 1, "tokens=mean/gem: leading tokens left out (CLS, registers)");
        p.tokens = parse_token_pooling(tokens, skip, "torchscript");
        p.pca_file = params.get_string("pca", "", "PCA/whitening .npy (D_out, D_in[+1]) applied after pooling");
        p.pca_mean_file = params.get_string("pca_mean", "", "mean .npy (D_in) subtracted before the PCA");
        p.l2 = params.get_bool("l2", true, "L2-normalise the descriptor");
        params.reject_unknown();
        p.spec = params.canonical_spec();
        if (!TorchModel::available()) TorchModel(p.model);  // throws: this build has no libtorch
        if (p.model.empty()) throw Error("torchscript: parameter 'model' is required (a TorchScript .pt file)");
        cnn::load_preprocess_files(input);
        cnn::load_pooling_files(pooling, "torchscript");
        p.preprocess = std::move(input.preprocess);
        p.pooling = std::move(pooling.pooling);
        return std::make_unique<TorchScriptTechnique>(std::move(p));
      }};
}

}  // namespace vprbench
