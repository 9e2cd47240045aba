#include "vprbench/io/pickle_numpy_globals.h"

#include <cstddef>
#include <cstdint>
#include <limits>
#include <string_view>
#include <utility>
#include <vector>

#include "vprbench/core/error.h"
#include "vprbench/io/pickle_text.h"
#include "vprbench/io/printable_text.h"

namespace vprbench::pickle_detail {

namespace {

// Every module.name a pickle may name. numpy 2 moved numpy.core to numpy._core, and Python 2 called builtins
// __builtin__; pickles use either spelling.
struct AllowedGlobal {
  std::string_view module, name;
  Global global;
};
constexpr AllowedGlobal kAllowedGlobals[] = {
    {"numpy.core.multiarray", "_reconstruct", Global::kReconstruct},
    {"numpy._core.multiarray", "_reconstruct", Global::kReconstruct},
    {"numpy.core.multiarray", "scalar", Global::kScalar},
    {"numpy._core.multiarray", "scalar", Global::kScalar},
    {"numpy.core.numeric", "_frombuffer", Global::kFrombuffer},
    {"numpy._core.numeric", "_frombuffer", Global::kFrombuffer},
    {"numpy", "ndarray", Global::kNdarray},
    {"numpy", "dtype", Global::kDtype},
    {"_codecs", "encode", Global::kCodecsEncode},
    {"builtins", "bytes", Global::kBytes},
    {"__builtin__", "bytes", Global::kBytes},
};

// Rebuilds numpy objects from the nodes a pickle passes to its globals (REDUCE) and to what they return (BUILD).
class NumpyRebuild {
 public:
  explicit NumpyRebuild(NodeFactory& nodes) : nodes_(nodes), in_(nodes.in()) {}

  NodePtr call(const NodePtr& func, const NodePtr& args) {
    if (func->kind != Node::Kind::kGlobal)
      bad("REDUCE on a " + std::string(kind_name(func->kind)) + ", which is not callable");
    if (args->kind != Node::Kind::kTuple)
      bad("REDUCE arguments are a " + std::string(kind_name(args->kind)) + ", not a tuple");
    const auto& a = args->items;
    switch (func->global) {
      case Global::kReconstruct:
        return reconstruct(a);
      case Global::kDtype:
        return dtype(a);
      case Global::kScalar:
        return scalar(a);
      case Global::kFrombuffer:
        return frombuffer(a);
      case Global::kCodecsEncode:
        return codecs_encode(a);
      case Global::kBytes:
        return bytes(a);
      case Global::kNdarray:
        bad("numpy.ndarray called directly (numpy pickles use _reconstruct)");
    }
    bad("unknown callable");
  }

  void build(const NodePtr& target, const NodePtr& state) {
    if (target->frozen)
      bad("BUILD on a " + std::string(kind_name(target->kind)) + " it has already referred to, which vprbench refuses");
    if (state->kind != Node::Kind::kTuple)
      bad("BUILD state is a " + std::string(kind_name(state->kind)) + ", not a tuple");
    if (target->kind == Node::Kind::kDtype) return build_dtype(*target, state->items);
    if (target->kind != Node::Kind::kArray)
      bad("BUILD on a " + std::string(kind_name(target->kind)) + " is not supported");
    build_array(*target, state->items);
  }

 private:
  using Args = std::vector<NodePtr>;

  [[noreturn]] void bad(const std::string& problem) const { in_.fail(problem); }

  void require_args(bool ok, const char* call, const char* expected) const {
    if (!ok) bad(std::string(call) + " called with unexpected arguments (expected " + expected + ")");
  }

  // ---- the callables ----

  // _reconstruct(ndarray, shape, typecode): an empty array that BUILD then fills.
  NodePtr reconstruct(const Args& a) {
    require_args(a.size() == 3 && a[0]->kind == Node::Kind::kGlobal && a[0]->global == Global::kNdarray, "_reconstruct",
                 "numpy.ndarray, shape, typecode");
    auto n = nodes_.make(Node::Kind::kArray);
    n->array = std::make_shared<NpyArray>();
    return n;
  }

  NodePtr dtype(const Args& a) {
    require_args(!a.empty() && a.size() <= 3, "numpy.dtype", "type string, align, copy");
    auto n = nodes_.make(Node::Kind::kDtype);
    n->text = text_of(a[0], "dtype type string");
    if (n->text.size() > 16) bad("dtype type string '" + printable_text(n->text) + "' is not supported");
    return n;
  }

  // scalar(dtype, bytes): a numpy scalar, kept as a 0-d array; object scalars are the object itself.
  NodePtr scalar(const Args& a) {
    require_args(a.size() == 1 || a.size() == 2, "scalar", "dtype, data");
    NpyArray arr = array_of_dtype(in_, a[0]);
    if (arr.kind == NpyArray::Kind::kObject) {
      if (a.size() != 2) bad("object scalar without a value");
      // The value stays reachable through the argument tuple (which may be memoized): freezing it keeps
      // "a mutable object on the stack has no other holder", the rule that rules out cycles.
      a[1]->frozen = true;
      return a[1];
    }
    std::vector<std::uint8_t> raw = a.size() == 2 ? bytes_of(a[1], "scalar data") : std::vector<std::uint8_t>();
    if (raw.size() != arr.item_size)
      bad("scalar data has " + std::to_string(raw.size()) + " bytes, dtype needs " + std::to_string(arr.item_size));
    set_npy_payload(arr, {}, false, std::move(raw), in_.name());
    return nodes_.make_array(std::move(arr));
  }

  // Protocol 5: _frombuffer(buffer, dtype, shape, order).
  NodePtr frombuffer(const Args& a) {
    require_args(a.size() == 4, "_frombuffer", "buffer, dtype, shape, order");
    NpyArray arr = array_of_dtype(in_, a[1]);
    if (arr.kind == NpyArray::Kind::kObject) bad("_frombuffer with an object dtype");
    const auto shape = shape_of(a[2]);
    const std::string order = text_of(a[3], "_frombuffer order");
    if (order != "C" && order != "F") bad("_frombuffer order '" + printable_text(order) + "' is not C or F");
    auto raw = bytes_of(a[0], "_frombuffer buffer");
    check_data_size(raw, element_count(shape) * arr.item_size);
    set_npy_payload(arr, shape, order == "F", std::move(raw), in_.name());
    return nodes_.make_array(std::move(arr));
  }

  // How Python 3 pickles bytes for protocols < 3: _codecs.encode(str, 'latin1').
  NodePtr codecs_encode(const Args& a) {
    require_args(a.size() == 2, "_codecs.encode", "text, 'latin1'");
    const std::string encoding = text_of(a[1], "encoding");
    if (encoding != "latin1" && encoding != "latin-1")
      bad("_codecs.encode with encoding '" + printable_text(encoding) + "' (only latin1 is supported)");
    auto n = nodes_.make(Node::Kind::kBytes);
    if (a[0]->kind == Node::Kind::kStr)
      n->raw = latin1(a[0]->text, "encoded text");
    else
      n->raw = bytes_of(a[0], "encoded text");
    return n;
  }

  // How Python 3 pickles b'' for protocols < 3: bytes().
  NodePtr bytes(const Args& a) {
    require_args(
        a.empty() || (a.size() == 1 && (a[0]->kind == Node::Kind::kBytes || a[0]->kind == Node::Kind::kPy2Str)),
        "bytes", "nothing, or bytes");
    auto n = nodes_.make(Node::Kind::kBytes);
    if (!a.empty()) n->raw = bytes_of(a[0], "bytes argument");
    return n;
  }

  // ---- BUILD ----

  // numpy.dtype.__setstate__((version, endian, subarray, names, fields, elsize, alignment, flags[, metadata])).
  void build_dtype(Node& target, const Args& s) {
    if (target.built) bad("BUILD applied twice to a numpy.dtype");
    if (s.size() < 2 || s.size() > 9) bad("numpy.dtype state has " + std::to_string(s.size()) + " items");
    const std::string endian = text_of(s[1], "dtype byte order");
    if (endian.size() != 1 || std::string_view("<>|=").find(endian[0]) == std::string_view::npos)
      bad("dtype byte order '" + printable_text(endian) + "' is not one of < > | =");
    // Versions 3 and 4 hold subarray, names, fields at 2..4; older ones subarray, fields at 2..3.
    const bool v3 = s[0]->kind == Node::Kind::kInt && s[0]->integer >= 3;
    for (std::size_t i = 2; i <= (v3 ? 4u : 3u) && i < s.size(); ++i)
      if (s[i]->kind != Node::Kind::kNone) bad("structured or sub-array dtypes are not supported");
    target.endian = endian[0];
    target.built = true;
  }

  // ndarray.__setstate__((version, shape, dtype, is_fortran, data)); version-less 4-tuples are older numpy.
  void build_array(Node& target, const Args& s) {
    if (target.built) bad("BUILD applied twice to a numpy.ndarray");
    if (s.size() != 5 && s.size() != 4)
      bad("numpy.ndarray state has " + std::to_string(s.size()) + " items, not 4 or 5");
    const std::size_t o = s.size() == 5 ? 1 : 0;
    const auto shape = shape_of(s[o]);
    NpyArray arr = array_of_dtype(in_, s[o + 1]);
    const NodePtr& fortran_node = s[o + 2];
    if (fortran_node->kind != Node::Kind::kBool && fortran_node->kind != Node::Kind::kInt)
      bad("ndarray is_fortran flag is a " + std::string(kind_name(fortran_node->kind)));
    const bool fortran = fortran_node->integer != 0;
    const std::size_t count = element_count(shape);
    const NodePtr& data = s[o + 3];
    if (arr.kind == NpyArray::Kind::kObject) {
      // Object elements come as a list in C order, whatever the memory layout.
      if (data->kind != Node::Kind::kList)
        bad("object array data is a " + std::string(kind_name(data->kind)) + ", not a list");
      if (data->items.size() != count)
        bad("object array data has " + std::to_string(data->items.size()) + " items, shape needs " +
            std::to_string(count));
      arr.shape = shape;
      for (const auto& item : data->items) nodes_.add_child(target, item);
    } else {
      auto raw = bytes_of(data, "array data");
      check_data_size(raw, count * arr.item_size);
      set_npy_payload(arr, shape, fortran, std::move(raw), in_.name());
    }
    *target.array = std::move(arr);
    target.built = true;
  }

  // ---- arguments ----

  std::vector<std::size_t> shape_of(const NodePtr& n) const {
    if (n->kind != Node::Kind::kTuple) bad("array shape is a " + std::string(kind_name(n->kind)) + ", not a tuple");
    std::vector<std::size_t> shape;
    for (const auto& d : n->items) {
      if (d->kind != Node::Kind::kInt || d->integer < 0)
        bad("array shape holds something other than a non-negative int");
      shape.push_back(static_cast<std::size_t>(d->integer));
    }
    if (shape.size() > 32) bad("array has more than 32 dimensions");
    return shape;
  }

  // The element count of `shape`, small enough that count * item size cannot overflow.
  std::size_t element_count(const std::vector<std::size_t>& shape) const {
    std::size_t count = 1;
    for (auto d : shape) {
      if (d != 0 && count > (std::numeric_limits<std::size_t>::max() / 16) / d) bad("array shape is too large");
      count *= d;
    }
    return count;
  }

  void check_data_size(const std::vector<std::uint8_t>& raw, std::size_t needed) const {
    if (raw.size() != needed)
      bad("array data has " + std::to_string(raw.size()) + " bytes, shape needs " + std::to_string(needed));
  }

  // The bytes of a Python 2 str (latin-1), bytes, or a str that Python 3 would latin-1 encode.
  std::vector<std::uint8_t> bytes_of(const NodePtr& n, const char* what) {
    if (n->kind == Node::Kind::kBytes || n->kind == Node::Kind::kPy2Str) {
      if (!n->frozen && !n->memoized) return std::move(n->raw);  // sole owner: hand the buffer over
      nodes_.charge(n->raw.size());
      return n->raw;
    }
    if (n->kind == Node::Kind::kStr) return latin1(n->text, what);
    bad(std::string(what) + " is a " + kind_name(n->kind) + ", not bytes");
  }

  std::vector<std::uint8_t> latin1(const std::string& text, const char* what) {
    std::vector<std::uint32_t> cps;
    if (!decode_utf8(text, &cps)) bad(std::string(what) + " is not valid text");
    std::vector<std::uint8_t> out;
    nodes_.charge(cps.size());
    out.reserve(cps.size());
    for (auto cp : cps) {
      if (cp > 0xFF) bad(std::string(what) + " has a character beyond latin-1");
      out.push_back(static_cast<std::uint8_t>(cp));
    }
    return out;
  }

  std::string text_of(const NodePtr& n, const char* what) const {
    if (n->kind == Node::Kind::kStr) return n->text;
    if (n->kind == Node::Kind::kPy2Str || n->kind == Node::Kind::kBytes)
      return std::string(n->raw.begin(), n->raw.end());
    bad(std::string(what) + " is a " + kind_name(n->kind) + ", not a string");
  }

  NodeFactory& nodes_;
  const ByteStream& in_;
};

}  // namespace

Global resolve_global(const std::string& file, const std::string& module, const std::string& name) {
  for (const auto& allowed : kAllowedGlobals)
    if (allowed.module == module && allowed.name == name) return allowed.global;
  throw Error(file + ": pickle refers to " + printable_text(module, 100) + "." + printable_text(name, 100) +
              ", which vprbench refuses to load (only numpy arrays, dtypes and plain containers are allowed)");
}

const char* global_name(Global g) {
  switch (g) {
    case Global::kReconstruct:
      return "numpy.core.multiarray._reconstruct";
    case Global::kNdarray:
      return "numpy.ndarray";
    case Global::kDtype:
      return "numpy.dtype";
    case Global::kScalar:
      return "numpy.core.multiarray.scalar";
    case Global::kFrombuffer:
      return "numpy.core.numeric._frombuffer";
    case Global::kCodecsEncode:
      return "_codecs.encode";
    case Global::kBytes:
      return "bytes";
  }
  return "?";
}

NodePtr call_global(NodeFactory& nodes, const NodePtr& func, const NodePtr& args) {
  return NumpyRebuild(nodes).call(func, args);
}

void build_numpy_object(NodeFactory& nodes, const NodePtr& target, const NodePtr& state) {
  NumpyRebuild(nodes).build(target, state);
}

NpyArray array_of_dtype(const ByteStream& in, const NodePtr& dtype) {
  if (dtype->kind != Node::Kind::kDtype)
    in.fail("array dtype is a " + std::string(kind_name(dtype->kind)) + ", not a numpy.dtype");
  const std::string& type = dtype->text;
  char endian = dtype->endian;
  if (!type.empty() && (type[0] == '<' || type[0] == '>' || type[0] == '|' || type[0] == '=')) {
    return npy_array_of_dtype(type, in.name());  // a full descr given as the type string
  }
  if (!type.empty() && (type[0] == 'O' || type[0] == 'b' || type[0] == 'S' || type == "i1" || type == "u1"))
    endian = '|';
  return npy_array_of_dtype(std::string(1, endian) + type, in.name());
}

}  // namespace vprbench::pickle_detail
