// run: `vprbench eval` from Python, with built-in spec strings, Technique objects and Python techniques mixed.
#include <filesystem>
#include <map>
#include <memory>
#include <optional>

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "bindings.h"
#include "convert.h"
#include "python_technique.h"
#include "vprbench/core/error.h"
#include "vprbench/pipeline/evaluate.h"
#include "vprbench/technique/registry.h"

namespace vprbench::python {

namespace {

std::string run_command_line(py::handle datasets, py::handle techniques, const std::filesystem::path& out) {
  return "python: vprbench.run(datasets=" + std::string(py::repr(datasets)) +
         ", techniques=" + std::string(py::repr(techniques)) + ", out=" + std::string(py::repr(py::str(out.string()))) +
         ")";
}

std::string run_stringify(py::handle item) {
  if (py::isinstance<py::str>(item)) return item.cast<std::string>();
  if (py::hasattr(item, "__fspath__")) return py::str(item.attr("__fspath__")()).cast<std::string>();
  throw Error("datasets: expected paths, got " + std::string(py::repr(item)));
}

std::string run_evaluate(py::object datasets, py::object techniques, const std::filesystem::path& out,
                         const std::string& protocol, py::object recall_at, bool resume, bool append, bool report,
                         int threads, bool progress, bool save_scores, std::size_t top_k, std::size_t bootstrap,
                         std::optional<std::string> format, std::optional<std::filesystem::path> cache) {
  EvaluateOptions options;
  if (py::isinstance<py::str>(datasets) || py::hasattr(datasets, "__fspath__")) datasets = py::make_tuple(datasets);
  for (const auto item : datasets) options.datasets.emplace_back(run_stringify(item));
  if (!py::isinstance<py::sequence>(techniques) || py::isinstance<py::str>(techniques))
    techniques = py::make_tuple(techniques);

  // Python objects become PythonTechniques now, with the GIL held; the factory hands each to prepare() by its
  // placeholder spec, for this run only.
  const py::object builtin_type = py::module_::import("vprbench._vprbench").attr("Technique");
  auto python_techniques = std::make_shared<std::map<std::string, std::unique_ptr<Technique>>>();
  for (const auto item : techniques) {
    if (py::isinstance<py::str>(item)) {
      options.techniques.push_back(item.cast<std::string>());
    } else if (py::isinstance(item, builtin_type)) {
      options.techniques.push_back(item.attr("spec").cast<std::string>());  // a vprbench.Technique
    } else {
      auto technique = std::make_unique<PythonTechnique>(py::reinterpret_borrow<py::object>(item));
      std::string key = technique->spec();
      for (int i = 2; python_techniques->count(key); ++i) key = technique->spec() + "#" + std::to_string(i);
      options.techniques.push_back(key);
      (*python_techniques)[key] = std::move(technique);
    }
  }
  options.technique_factory = [python_techniques](const std::string& spec) -> std::unique_ptr<Technique> {
    const auto found = python_techniques->find(spec);
    if (found == python_techniques->end()) return create_technique(spec);
    if (!found->second) throw Error("technique '" + spec + "' is given twice");
    return std::move(found->second);
  };
  options.metrics = metrics_options_from(protocol, recall_at);
  options.protocol = options.metrics.protocol;
  options.mode = output_mode_of(resume, append);
  options.write_report = report;
  options.out = out;
  options.threads = threads;
  options.show_progress = progress;
  options.save_scores = save_scores;
  options.top_k = top_k;
  options.statistics.replicates = bootstrap;
  options.dataset_options.format = format.value_or("");
  options.cache_dir = cache.value_or(std::filesystem::path());
  options.command_line = run_command_line(datasets, techniques, out);
  options.exit_on_interrupt = false;
  EvaluateSummary summary;
  {
    py::gil_scoped_release release;
    summary = evaluate(options);
    options.technique_factory = nullptr;
  }
  {
    // The PythonTechniques left unused (an error before prepare took them) give their objects back with the GIL.
    python_techniques->clear();
  }
  return summary.results_json.string();
}

}  // namespace

void bind_run(py::module_& m) {
  m.def("run", &run_evaluate, py::arg("datasets"), py::arg("techniques"), py::arg("out"),
        py::arg("protocol") = "standard", py::arg("recall_at") = py::none(), py::arg("resume") = false,
        py::arg("append") = false, py::arg("report") = true, py::arg("threads") = 0, py::arg("progress") = true,
        py::arg("save_scores") = false, py::arg("top_k") = 0, py::arg("bootstrap") = 1000,
        py::arg("format") = py::none(), py::arg("cache") = py::none(),
        R"doc(`vprbench eval` from Python: every technique on every dataset, written to `out` (results.json,
summary.csv, per_query/, report.html) exactly as the CLI writes it. Returns the path of results.json.

techniques: built-in spec strings ("hog", "cohog:et=0.4"), vprbench.Technique objects, and Python techniques: any
object with encode(image) -> array (image: (H, W, 3) uint8 RGB), and optionally match(query, refs) -> (R,) scores,
name, params (a dict), and encode_batch(images) -> (N, D) array with batch_size (default 16): then it is given lists
of up to batch_size images instead of encode. A Python technique is timed like a built-in (t_e per query image, a
batch's time divided by its size; t_m per pair) and encodes on one thread (the GIL). resume=True finishes an interrupted run; append=True adds pairs. Ctrl-C records
the finished runs (complete: false) and raises KeyboardInterrupt once the technique in progress returns (a Python
technique stops at its next call). bootstrap: replicates of the statistics (0: none). cache: a descriptor cache
folder, `vprbench eval --cache` (descriptors reused from it and added to it).)doc");
}

}  // namespace vprbench::python
