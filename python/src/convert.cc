#include "convert.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>

#include "vprbench/core/error.h"
#include "vprbench/core/protocol.h"
#include "vprbench/results/metric_table.h"
#include "vprbench/results/results_json.h"

namespace vprbench::python {

namespace {

double half_to_double(std::uint16_t h) {
  const int sign = (h >> 15) & 1, exponent = (h >> 10) & 0x1f, mantissa = h & 0x3ff;
  double value;
  if (exponent == 0)
    value = std::ldexp(static_cast<double>(mantissa), -24);  // subnormal or zero
  else if (exponent == 31)
    value = mantissa ? std::nan("") : INFINITY;
  else
    value = std::ldexp(static_cast<double>(mantissa | 0x400), exponent - 25);
  return sign ? -value : value;
}

std::string shape_text(const py::array& a) {
  std::string text = "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i) text.append(i ? ", " : "").append(std::to_string(a.shape(i)));
  return text + (a.ndim() == 1 ? ",)" : ")");
}

std::string dtype_text(const py::array& a) { return py::str(a.dtype()).cast<std::string>(); }

py::array as_array(py::handle object, const std::string& name) {
  if (py::isinstance<py::array>(object)) return py::reinterpret_borrow<py::array>(object);
  try {
    return py::module_::import("numpy").attr("asarray")(object).cast<py::array>();
  } catch (const py::error_already_set& e) {
    throw Error(name + ": not an array (" + std::string(py::str(py::type::of(object).attr("__name__"))) + ")");
  }
}

py::object json_to_py(const nlohmann::json& j) {
  if (j.is_null()) return py::none();
  if (j.is_number()) return py::float_(j.get<double>());
  if (j.is_string()) return py::str(j.get<std::string>());
  if (j.is_boolean()) return py::bool_(j.get<bool>());
  if (j.is_array()) {
    py::list list;
    for (const auto& item : j) list.append(json_to_py(item));
    return list;
  }
  py::dict dict;
  for (const auto& [key, value] : j.items()) dict[py::str(key)] = json_to_py(value);
  return dict;
}

}  // namespace

double FloatMatrixView::at(std::size_t r, std::size_t c) const {
  const char* p = data + static_cast<std::ptrdiff_t>(r) * row_stride + static_cast<std::ptrdiff_t>(c) * col_stride;
  if (item_size == 8) {
    double v;
    std::memcpy(&v, p, 8);
    return v;
  }
  if (item_size == 4) {
    float v;
    std::memcpy(&v, p, 4);
    return v;
  }
  std::uint16_t h;
  std::memcpy(&h, p, 2);
  return half_to_double(h);
}

void FloatMatrixView::copy_rows(std::size_t first, ScoreMatrix& block) const {
  const bool row_major = row_stride >= col_stride;
  if (item_size == 8 && col_stride == 8) {
    for (std::size_t i = 0; i < block.rows; ++i)
      std::memcpy(block.row(i), data + static_cast<std::ptrdiff_t>(first + i) * row_stride, cols * 8);
    return;
  }
  if (item_size == 4 && col_stride == 4) {
    for (std::size_t i = 0; i < block.rows; ++i) {
      const auto* src = reinterpret_cast<const float*>(data + static_cast<std::ptrdiff_t>(first + i) * row_stride);
      double* dst = block.row(i);
      for (std::size_t c = 0; c < cols; ++c) dst[c] = src[c];
    }
    return;
  }
  // Fortran order (or any other strides): walk each column down the block, which is where memory is contiguous.
  if (!row_major) {
    for (std::size_t c = 0; c < cols; ++c)
      for (std::size_t i = 0; i < block.rows; ++i) block.at(i, c) = at(first + i, c);
    return;
  }
  for (std::size_t i = 0; i < block.rows; ++i)
    for (std::size_t c = 0; c < cols; ++c) block.at(i, c) = at(first + i, c);
}

FloatMatrixView float_matrix_view(py::handle object, const std::string& name) {
  FloatMatrixView view;
  view.name = name;
  view.array = as_array(object, name);
  const py::array& a = view.array;
  if (a.ndim() != 2)
    throw Error(name + ": expected a 2-d array, got shape " + shape_text(a) + " (" + std::to_string(a.ndim()) +
                " dimensions)");
  const py::dtype dtype = a.dtype();
  if (dtype.kind() != 'f' || (dtype.itemsize() != 2 && dtype.itemsize() != 4 && dtype.itemsize() != 8))
    throw Error(name + ": dtype " + dtype_text(a) + " is not float16, float32 or float64");
  const char order = dtype.attr("byteorder").cast<std::string>().front();
  const bool little = py::module_::import("sys").attr("byteorder").cast<std::string>() == "little";
  if ((order == '>' && little) || (order == '<' && !little))
    throw Error(name + ": dtype " + dtype_text(a) +
                " is not in this machine's byte order (convert it with "
                ".astype(its dtype's native form) first)");
  view.data = static_cast<const char*>(a.data());
  view.rows = static_cast<std::size_t>(a.shape(0));
  view.cols = static_cast<std::size_t>(a.shape(1));
  view.row_stride = a.strides(0);
  view.col_stride = a.strides(1);
  view.item_size = static_cast<int>(dtype.itemsize());
  return view;
}

pipeline::DescriptorRows descriptor_rows(const FloatMatrixView& view) {
  pipeline::DescriptorRows rows;
  rows.rows = view.rows;
  rows.dims = view.cols;
  ScoreMatrix all(view.rows, view.cols);
  view.copy_rows(0, all);
  rows.values = std::move(all.values);
  return rows;
}

GroundTruth ground_truth_from(py::handle object, std::size_t num_queries, std::size_t num_refs) {
  const std::string range = "0.." + std::to_string(num_refs - 1);
  GroundTruth gt;
  if (py::isinstance<GroundTruth>(object)) {
    gt = object.cast<GroundTruth>();
    if (gt.num_queries() != num_queries)
      throw Error("ground_truth: has " + std::to_string(gt.num_queries()) + " queries, the scores " +
                  std::to_string(num_queries));
    for (std::size_t q = 0; q < gt.num_queries(); ++q)
      for (const auto* list : {&gt.refs[q], gt.soft_refs.empty() ? nullptr : &gt.soft_refs[q]})
        if (list)
          for (const int r : *list)
            if (r < 0 || static_cast<std::size_t>(r) >= num_refs)
              throw Error("ground_truth: query " + std::to_string(q) + " lists ref " + std::to_string(r) +
                          ", outside " + range + " (the scores have " + std::to_string(num_refs) + " refs)");
    return gt;
  }
  if (py::isinstance<py::array>(object)) {
    const auto a = py::reinterpret_borrow<py::array>(object);
    if (a.dtype().kind() == 'b') {
      if (a.ndim() != 2 || static_cast<std::size_t>(a.shape(0)) != num_queries ||
          static_cast<std::size_t>(a.shape(1)) != num_refs)
        throw Error("ground_truth: a boolean matrix must have the scores' shape (" + std::to_string(num_queries) +
                    ", " + std::to_string(num_refs) + "), got " + shape_text(a));
      gt.refs.resize(num_queries);
      const char* base = static_cast<const char*>(a.data());
      for (std::size_t q = 0; q < num_queries; ++q)
        for (std::size_t r = 0; r < num_refs; ++r)
          if (base[static_cast<std::ptrdiff_t>(q) * a.strides(0) + static_cast<std::ptrdiff_t>(r) * a.strides(1)])
            gt.refs[q].push_back(static_cast<int>(r));
      return gt;
    }
  }
  if (py::isinstance<py::str>(object) || !py::isinstance<py::sequence>(object))
    throw Error("ground_truth: expected a GroundTruth, a (Q, R) boolean matrix or a list of Q index arrays, got " +
                std::string(py::str(py::type::of(object).attr("__name__"))));
  const auto rows = py::reinterpret_borrow<py::sequence>(object);
  if (rows.size() != num_queries)
    throw Error("ground_truth: has " + std::to_string(rows.size()) + " rows, the scores " +
                std::to_string(num_queries) + " queries");
  const py::module_ np = py::module_::import("numpy");
  gt.refs.resize(num_queries);
  for (std::size_t q = 0; q < num_queries; ++q) {
    const std::string where = "ground_truth[" + std::to_string(q) + "]";
    py::array row;
    try {
      row = np.attr("ravel")(np.attr("asarray")(rows[q])).cast<py::array>();
    } catch (const py::error_already_set&) {
      throw Error(where + ": not a list of ref indices");
    }
    if (row.size() == 0) continue;
    if (row.dtype().kind() != 'i' && row.dtype().kind() != 'u')
      throw Error(where + ": ref indices must be integers, got dtype " + dtype_text(row));
    const auto values = np.attr("asarray")(row, "int64").cast<py::array_t<std::int64_t>>();
    auto& refs = gt.refs[q];
    if (values.size() == 1 && values.at(0) == -1) continue;  // VPR-Bench's [-1]: a new place
    for (py::ssize_t i = 0; i < values.size(); ++i) {
      const std::int64_t r = values.at(i);
      if (r < 0 || static_cast<std::size_t>(r) >= num_refs)
        throw Error(where + ": ref index " + std::to_string(r) + " is outside " + range + " (the scores have " +
                    std::to_string(num_refs) + " refs)");
      refs.push_back(static_cast<int>(r));
    }
    std::sort(refs.begin(), refs.end());
    refs.erase(std::unique(refs.begin(), refs.end()), refs.end());
  }
  return gt;
}

MetricsOptions metrics_options_from(const std::string& protocol, py::handle recall_at) {
  MetricsOptions options;
  if (protocol == "standard")
    options.protocol = Protocol::kStandard;
  else if (protocol == "vprbench")
    options.protocol = Protocol::kVprBench;
  else
    throw Error("protocol: unknown protocol '" + protocol + "' (known: standard, vprbench)");
  if (!recall_at.is_none()) {
    if (py::isinstance<py::str>(recall_at) || !py::isinstance<py::sequence>(recall_at))
      throw Error("recall_at: expected a sequence of positive integers such as (1, 5, 10, 20)");
    for (const auto item : recall_at) {
      if (py::isinstance<py::bool_>(item) || (!py::isinstance<py::int_>(item) && !py::hasattr(item, "__index__")))
        throw Error("recall_at: " + std::string(py::repr(item)) + " is not an integer");
      const long n = py::int_(py::reinterpret_borrow<py::object>(item)).cast<long>();
      if (n < 1 || n > 1000000) throw Error("recall_at: " + std::to_string(n) + " is not a positive N");
      options.recall_at.push_back(static_cast<int>(n));
    }
    if (options.recall_at.empty()) throw Error("recall_at: empty (give at least one N, or None for the default)");
  }
  return options;
}

py::dict metrics_to_dict(const Metrics& metrics) {
  results::RunRecord record;
  record.metrics = metrics;
  const nlohmann::json j = results::run_to_json(record).at("metrics");
  py::dict out;
  for (const auto& [key, value] : j.items()) {
    if (key == results::recall_at_n_key()) {
      py::dict recall;
      for (const auto& entry : value) recall[py::int_(entry.at("n").get<int>())] = json_to_py(entry.at("value"));
      out[py::str(key)] = recall;
    } else {
      out[py::str(key)] = json_to_py(value);
    }
  }
  return out;
}

py::array mat_to_array(const cv::Mat& mat) {
  const cv::Mat m = mat.isContinuous() ? mat : mat.clone();
  std::vector<py::ssize_t> shape = {m.rows, m.cols};
  if (m.channels() > 1) shape.push_back(m.channels());
  switch (m.depth()) {
    case CV_8U:
      return py::array_t<std::uint8_t>(shape, m.ptr<std::uint8_t>());
    case CV_32F:
      return py::array_t<float>(shape, m.ptr<float>());
    case CV_64F:
      return py::array_t<double>(shape, m.ptr<double>());
    default: {
      cv::Mat d;
      m.convertTo(d, CV_64F);
      return py::array_t<double>(shape, d.ptr<double>());
    }
  }
}

cv::Mat array_to_mat(py::handle object, const std::string& name) {
  py::array a = as_array(object, name);
  if (a.ndim() == 0 || a.ndim() > 2)
    throw Error(name + ": expected a 1-d or 2-d descriptor array, got shape " + shape_text(a));
  const char kind = a.dtype().kind();
  if (kind != 'f' && kind != 'i' && kind != 'u' && kind != 'b')
    throw Error(name + ": dtype " + dtype_text(a) + " is not numeric");
  const bool as64 = kind == 'f' && a.dtype().itemsize() == 8;
  const py::module_ np = py::module_::import("numpy");
  a = np.attr("ascontiguousarray")(a, as64 ? "float64" : "float32").cast<py::array>();
  const int rows = a.ndim() == 1 ? 1 : static_cast<int>(a.shape(0));
  const int cols = static_cast<int>(a.ndim() == 1 ? a.shape(0) : a.shape(1));
  if (rows == 0 || cols == 0) throw Error(name + ": empty descriptor, shape " + shape_text(a));
  cv::Mat view(rows, cols, as64 ? CV_64F : CV_32F, const_cast<void*>(a.data()));
  return view.clone();
}

cv::Mat image_from(py::handle object, const std::string& order) {
  if (order != "rgb" && order != "bgr") throw Error("order: expected 'rgb' or 'bgr', got '" + order + "'");
  py::array a = as_array(object, "image");
  if (a.dtype().kind() != 'u' || a.dtype().itemsize() != 1)
    throw Error("image: dtype " + dtype_text(a) + " is not uint8 (an 8-bit image, H x W or H x W x 3)");
  if (a.ndim() != 2 && !(a.ndim() == 3 && a.shape(2) == 3))
    throw Error("image: expected shape (H, W) or (H, W, 3), got " + shape_text(a));
  if (a.shape(0) == 0 || a.shape(1) == 0) throw Error("image: empty, shape " + shape_text(a));
  a = py::module_::import("numpy").attr("ascontiguousarray")(a).cast<py::array>();
  const int type = a.ndim() == 2 ? CV_8UC1 : CV_8UC3;
  const cv::Mat view(static_cast<int>(a.shape(0)), static_cast<int>(a.shape(1)), type, const_cast<void*>(a.data()));
  cv::Mat bgr;
  if (a.ndim() == 2)
    cv::cvtColor(view, bgr, cv::COLOR_GRAY2BGR);
  else if (order == "rgb")
    cv::cvtColor(view, bgr, cv::COLOR_RGB2BGR);
  else
    bgr = view.clone();
  return bgr;
}

py::array rgb_array_of(const cv::Mat& bgr) {
  cv::Mat rgb;
  if (bgr.channels() == 1)
    cv::cvtColor(bgr, rgb, cv::COLOR_GRAY2RGB);
  else
    cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  return mat_to_array(rgb);
}

}  // namespace vprbench::python
