#include "vprbench/technique/densevlad/densevlad.h"

#include <cstdio>
#include <sstream>

#include <cblas.h>

#include "vprbench/core/error.h"
#include "vprbench/technique/densevlad/vlad.h"
#include "vprbench/technique/entries.h"

namespace vprbench::densevlad {

cv::Mat image_vlad(const cv::Mat& bgr, const DenseVladModel& model, const DenseSiftOptions& sift) {
  const cv::Mat grey = prepare_grey_image(bgr, sift);
  VladAccumulator accumulator(model.centroids);
  for_each_dense_sift_block(grey, sift, [&](int, const float* rows, int count) { accumulator.add(rows, count); });
  return normalized_vlad(accumulator, model.words());
}

cv::Mat whiten_and_normalize(const cv::Mat& vlad, const DenseVladModel& model) {
  cv::Mat out = model.whitening.empty() ? vlad.clone() : model.whitening.apply(vlad);
  l2_normalize(out);
  return out;
}

DenseVladTechnique::DenseVladTechnique(std::shared_ptr<const DenseVladModel> model, DenseSiftOptions sift,
                                       std::string spec)
    : model_(std::move(model)), sift_(std::move(sift)), spec_(std::move(spec)) {}

Descriptor DenseVladTechnique::encode(const cv::Mat& bgr) const {
  return {whiten_and_normalize(image_vlad(bgr, *model_, sift_), *model_), {}};
}

namespace {

double dot(const cv::Mat& a, const cv::Mat& b) {
  if (a.cols != b.cols || a.type() != b.type()) throw Error("densevlad: descriptors of different sizes or types");
  return a.dot(b);  // both rows are unit-length, so this is the cosine
}

// Stacks single-row descriptors into one contiguous N x D CV_32F matrix.
cv::Mat stack(const std::vector<Descriptor>& descriptors, int dims) {
  cv::Mat out(static_cast<int>(descriptors.size()), dims, CV_32F);
  for (std::size_t i = 0; i < descriptors.size(); ++i) {
    const cv::Mat& v = descriptors[i].values;
    if (v.rows != 1 || v.cols != dims) throw Error("densevlad: descriptors of different sizes");
    v.convertTo(out.row(static_cast<int>(i)), CV_32F);
  }
  return out;
}

}  // namespace

void DenseVladTechnique::match_one(const Descriptor& query, const std::vector<Descriptor>& refs, double* out_row,
                                   Protocol /*dot under both*/) const {
  for (std::size_t r = 0; r < refs.size(); ++r) out_row[r] = dot(query.values, refs[r].values);
}

void DenseVladTechnique::match_all(const std::vector<Descriptor>& queries, const std::vector<Descriptor>& refs,
                                   ScoreMatrix& out, int /*threads: BLAS uses its own pool*/,
                                   Protocol /*dot under both*/, Progress* progress) const {
  out = ScoreMatrix(queries.size(), refs.size());
  if (queries.empty() || refs.empty()) return;
  const int dims = queries.front().values.cols;
  const cv::Mat q = stack(queries, dims), r = stack(refs, dims);
  cv::Mat scores(q.rows, r.rows, CV_32F);
  cblas_sgemm(CblasRowMajor, CblasNoTrans, CblasTrans, q.rows, r.rows, dims, 1.0f, q.ptr<float>(), dims, r.ptr<float>(),
              dims, 0.0f, scores.ptr<float>(), r.rows);
  for (int i = 0; i < q.rows; ++i)
    for (int j = 0; j < r.rows; ++j) out.at(i, j) = scores.at<float>(i, j);
  if (progress) progress->advance(queries.size());  // one GEMM: all rows at once
}

DescriptorInfo DenseVladTechnique::describe(const Descriptor& descriptor) const {
  DescriptorInfo info;
  info.dims = descriptor.values.total();
  info.bytes = info.dims * descriptor.values.elemSize();
  info.dtype = descriptor.values.depth() == CV_64F ? "float64" : "float32";
  info.note = "VLAD of " + std::to_string(model_->words()) + " words x 128 RootSIFT dims" +
              (model_->whitening.empty() ? std::string(", not whitened")
                                         : ", PCA-whitened to " + std::to_string(model_->output_dims()));
  return info;
}

Descriptor DenseVladTechnique::to_float64(const Descriptor& descriptor) const {
  Descriptor out;
  descriptor.values.convertTo(out.values, CV_64F);
  return out;
}

}  // namespace vprbench::densevlad

namespace vprbench {

TechniqueEntry densevlad_entry() {
  using namespace densevlad;
  return {
      "densevlad",
      "DenseVLAD (Torii et al. 2015): dense RootSIFT at 4 scales, VLAD 128 words, PCA-whitening to 4096; "
      "needs vocabulary=FILE from `vprbench train-vocabulary`",
      [](const TechniqueSpec&, SpecParams& params) -> std::unique_ptr<Technique> {
        const std::string vocabulary =
            params.get_string("vocabulary", "", "vocabulary + PCA-whitening file (vprbench train-vocabulary)");
        const std::string sizes = params.get_string(
            "sizes", "trained", "SIFT bin sizes in px, '/'-separated, e.g. 4/6/8/10 (trained = as in the file)");
        const std::string step =
            params.get_string("step", "trained", "dense grid step in px, e.g. 2 (trained = as in the file)");
        const double shrink = params.get_double(
            "shrink", 1.0, "whitening shrinkage: each variance += shrink x their mean before whitening (0 = plain)");
        params.reject_unknown();
        if (vocabulary.empty())
          throw Error(
              "densevlad: needs a vocabulary file, as densevlad:vocabulary=FILE; make one with `vprbench "
              "train-vocabulary --dataset DIR --out FILE`");
        if (!(shrink >= 0)) throw Error("densevlad: parameter 'shrink' must be >= 0");
        DenseVladModel loaded = read_vocabulary(vocabulary);
        shrink_whitening(loaded.whitening, shrink);
        auto model = std::make_shared<const DenseVladModel>(std::move(loaded));
        DenseSiftOptions sift = model->sift;
        if (sizes != "trained") sift.bin_sizes = parse_bin_sizes(sizes, "densevlad: parameter 'sizes'");
        if (step != "trained") {
          try {
            std::size_t used = 0;
            sift.step = std::stoi(step, &used);
            if (used != step.size()) throw std::invalid_argument(step);
          } catch (const std::exception&) {
            throw Error("densevlad: parameter 'step' must be an integer or 'trained', got '" + step + "'");
          }
        }
        sift.check("densevlad");
        if (sift.bin_sizes != model->sift.bin_sizes || sift.step != model->sift.step)
          std::fprintf(stderr,
                       "densevlad: note: extracting with sizes %s step %d; %s was trained with sizes %s step %d\n",
                       format_bin_sizes(sift.bin_sizes).c_str(), sift.step, vocabulary.c_str(),
                       format_bin_sizes(model->sift.bin_sizes).c_str(), model->sift.step);
        // The spec records the values actually used, not "trained".
        std::ostringstream shrink_text;
        shrink_text << shrink;
        const std::string spec = "densevlad:vocabulary=" + vocabulary + ",sizes=" + format_bin_sizes(sift.bin_sizes) +
                                 ",step=" + std::to_string(sift.step) + ",shrink=" + shrink_text.str();
        return std::make_unique<DenseVladTechnique>(std::move(model), std::move(sift), spec);
      }};
}

}  // namespace vprbench
