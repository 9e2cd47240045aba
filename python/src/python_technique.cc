#include "python_technique.h"

#include <algorithm>
#include <cmath>

#include <pybind11/numpy.h>

#include "convert.h"
#include "vprbench/core/error.h"
#include "vprbench/pipeline/interrupt_watch.h"

namespace vprbench::python {

namespace {

// The first line of a Python exception (pybind11 appends the traceback), so the message stays one line.
std::string first_line(const char* what) {
  std::string text(what);
  return text.substr(0, text.find('\n'));
}

// A torch tensor (or anything with .detach/.cpu/.numpy) as a numpy array; other objects as they are.
py::object numpy_of(py::object value) {
  if (py::hasattr(value, "detach")) value = value.attr("detach")();
  if (py::hasattr(value, "cpu")) value = value.attr("cpu")();
  if (py::hasattr(value, "numpy") && !py::isinstance<py::array>(value)) value = value.attr("numpy")();
  return value;
}

// Runs `call` with the GIL held, turning a Python exception into the engine's: KeyboardInterrupt (Ctrl-C seen by
// Python inside the call) stops the run; any other is vprbench::Error naming the technique and the method.
template <class Fn>
auto call_python(const std::string& what, Fn&& call) {
  py::gil_scoped_acquire gil;
  if (pipeline::interrupt_pending()) throw pipeline::RunInterrupted(what + ": interrupted (SIGINT)");
  try {
    return call();
  } catch (py::error_already_set& e) {
    if (e.matches(PyExc_KeyboardInterrupt)) throw pipeline::RunInterrupted(what + ": interrupted (KeyboardInterrupt)");
    throw Error(what + " raised " + first_line(e.what()));
  }
}

// The dot product of two descriptors of the same size (float32 or float64 each, continuous: array_to_mat makes
// them so), in float64.
template <class A, class B>
double python_dot_as(const cv::Mat& a, const cv::Mat& b) {
  const A* x = a.ptr<A>();
  const B* y = b.ptr<B>();
  double sum = 0;
  for (std::size_t i = 0, n = a.total(); i < n; ++i) sum += static_cast<double>(x[i]) * static_cast<double>(y[i]);
  return sum;
}

double python_dot(const cv::Mat& a, const cv::Mat& b) {
  const bool a64 = a.depth() == CV_64F, b64 = b.depth() == CV_64F;
  if (a64 && b64) return python_dot_as<double, double>(a, b);
  if (a64) return python_dot_as<double, float>(a, b);
  if (b64) return python_dot_as<float, double>(a, b);
  return python_dot_as<float, float>(a, b);
}

// The first value of `mat` (float32 or float64) that is NaN or infinite, as "NaN at [r, c]"; "" when all are finite.
std::string python_first_non_finite(const cv::Mat& mat) {
  for (int r = 0; r < mat.rows; ++r)
    for (int c = 0; c < mat.cols; ++c) {
      const double v = mat.depth() == CV_64F ? mat.at<double>(r, c) : static_cast<double>(mat.at<float>(r, c));
      if (!std::isfinite(v))
        return std::string(std::isnan(v) ? "NaN" : "an infinite value")
            .append(" at [")
            .append(std::to_string(r))
            .append(", ")
            .append(std::to_string(c))
            .append("]");
    }
  return "";
}

py::array descriptor_array(const Descriptor& d) {
  py::array a = mat_to_array(d.values);
  if (d.values.rows == 1) a = a.attr("reshape")(-1).cast<py::array>();
  return a;
}

}  // namespace

PythonTechnique::PythonTechnique(py::object object) : object_(std::move(object)) {
  if (!py::hasattr(object_, "encode") || !PyCallable_Check(object_.attr("encode").ptr()))
    throw Error("technique " + std::string(py::repr(object_)) +
                ": a Python technique needs a method encode(image) -> numpy array");
  name_ = py::hasattr(object_, "name") && py::isinstance<py::str>(object_.attr("name"))
              ? object_.attr("name").cast<std::string>()
              : py::type::of(object_).attr("__name__").cast<std::string>();
  if (name_.empty()) throw Error("technique " + std::string(py::repr(object_)) + ": its name is empty");
  if (py::hasattr(object_, "params") && !object_.attr("params").is_none()) {
    const py::object params = object_.attr("params");
    if (!py::isinstance<py::dict>(params)) throw Error("technique '" + name_ + "': params must be a dict");
    for (const auto& [key, value] : params.cast<py::dict>())
      params_.emplace_back(py::str(key).cast<std::string>(), py::str(value).cast<std::string>());
    std::sort(params_.begin(), params_.end());
  }
  has_match_ = py::hasattr(object_, "match") && PyCallable_Check(object_.attr("match").ptr());
  has_encode_batch_ = py::hasattr(object_, "encode_batch") && PyCallable_Check(object_.attr("encode_batch").ptr());
  if (has_encode_batch_ && py::hasattr(object_, "batch_size") && !object_.attr("batch_size").is_none()) {
    const py::object size = object_.attr("batch_size");
    if (!py::isinstance<py::int_>(size) || py::isinstance<py::bool_>(size) || size.cast<long long>() < 1)
      throw Error("technique '" + name_ + "': batch_size must be a positive int, got " + std::string(py::repr(size)));
    batch_size_ = size.cast<std::size_t>();
  }
}

PythonTechnique::~PythonTechnique() {
  if (!Py_IsInitialized()) {
    (void)object_.release();  // the interpreter is gone: nothing to give back
    (void)stacked_refs_.release();
    return;
  }
  py::gil_scoped_acquire gil;
  object_ = py::object();
  stacked_refs_ = py::object();
}

std::string PythonTechnique::spec() const {
  std::string spec = "python:" + name_;
  for (std::size_t i = 0; i < params_.size(); ++i)
    spec.append(i ? "," : ":").append(params_[i].first).append("=").append(params_[i].second);
  return spec;
}

Descriptor PythonTechnique::encode(const cv::Mat& bgr) const {
  return call_python(name_ + ".encode", [&] {
    Descriptor d;
    d.values = array_to_mat(numpy_of(object_.attr("encode")(rgb_array_of(bgr))), name_ + ".encode's result");
    if (const std::string bad = python_first_non_finite(d.values); !bad.empty())
      throw Error(name_ + ".encode's result has " + bad);
    return d;
  });
}

std::size_t PythonTechnique::encode_batch_size() const { return has_encode_batch_ ? batch_size_ : 1; }

std::vector<Descriptor> PythonTechnique::encode_batch(const std::vector<cv::Mat>& bgr) const {
  return call_python(name_ + ".encode_batch", [&] {
    py::list images;
    for (const cv::Mat& image : bgr) images.append(rgb_array_of(image));
    const py::object result = numpy_of(object_.attr("encode_batch")(images));
    const std::string what = name_ + ".encode_batch's result";
    const py::array array = py::module_::import("numpy").attr("asarray")(result).cast<py::array>();
    const std::string shape = py::str(array.attr("shape")).cast<std::string>();
    const std::string expected = " for " + std::to_string(bgr.size()) + " images: expected (" +
                                 std::to_string(bgr.size()) + ", D), one row per image";
    if (array.ndim() != 2) throw Error(what + " has shape " + shape + expected);
    if (static_cast<std::size_t>(array.shape(0)) != bgr.size()) throw Error(what + " has shape " + shape + expected);
    const cv::Mat values = array_to_mat(array, what);
    if (const std::string bad = python_first_non_finite(values); !bad.empty()) throw Error(what + " has " + bad);
    std::vector<Descriptor> out(bgr.size());
    for (std::size_t i = 0; i < out.size(); ++i) out[i].values = values.row(static_cast<int>(i)).clone();
    return out;
  });
}

void PythonTechnique::match_one(const Descriptor& query, const std::vector<Descriptor>& refs, double* out_row,
                                Protocol) const {
  if (has_match_) {
    // The lock before the GIL, never after: Python may drop the GIL inside a call (numpy does), so a thread
    // holding the GIL while waiting for this lock would deadlock with the one holding the lock.
    std::lock_guard lock(refs_mutex_);
    call_python(name_ + ".match", [&] {
      std::vector<const void*> from(refs.size());
      for (std::size_t r = 0; r < refs.size(); ++r) from[r] = refs[r].values.data;
      if (from != stacked_from_ || !stacked_refs_) {
        py::list rows;
        for (const auto& ref : refs) rows.append(descriptor_array(ref).attr("reshape")(-1));
        stacked_refs_ = py::module_::import("numpy").attr("stack")(rows);
        stacked_from_ = std::move(from);
      }
      const py::object scores = numpy_of(object_.attr("match")(descriptor_array(query), stacked_refs_));
      const auto row = py::module_::import("numpy")
                           .attr("ravel")(py::module_::import("numpy").attr("asarray")(scores, "float64"))
                           .cast<py::array_t<double>>();
      if (static_cast<std::size_t>(row.size()) != refs.size())
        throw Error(name_ + ".match returned " + std::to_string(row.size()) + " scores for " +
                    std::to_string(refs.size()) + " refs");
      std::copy(row.data(), row.data() + row.size(), out_row);
      return 0;
    });
    return;
  }
  // Cosine of the flattened descriptors, in float64; a zero descriptor has no cosine (NaN, reported).
  const std::size_t n = query.values.total();
  const double qn = std::sqrt(python_dot(query.values, query.values));
  for (std::size_t r = 0; r < refs.size(); ++r) {
    const cv::Mat& v = refs[r].values;
    if (v.total() != n)
      throw Error(name_ + ": descriptors differ in size (" + std::to_string(n) + " and " + std::to_string(v.total()) +
                  " values)");
    const double vn = std::sqrt(python_dot(v, v));
    out_row[r] = qn > 0 && vn > 0 ? python_dot(query.values, v) / (qn * vn) : std::nan("");
  }
}

void PythonTechnique::match_all(const std::vector<Descriptor>& queries, const std::vector<Descriptor>& refs,
                                ScoreMatrix& out, int threads, Protocol protocol, Progress* progress) const {
  if (!has_match_) {
    ImageTechnique::match_all(queries, refs, out, match_threads_ ? match_threads_ : threads, protocol, progress);
    return;
  }
  for (std::size_t q = 0; q < queries.size(); ++q) {  // Python's match: one thread (the GIL)
    match_one(queries[q], refs, out.row(q), protocol);
    if (progress) progress->advance();
  }
}

TechniqueOutput PythonTechnique::evaluate(const Dataset& dataset, const RunContext& context) {
  match_threads_ = context.threads;
  {
    // A map stacked for an earlier dataset is let go; the scorer returned below restacks on its first match.
    std::lock_guard lock(refs_mutex_);
    py::gil_scoped_acquire gil;
    stacked_refs_ = py::object();
    stacked_from_.clear();
  }
  RunContext one_thread = context;
  one_thread.threads = 1;
  TechniqueOutput output = ImageTechnique::evaluate(dataset, one_thread);
  output.notes.push_back("Python technique " + spec() + ": encoded on one thread (the GIL); matched by " +
                         (has_match_ ? "its own match()" : "cosine similarity in C++"));
  return output;
}

}  // namespace vprbench::python
