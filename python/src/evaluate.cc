// evaluate (a score matrix) and evaluate_descriptors (query and ref descriptors).
#include <cmath>

#include <pybind11/stl.h>

#include "bindings.h"
#include "convert.h"
#include "vprbench/core/error.h"
#include "vprbench/pipeline/array_evaluation.h"

namespace vprbench::python {

namespace {

std::string position_text(std::size_t q, std::size_t r) {
  return "[" + std::to_string(q) + ", " + std::to_string(r) + "]";
}

py::dict evaluate_scores(py::object scores, py::object ground_truth, const std::string& protocol, py::object recall_at,
                         bool allow_non_finite, int threads) {
  const FloatMatrixView view = float_matrix_view(scores, "scores");
  if (view.rows == 0 || view.cols == 0)
    throw Error("scores: the matrix is empty (" + std::to_string(view.rows) + " x " + std::to_string(view.cols) + ")");
  const GroundTruth gt = ground_truth_from(ground_truth, view.rows, view.cols);
  const MetricsOptions options = metrics_options_from(protocol, recall_at);
  pipeline::ArrayEvaluation result;
  {
    py::gil_scoped_release release;  // the array stays alive in `view`; only its memory is read
    const pipeline::ScoreRowSource source = [&](std::size_t first, ScoreMatrix& block) {
      view.copy_rows(first, block);
      if (allow_non_finite) return;
      for (std::size_t i = 0; i < block.rows; ++i)
        for (std::size_t r = 0; r < block.cols; ++r)
          if (!std::isfinite(block.at(i, r)))
            throw Error("scores" + position_text(first + i, r) + " is " +
                        (std::isnan(block.at(i, r)) ? "NaN" : "infinite") +
                        "; pass allow_non_finite=True to rank such scores last and count them, as the CLI does");
    };
    result = pipeline::evaluate_score_rows(view.rows, view.cols, source, gt, options, {}, threads);
  }
  return metrics_to_dict(result.metrics);
}

py::dict evaluate_descriptor_arrays(py::object query, py::object ref, py::object ground_truth,
                                    const std::string& similarity, const std::string& search,
                                    const std::string& protocol, py::object recall_at, int threads) {
  const auto sim = pipeline::descriptor_similarity_from(similarity, "similarity");
  const auto how = pipeline::descriptor_search_from(search, "search");
  const FloatMatrixView q = float_matrix_view(query, "query");
  const FloatMatrixView r = float_matrix_view(ref, "ref");
  if (q.rows == 0 || r.rows == 0)
    throw Error("query, ref: need at least one descriptor each (got " + std::to_string(q.rows) + " and " +
                std::to_string(r.rows) + ")");
  const GroundTruth gt = ground_truth_from(ground_truth, q.rows, r.rows);
  const MetricsOptions options = metrics_options_from(protocol, recall_at);
  pipeline::ArrayEvaluation result;
  {
    py::gil_scoped_release release;
    result = pipeline::evaluate_descriptor_rows(descriptor_rows(q), "query", descriptor_rows(r), "ref", gt, sim, how,
                                                options, threads);
  }
  return metrics_to_dict(result.metrics);
}

}  // namespace

void bind_evaluate(py::module_& m) {
  m.def("evaluate", &evaluate_scores, py::arg("scores"), py::arg("ground_truth"), py::arg("protocol") = "standard",
        py::arg("recall_at") = py::make_tuple(1, 5, 10, 20), py::arg("allow_non_finite") = false,
        py::arg("threads") = 0,
        R"doc(Every metric of a (Q, R) similarity matrix (higher = more similar), as results.json holds them.

scores: float16/float32/float64, C or Fortran order or any strides, a memory-mapped .npy: read in place, a block
of rows at a time (never copied whole). ground_truth: a GroundTruth, a (Q, R) boolean matrix, or a list of Q
index arrays. protocol: "standard" or "vprbench" (VPR-Bench's own definitions). recall_at: the N of RecallRate@N
(None: the protocol's default). NaN or infinite scores raise vprbench.Error unless allow_non_finite=True (then they
rank last and are counted, as in the CLI). threads: 0 = all cores.

Returns a dict with the keys of results.json's "metrics" (auc_pr, auc_roc, accuracy, ..., recall_at_n as
{N: value}); a metric that is undefined for the data is None, with its reason under "undefined".)doc");

  m.def("evaluate_descriptors", &evaluate_descriptor_arrays, py::arg("query"), py::arg("ref"), py::arg("ground_truth"),
        py::arg("similarity") = "cosine", py::arg("search") = "exact", py::arg("protocol") = "standard",
        py::arg("recall_at") = py::make_tuple(1, 5, 10, 20), py::arg("threads") = 0,
        R"doc(Every metric of query (Q, D) and ref (R, D) descriptors, as evaluate() gives for their scores.

similarity: "cosine" (rows normalised in float64; a zero row scores NaN) or "dot". search: "exact" (float64 GEMM
one block of queries at a time, ranked at once: no (Q, R) matrix is kept) or "faiss:FACTORY[;KEY=VALUE]...", as
eval's --search takes it (e.g. "faiss:IVF1024,Flat;nprobe=16"): an index trained on the refs, top K only, so "map"
is None and a ground-truth ref outside the top K has rank K (docs/search.md).)doc");
}

}  // namespace vprbench::python
