#include "vprbench/io/pickle_nodes.h"

#include <utility>

namespace vprbench::pickle_detail {

const char* kind_name(Node::Kind k) {
  switch (k) {
    case Node::Kind::kNone:
      return "None";
    case Node::Kind::kBool:
      return "bool";
    case Node::Kind::kInt:
      return "int";
    case Node::Kind::kFloat:
      return "float";
    case Node::Kind::kStr:
      return "str";
    case Node::Kind::kPy2Str:
      return "str (Python 2)";
    case Node::Kind::kBytes:
      return "bytes";
    case Node::Kind::kList:
      return "list";
    case Node::Kind::kTuple:
      return "tuple";
    case Node::Kind::kDict:
      return "dict";
    case Node::Kind::kGlobal:
      return "global";
    case Node::Kind::kDtype:
      return "numpy.dtype";
    case Node::Kind::kArray:
      return "numpy.ndarray";
  }
  return "?";
}

NodePtr NodeFactory::make(Node::Kind kind) {
  if (++nodes_ > kMaxNodes) in_.fail("pickle creates more than " + std::to_string(kMaxNodes) + " objects");
  auto n = std::make_shared<Node>();
  n->kind = kind;
  return n;
}

NodePtr NodeFactory::make_int(std::int64_t v) {
  auto n = make(Node::Kind::kInt);
  n->integer = v;
  return n;
}

NodePtr NodeFactory::make_bool(bool v) {
  auto n = make(Node::Kind::kBool);
  n->boolean = v;
  n->integer = v ? 1 : 0;
  return n;
}

NodePtr NodeFactory::make_str(std::string text) {
  auto n = make(Node::Kind::kStr);
  n->text = std::move(text);
  return n;
}

NodePtr NodeFactory::make_raw(Node::Kind kind, std::span<const std::uint8_t> bytes) {
  auto n = make(kind);
  charge(bytes.size());
  n->raw.assign(bytes.begin(), bytes.end());
  return n;
}

NodePtr NodeFactory::make_tuple(std::vector<NodePtr> items) {
  auto t = make(Node::Kind::kTuple);
  t->items.reserve(items.size());
  for (auto& item : items) add_child(*t, item);
  return t;
}

NodePtr NodeFactory::make_array(NpyArray arr) {
  auto n = make(Node::Kind::kArray);
  n->array = std::make_shared<NpyArray>(std::move(arr));
  n->built = true;
  return n;
}

NodePtr NodeFactory::none() {
  if (!none_) none_ = make(Node::Kind::kNone);
  return none_;
}

void NodeFactory::charge(std::size_t n) {
  if (n > byte_budget_) in_.fail("pickle expands beyond " + std::to_string(byte_limit()) + " bytes");
  byte_budget_ -= n;
}

void NodeFactory::add_child(Node& parent, const NodePtr& child) {
  if (parent.frozen)
    in_.fail("pickle modifies a " + std::string(kind_name(parent.kind)) +
             " it has already referred to (a recursive structure), which vprbench refuses");
  const std::size_t depth = static_cast<std::size_t>(child->depth) + 1;
  if (depth > kMaxDepth) in_.fail("pickle nests deeper than " + std::to_string(kMaxDepth) + " levels");
  if (depth > parent.depth) parent.depth = static_cast<std::uint16_t>(depth);
  parent.items.push_back(child);
}

}  // namespace vprbench::pickle_detail
