// A restricted unpickler, in three parts that each keep one promise against hostile files:
// - pickle_byte_stream.h reads the input, checking every length against the bytes left before anything is
//   allocated;
// - pickle_machine.cc interprets the opcodes as data only, with its stack, memo and MARKs bounded, and
//   pickle_nodes.h bounds the objects it creates, their nesting and the bytes they copy;
// - pickle_numpy_globals.cc holds the fixed table of numpy callables the pickle may name, each rebuilt from its
//   arguments; nothing is imported or executed, and any other global is refused by name.
// The result, a finite DAG of nodes, becomes the public PyValue here.
#include "vprbench/io/pickle.h"

#include <unordered_map>

#include "vprbench/core/error.h"
#include "vprbench/io/pickle_byte_stream.h"
#include "vprbench/io/pickle_machine.h"
#include "vprbench/io/pickle_nodes.h"
#include "vprbench/io/pickle_numpy_globals.h"
#include "vprbench/io/pickle_text.h"

namespace vprbench {

namespace pickle_detail {
namespace {

// Converts the unpickler's nodes to PyValue; shared objects stay shared, so a DAG stays linear in size.
class PyValueConverter {
 public:
  explicit PyValueConverter(const ByteStream& in) : in_(in) {}

  std::shared_ptr<PyValue> convert(const NodePtr& n) {
    if (const auto it = done_.find(n.get()); it != done_.end()) return it->second;
    auto v = std::make_shared<PyValue>();
    switch (n->kind) {
      case Node::Kind::kNone:
        v->type = PyValue::Type::kNone;
        break;
      case Node::Kind::kBool:
        v->type = PyValue::Type::kBool;
        v->boolean = n->boolean;
        v->integer = n->integer;
        break;
      case Node::Kind::kInt:
        v->type = PyValue::Type::kInt;
        v->integer = n->integer;
        break;
      case Node::Kind::kFloat:
        v->type = PyValue::Type::kFloat;
        v->number = n->number;
        break;
      case Node::Kind::kStr:
        v->type = PyValue::Type::kString;
        v->text = n->text;
        break;
      case Node::Kind::kPy2Str:  // Python 2 str, read as latin-1 (what np.load(encoding='latin1') does)
        v->type = PyValue::Type::kString;
        for (auto b : n->raw) append_utf8(v->text, b);
        break;
      case Node::Kind::kBytes:
        v->type = PyValue::Type::kBytes;
        v->text.assign(n->raw.begin(), n->raw.end());
        break;
      case Node::Kind::kList:
      case Node::Kind::kTuple:
      case Node::Kind::kDict:
        v->type = n->kind == Node::Kind::kList    ? PyValue::Type::kList
                  : n->kind == Node::Kind::kTuple ? PyValue::Type::kTuple
                                                  : PyValue::Type::kDict;
        v->items.reserve(n->items.size());
        for (const auto& item : n->items) v->items.push_back(convert(item));
        break;
      case Node::Kind::kDtype:  // a bare dtype object: its descr is all a caller could use
        v->type = PyValue::Type::kString;
        v->text = array_of_dtype(in_, n).descr;
        break;
      case Node::Kind::kArray:
        if (!n->built) in_.fail("a numpy array in the pickle never received its data (no BUILD)");
        v->type = PyValue::Type::kArray;
        v->array = n->array;
        if (n->array->kind == NpyArray::Kind::kObject && n->array->objects.empty() && !n->items.empty()) {
          n->array->objects.reserve(n->items.size());
          for (const auto& item : n->items) n->array->objects.push_back(convert(item));
        }
        break;
      case Node::Kind::kGlobal:
        in_.fail(std::string("pickle result holds the callable ") + global_name(n->global) + ", not data");
    }
    done_.emplace(n.get(), v);
    return v;
  }

 private:
  const ByteStream& in_;
  std::unordered_map<const Node*, std::shared_ptr<PyValue>> done_;
};

}  // namespace
}  // namespace pickle_detail

std::shared_ptr<PyValue> unpickle(std::span<const std::uint8_t> bytes, const std::string& name) {
  pickle_detail::ByteStream in(bytes, name);
  pickle_detail::NodeFactory nodes(in);
  const pickle_detail::NodePtr result = pickle_detail::run_pickle_machine(in, nodes);
  return pickle_detail::PyValueConverter(in).convert(result);
}

double PyValue::to_double() const {
  switch (type) {
    case Type::kInt:
      return static_cast<double>(integer);
    case Type::kBool:
      return boolean ? 1.0 : 0.0;
    case Type::kFloat:
      return number;
    case Type::kArray:
      if (array && array->shape.empty() && array->is_numeric() && array->size() == 1) return array->as_double(0);
      break;
    default:
      break;
  }
  throw Error("value is not a number");
}

}  // namespace vprbench
