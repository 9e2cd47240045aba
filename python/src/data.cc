// GroundTruth, Dataset, load_dataset, load_ground_truth.
#include <optional>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "bindings.h"
#include "convert.h"
#include "vprbench/core/error.h"
#include "vprbench/dataset/dataset.h"
#include "vprbench/dataset/ground_truth.h"

namespace vprbench::python {

namespace {

py::list index_arrays_of(const std::vector<std::vector<int>>& rows) {
  py::list out;
  for (const auto& row : rows) {
    py::array_t<std::int64_t> a(static_cast<py::ssize_t>(row.size()));
    auto* p = a.mutable_data();
    for (std::size_t i = 0; i < row.size(); ++i) p[i] = row[i];
    out.append(a);
  }
  return out;
}

py::array bool_matrix_of(const GroundTruth& gt, std::size_t num_refs) {
  py::array_t<bool> a({static_cast<py::ssize_t>(gt.num_queries()), static_cast<py::ssize_t>(num_refs)});
  bool* p = a.mutable_data();
  std::fill(p, p + gt.num_queries() * num_refs, false);
  for (std::size_t q = 0; q < gt.num_queries(); ++q)
    for (const int r : gt.refs[q]) {
      if (r < 0 || static_cast<std::size_t>(r) >= num_refs)
        throw Error("GroundTruth.to_matrix: query " + std::to_string(q) + " lists ref " + std::to_string(r) +
                    ", outside 0.." + std::to_string(num_refs - 1));
      p[q * num_refs + static_cast<std::size_t>(r)] = true;
    }
  return a;
}

std::vector<std::vector<int>> rows_from(py::handle rows, std::size_t num_refs_or_zero) {
  // Without a map size, any non-negative index is accepted (range checks happen when it is used).
  const std::size_t bound = num_refs_or_zero ? num_refs_or_zero : static_cast<std::size_t>(INT32_MAX);
  const auto seq = py::reinterpret_borrow<py::sequence>(rows);
  return ground_truth_from(rows, seq.size(), bound).refs;
}

}  // namespace

void bind_data(py::module_& m) {
  py::class_<GroundTruth>(m, "GroundTruth", R"doc(
Per query, the reference indices that show the same place (an empty list: a true negative, a new place).

GroundTruth(refs, num_refs=None, soft_refs=None): refs is a list of Q index arrays ([-1] alone also means a
true negative, as in VPR-Bench's files); with num_refs every index is checked to lie in 0..num_refs-1.)doc")
      .def(py::init([](py::object refs, std::optional<std::size_t> num_refs, py::object soft_refs) {
             if (!py::isinstance<py::sequence>(refs) || py::isinstance<py::str>(refs))
               throw Error("GroundTruth: refs must be a list of index arrays");
             GroundTruth gt;
             gt.refs = rows_from(refs, num_refs.value_or(0));
             if (!soft_refs.is_none()) {
               if (!py::isinstance<py::sequence>(soft_refs) || py::len(soft_refs) != gt.refs.size())
                 throw Error("GroundTruth: soft_refs must be a list of " + std::to_string(gt.refs.size()) +
                             " index arrays, one per query");
               gt.soft_refs = rows_from(soft_refs, num_refs.value_or(0));
             }
             return gt;
           }),
           py::arg("refs"), py::arg("num_refs") = py::none(), py::arg("soft_refs") = py::none())
      .def_property_readonly(
          "refs", [](const GroundTruth& gt) { return index_arrays_of(gt.refs); },
          "The positives of each query: a list of Q int64 arrays, sorted.")
      .def_property_readonly(
          "soft_refs", [](const GroundTruth& gt) { return index_arrays_of(gt.soft_refs); },
          "Soft ground truth (neither right nor wrong): a list of Q int64 arrays, or [] when there is none.")
      .def_property_readonly("num_queries", &GroundTruth::num_queries)
      .def_property_readonly("num_true_negatives", &GroundTruth::num_true_negatives,
                             "Queries without a positive (new places).")
      .def("__len__", &GroundTruth::num_queries)
      .def(
          "__getitem__",
          [](const GroundTruth& gt, long q) -> py::object {
            const long n = static_cast<long>(gt.num_queries());
            if (q < 0) q += n;
            if (q < 0 || q >= n) throw py::index_error("GroundTruth index out of range");
            const py::list one = index_arrays_of({gt.refs[static_cast<std::size_t>(q)]});
            return one[0];
          },
          "The positives of query q as an int64 array.")
      .def("to_matrix", &bool_matrix_of, py::arg("num_refs"), "The (Q, num_refs) boolean matrix of positives.")
      .def("__repr__", [](const GroundTruth& gt) {
        return "<vprbench.GroundTruth: " + std::to_string(gt.num_queries()) + " queries, " +
               std::to_string(gt.num_true_negatives()) + " without a positive>";
      });

  py::class_<Dataset>(m, "Dataset", "A dataset folder as read by one of the layouts of `vprbench formats`.")
      .def_readonly("name", &Dataset::name)
      .def_property_readonly("root", [](const Dataset& d) { return d.root.string(); })
      .def_readonly("layout", &Dataset::layout, "The layout that read it (vprbench-template, gmberton, ...).")
      .def_property_readonly(
          "query_images",
          [](const Dataset& d) {
            std::vector<std::string> out;
            for (const auto& p : d.query_images) out.push_back(p.string());
            return out;
          },
          "Query image paths, in query order.")
      .def_property_readonly(
          "ref_images",
          [](const Dataset& d) {
            std::vector<std::string> out;
            for (const auto& p : d.ref_images) out.push_back(p.string());
            return out;
          },
          "Reference image paths, in reference order.")
      .def_readonly("num_queries", &Dataset::num_queries)
      .def_readonly("num_refs", &Dataset::num_refs, "0 when the folder has no ref images and no size was given.")
      .def_readonly("ground_truth", &Dataset::ground_truth)
      .def_property_readonly(
          "ground_truth_file", [](const Dataset& d) { return d.ground_truth_report.file.string(); },
          "The ground-truth file read ('' when the layout built the ground truth).")
      .def_property_readonly("has_images", &Dataset::has_images)
      .def("__repr__", [](const Dataset& d) {
        return "<vprbench.Dataset '" + d.name + "' (" + d.layout + "): " + std::to_string(d.num_queries) +
               " queries, " + std::to_string(d.num_refs) + " refs>";
      });

  m.def(
      "load_dataset",
      [](const std::filesystem::path& path, std::optional<std::string> format, std::optional<double> positive_radius,
         std::optional<double> soft_radius, std::optional<std::size_t> soft_tolerance,
         std::optional<std::size_t> frame_tolerance, std::optional<double> heading_threshold,
         std::optional<std::string> msls_subset, std::optional<std::size_t> num_refs) {
        DatasetLoadOptions options;
        options.format = format.value_or("");
        options.positive_radius_m = positive_radius;
        options.soft_radius_m = soft_radius;
        options.soft_tolerance_frames = soft_tolerance;
        options.frame_tolerance = frame_tolerance;
        options.heading_threshold_deg = heading_threshold;
        options.msls_subset = msls_subset.value_or("");
        options.num_refs_hint = num_refs.value_or(0);
        py::gil_scoped_release release;
        return load_dataset(path, options);
      },
      py::arg("path"), py::arg("format") = py::none(), py::arg("positive_radius") = py::none(),
      py::arg("soft_radius") = py::none(), py::arg("soft_tolerance") = py::none(),
      py::arg("frame_tolerance") = py::none(), py::arg("heading_threshold") = py::none(),
      py::arg("msls_subset") = py::none(), py::arg("num_refs") = py::none(),
      R"doc(Loads a dataset folder through the layouts of `vprbench formats` (detected, or `format`), like
`vprbench eval` does with the same flags (--format, --positive-radius, --soft-radius, --soft-tolerance,
--frame-tolerance, --heading-threshold, --msls-subset). Raises vprbench.Error naming the file and the problem.)doc");

  m.def(
      "load_ground_truth",
      [](const std::filesystem::path& path, std::optional<std::size_t> num_refs) {
        py::gil_scoped_release release;
        return load_ground_truth_file(path, num_refs.value_or(0));
      },
      py::arg("path"), py::arg("num_refs") = py::none(),
      R"doc(Reads a ground-truth file in any format of `vprbench formats` (VPR-Bench's pickled .npy through the
restricted unpickler, which refuses any global outside numpy's arrays and runs nothing; plain integer .npy;
ground_truth.csv). With num_refs, indices outside 0..num_refs-1 are dropped (as the CLI does).)doc");
}

}  // namespace vprbench::python
