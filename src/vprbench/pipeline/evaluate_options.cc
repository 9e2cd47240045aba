#include "vprbench/pipeline/evaluate_options.h"

#include "vprbench/core/error.h"
#include "vprbench/core/protocol.h"

namespace vprbench {

void EvaluateOptions::check() const {
  if (datasets.empty()) throw Error("eval: give at least one --dataset");
  if (techniques.empty()) throw Error("eval: give at least one --technique");
  if (!technique_names.empty() && technique_names.size() != techniques.size())
    throw Error("eval: " + std::to_string(technique_names.size()) + " technique names for " +
                std::to_string(techniques.size()) + " techniques");
  for (const auto& name : technique_names)
    if (name.empty()) throw Error("eval: an empty technique name");
  for (int n : metrics.recall_at)
    if (n < 1) throw Error("eval: --recall-at values must be positive integers, got " + std::to_string(n));
  RunOptions::check("eval");
  // One protocol per run: the metrics' copy is set from the run's, so one set apart would be silently ignored.
  if (metrics.protocol != Protocol::kStandard && metrics.protocol != protocol)
    throw Error(std::string("eval: the metrics' protocol is ") + protocol_name(metrics.protocol) +
                " but the run's is " + protocol_name(protocol) +
                " (set EvaluateOptions::protocol, which the metrics follow)");
  statistics.check();
  if (!search.exact() && save_scores)
    throw Error("eval: --search " + search.text() + " returns the top K only; --save-scores needs --search exact");
  if (!search.exact() && statistics.enabled())
    throw Error("eval: --search " + search.text() +
                ": give --bootstrap 0 (the bootstrap resamples mAP, which needs every ground-truth rank; a Faiss "
                "search knows those within the top K only)");
}

}  // namespace vprbench
