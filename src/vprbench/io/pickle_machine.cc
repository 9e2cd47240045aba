#include "vprbench/io/pickle_machine.h"

#include <algorithm>
#include <charconv>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <iterator>
#include <span>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

#include "vprbench/io/pickle_numpy_globals.h"
#include "vprbench/io/pickle_text.h"
#include "vprbench/io/printable_text.h"

namespace vprbench::pickle_detail {

namespace {

// Bounds against hostile files; pickle_nodes.h bounds the objects themselves.
constexpr std::size_t kMaxStack = 1u << 22;  // stack entries
constexpr std::size_t kMaxMarks = 4096;      // open MARKs
constexpr std::size_t kMaxMemo = 1u << 22;   // memo entries

// The opcodes, by their names in CPython's pickle.py.
namespace pickle_op {
// framing and the stack
constexpr std::uint8_t kProto = 0x80, kFrame = 0x95, kStop = '.';
constexpr std::uint8_t kMark = '(', kPop = '0', kPopMark = '1', kDup = '2';
// constants and numbers
constexpr std::uint8_t kNone = 'N', kNewTrue = 0x88, kNewFalse = 0x89;
constexpr std::uint8_t kInt = 'I', kBinInt = 'J', kBinInt1 = 'K', kBinInt2 = 'M';
constexpr std::uint8_t kLong = 'L', kLong1 = 0x8a, kLong4 = 0x8b, kFloat = 'F', kBinFloat = 'G';
// strings and bytes
constexpr std::uint8_t kString = 'S', kBinString = 'T', kShortBinString = 'U';
constexpr std::uint8_t kBinBytes = 'B', kShortBinBytes = 'C', kBinBytes8 = 0x8e, kByteArray8 = 0x96;
constexpr std::uint8_t kReadOnlyBuffer = 0x98;
constexpr std::uint8_t kUnicode = 'V', kBinUnicode = 'X', kShortBinUnicode = 0x8c, kBinUnicode8 = 0x8d;
// containers
constexpr std::uint8_t kEmptyList = ']', kEmptyTuple = ')', kEmptyDict = '}';
constexpr std::uint8_t kList = 'l', kTuple = 't', kTuple1 = 0x85, kTuple2 = 0x86, kTuple3 = 0x87, kDict = 'd';
constexpr std::uint8_t kAppend = 'a', kAppends = 'e', kSetItem = 's', kSetItems = 'u';
// the memo
constexpr std::uint8_t kPut = 'p', kBinPut = 'q', kLongBinPut = 'r', kMemoize = 0x94;
constexpr std::uint8_t kGet = 'g', kBinGet = 'h', kLongBinGet = 'j';
// globals and calls
constexpr std::uint8_t kGlobal = 'c', kStackGlobal = 0x93, kReduce = 'R', kBuild = 'b';
// refused: these create arbitrary objects or reach outside the file
constexpr std::uint8_t kInst = 'i', kObj = 'o', kNewObj = 0x81, kNewObjEx = 0x92;
constexpr std::uint8_t kPersId = 'P', kBinPersId = 'Q', kExt1 = 0x82, kExt2 = 0x83, kExt4 = 0x84;
constexpr std::uint8_t kNextBuffer = 0x97, kEmptySet = 0x8f, kAddItems = 0x90, kFrozenSet = 0x91;
}  // namespace pickle_op

class PickleMachine {
 public:
  PickleMachine(ByteStream& in, NodeFactory& nodes) : in_(in), nodes_(nodes) {}

  NodePtr run() {
    while (true) {
      const std::uint8_t op = in_.next_opcode();
      if (op == pickle_op::kStop) break;
      step(op);
    }
    if (stack_.size() <= frame_base()) bad("STOP with an empty stack");
    return stack_.back();
  }

 private:
  [[noreturn]] void bad(const std::string& problem) const { in_.fail(problem); }

  // Each family handles its own opcodes and answers whether `op` was one of them.
  void step(std::uint8_t op) {
    if (!stack_op(op) && !number_op(op) && !string_op(op) && !container_op(op) && !memo_op(op) && !call_op(op))
      refuse(op);
  }

  // ---- the stack; MARK opens a frame that pops may not cross ----
  std::size_t frame_base() const { return marks_.empty() ? 0 : marks_.back(); }
  void push(NodePtr n) {
    if (stack_.size() >= kMaxStack) bad("pickle stack exceeds " + std::to_string(kMaxStack) + " entries");
    stack_.push_back(std::move(n));
  }
  NodePtr pop() {
    if (stack_.size() <= frame_base()) bad("pickle stack underflow");
    NodePtr n = std::move(stack_.back());
    stack_.pop_back();
    return n;
  }
  NodePtr& top() {
    if (stack_.size() <= frame_base()) bad("pickle stack underflow");
    return stack_.back();
  }
  // Pops everything above the last MARK, and the MARK.
  std::vector<NodePtr> pop_mark() {
    if (marks_.empty()) bad("pickle uses a MARK that was never set");
    const std::size_t base = marks_.back();
    marks_.pop_back();
    std::vector<NodePtr> items(std::make_move_iterator(stack_.begin() + static_cast<std::ptrdiff_t>(base)),
                               std::make_move_iterator(stack_.end()));
    stack_.resize(base);
    return items;
  }

  bool stack_op(std::uint8_t op) {
    using namespace pickle_op;
    switch (op) {
      case kProto: {
        const auto v = in_.le(1);
        if (v > 5) bad("pickle protocol " + std::to_string(v) + " is not supported (0-5)");
        break;
      }
      case kFrame:  // a length hint only
        if (in_.le(8) > in_.remaining()) bad("truncated pickle: FRAME announces more bytes than remain");
        break;
      case kMark:
        if (marks_.size() >= kMaxMarks) bad("pickle opens more than " + std::to_string(kMaxMarks) + " MARKs");
        marks_.push_back(stack_.size());
        break;
      case kPop:  // an empty frame pops its MARK, as CPython does
        if (stack_.size() <= frame_base() && !marks_.empty())
          pop_mark();
        else
          pop();
        break;
      case kPopMark:
        pop_mark();
        break;
      case kDup: {
        NodePtr n = top();
        n->frozen = true;
        push(n);
        break;
      }
      default:
        return false;
    }
    return true;
  }

  // ---- constants and numbers ----
  bool number_op(std::uint8_t op) {
    using namespace pickle_op;
    switch (op) {
      case kNone:
        push(nodes_.none());
        break;
      case kNewTrue:
        push(nodes_.make_bool(true));
        break;
      case kNewFalse:
        push(nodes_.make_bool(false));
        break;
      case kInt: {  // Python 2 wrote the bools True and False as INT 01 and 00
        const auto s = in_.line();
        if (s == "00" || s == "01")
          push(nodes_.make_bool(s == "01"));
        else
          push(nodes_.make_int(parse_text_int(in_, s, "INT argument")));
        break;
      }
      case kBinInt:
        push(nodes_.make_int(static_cast<std::int32_t>(static_cast<std::uint32_t>(in_.le(4)))));
        break;
      case kBinInt1:
        push(nodes_.make_int(static_cast<std::int64_t>(in_.le(1))));
        break;
      case kBinInt2:
        push(nodes_.make_int(static_cast<std::int64_t>(in_.le(2))));
        break;
      case kLong: {
        auto s = in_.line();
        if (!s.empty() && s.back() == 'L') s.remove_suffix(1);
        push(nodes_.make_int(parse_text_int(in_, s, "LONG argument")));
        break;
      }
      case kLong1:
        push(long_node(in_.take(in_.le(1))));
        break;
      case kLong4:
        push(long_node(in_.take(signed_length("LONG4"))));
        break;
      case kFloat:
        push(float_node(in_.line()));
        break;
      case kBinFloat:
        push(binfloat_node(in_.take(8)));
        break;
      default:
        return false;
    }
    return true;
  }

  // The 4-byte length of LONG4 and BINSTRING, which CPython reads as signed.
  std::uint64_t signed_length(const char* opcode) {
    const auto n = static_cast<std::int32_t>(static_cast<std::uint32_t>(in_.le(4)));
    if (n < 0) bad(std::string(opcode) + " with a negative length");
    return static_cast<std::uint64_t>(n);
  }

  // Little-endian two's complement of LONG1 / LONG4.
  NodePtr long_node(std::span<const std::uint8_t> b) {
    if (b.empty()) return nodes_.make_int(0);
    const bool negative = b.back() & 0x80;
    // Bytes beyond the eighth must be pure sign extension.
    for (std::size_t i = 8; i < b.size(); ++i)
      if (b[i] != (negative ? 0xFF : 0x00)) bad("integer does not fit in 64 bits");
    std::uint64_t v = negative ? ~0ull : 0ull;
    const std::size_t n = std::min<std::size_t>(b.size(), 8);
    for (std::size_t i = 0; i < n; ++i) {
      v &= ~(0xFFull << (8 * i));
      v |= static_cast<std::uint64_t>(b[i]) << (8 * i);
    }
    const auto s = static_cast<std::int64_t>(v);
    if (b.size() > 8 && ((s < 0) != negative)) bad("integer does not fit in 64 bits");
    return nodes_.make_int(s);
  }

  NodePtr float_node(std::string_view s) {
    double v = 0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (s.empty() || ec != std::errc() || end != s.data() + s.size())
      bad("FLOAT argument '" + printable_text(s) + "' is not a number");
    auto n = nodes_.make(Node::Kind::kFloat);
    n->number = v;
    return n;
  }

  // A big-endian IEEE double.
  NodePtr binfloat_node(std::span<const std::uint8_t> b) {
    std::uint64_t bits = 0;
    for (int i = 0; i < 8; ++i) bits = (bits << 8) | b[static_cast<std::size_t>(i)];
    auto n = nodes_.make(Node::Kind::kFloat);
    std::memcpy(&n->number, &bits, 8);
    return n;
  }

  // ---- strings and bytes ----
  bool string_op(std::uint8_t op) {
    using namespace pickle_op;
    switch (op) {
      case kString: {  // a Python 2 str, as its repr
        auto bytes = unescape_string(in_, in_.line());
        auto n = nodes_.make(Node::Kind::kPy2Str);
        nodes_.charge(bytes.size());
        n->raw = std::move(bytes);
        push(n);
        break;
      }
      case kBinString:
        push(nodes_.make_raw(Node::Kind::kPy2Str, in_.take(signed_length("BINSTRING"))));
        break;
      case kShortBinString:
        push(nodes_.make_raw(Node::Kind::kPy2Str, in_.take(in_.le(1))));
        break;
      case kBinBytes:
        push(nodes_.make_raw(Node::Kind::kBytes, in_.take(in_.le(4))));
        break;
      case kShortBinBytes:
        push(nodes_.make_raw(Node::Kind::kBytes, in_.take(in_.le(1))));
        break;
      case kBinBytes8:
      case kByteArray8:  // read as bytes
        push(nodes_.make_raw(Node::Kind::kBytes, in_.take(in_.le(8))));
        break;
      case kReadOnlyBuffer:  // in-band buffers are plain bytes here
        top();
        break;
      case kUnicode: {
        std::string text = raw_unicode_escape(in_, in_.line());
        nodes_.charge(text.size());
        push(nodes_.make_str(std::move(text)));
        break;
      }
      case kBinUnicode:
        push(utf8_node(in_.take(in_.le(4))));
        break;
      case kShortBinUnicode:
        push(utf8_node(in_.take(in_.le(1))));
        break;
      case kBinUnicode8:
        push(utf8_node(in_.take(in_.le(8))));
        break;
      default:
        return false;
    }
    return true;
  }

  NodePtr utf8_node(std::span<const std::uint8_t> bytes) {
    const std::string_view s(reinterpret_cast<const char*>(bytes.data()), bytes.size());
    if (!decode_utf8(s, nullptr)) bad("string is not valid UTF-8");
    nodes_.charge(bytes.size());
    return nodes_.make_str(std::string(s));
  }

  // ---- containers ----
  bool container_op(std::uint8_t op) {
    using namespace pickle_op;
    switch (op) {
      case kEmptyList:
        push(nodes_.make(Node::Kind::kList));
        break;
      case kEmptyTuple:
        push(nodes_.make(Node::Kind::kTuple));
        break;
      case kEmptyDict:
        push(nodes_.make(Node::Kind::kDict));
        break;
      case kList:
        push(filled(Node::Kind::kList, pop_mark()));
        break;
      case kTuple:
        push(nodes_.make_tuple(pop_mark()));
        break;
      case kTuple1: {
        auto a = pop();
        push(nodes_.make_tuple({a}));
        break;
      }
      case kTuple2: {
        auto b = pop(), a = pop();
        push(nodes_.make_tuple({a, b}));
        break;
      }
      case kTuple3: {
        auto c = pop(), b = pop(), a = pop();
        push(nodes_.make_tuple({a, b, c}));
        break;
      }
      case kDict: {
        auto items = pop_mark();
        if (items.size() % 2) bad("DICT with an odd number of items");
        push(filled(Node::Kind::kDict, std::move(items)));
        break;
      }
      case kAppend: {
        auto value = pop();
        append_to(top(), {value});
        break;
      }
      case kAppends: {
        auto items = pop_mark();
        append_to(top(), std::move(items));
        break;
      }
      case kSetItem: {
        auto value = pop(), key = pop();
        set_items(top(), {key, value});
        break;
      }
      case kSetItems: {
        auto items = pop_mark();
        if (items.size() % 2) bad("SETITEMS with an odd number of items");
        set_items(top(), std::move(items));
        break;
      }
      default:
        return false;
    }
    return true;
  }

  NodePtr filled(Node::Kind kind, std::vector<NodePtr> items) {
    auto n = nodes_.make(kind);
    for (auto& item : items) nodes_.add_child(*n, item);
    return n;
  }
  void append_to(NodePtr& target, std::vector<NodePtr> items) {
    if (target->kind != Node::Kind::kList)
      bad("APPEND to a " + std::string(kind_name(target->kind)) + " (only lists are supported)");
    for (auto& item : items) nodes_.add_child(*target, item);
  }
  void set_items(NodePtr& target, std::vector<NodePtr> items) {
    if (target->kind != Node::Kind::kDict)
      bad("SETITEM on a " + std::string(kind_name(target->kind)) + " (only dicts are supported)");
    for (auto& item : items) nodes_.add_child(*target, item);
  }

  // ---- the memo ----
  bool memo_op(std::uint8_t op) {
    using namespace pickle_op;
    switch (op) {
      case kPut:
        memo_put(text_memo_index());
        break;
      case kBinPut:
        memo_put(in_.le(1));
        break;
      case kLongBinPut:
        memo_put(in_.le(4));
        break;
      case kMemoize:
        memo_put(memo_.size());
        break;
      case kGet:
        memo_get(text_memo_index());
        break;
      case kBinGet:
        memo_get(in_.le(1));
        break;
      case kLongBinGet:
        memo_get(in_.le(4));
        break;
      default:
        return false;
    }
    return true;
  }

  std::uint64_t text_memo_index() {
    const std::int64_t v = parse_text_int(in_, in_.line(), "memo index");
    if (v < 0) bad("negative memo index");
    return static_cast<std::uint64_t>(v);
  }
  void memo_put(std::uint64_t index) {
    const NodePtr& value = top();
    if (memo_.size() >= kMaxMemo && !memo_.count(index))
      bad("pickle memo exceeds " + std::to_string(kMaxMemo) + " entries");
    value->memoized = true;
    memo_[index] = value;
  }
  void memo_get(std::uint64_t index) {
    const auto it = memo_.find(index);
    if (it == memo_.end()) bad("pickle refers to memo entry " + std::to_string(index) + ", which was never stored");
    it->second->frozen = true;
    push(it->second);
  }

  // ---- globals and calls ----
  bool call_op(std::uint8_t op) {
    using namespace pickle_op;
    switch (op) {
      case kGlobal: {  // "module\nname\n"
        const std::string module(in_.line());
        const std::string name(in_.line());
        push_global(module, name);
        break;
      }
      case kStackGlobal: {
        auto name = pop(), module = pop();
        if (module->kind != Node::Kind::kStr || name->kind != Node::Kind::kStr)
          bad("STACK_GLOBAL needs two str arguments");
        push_global(module->text, name->text);
        break;
      }
      case kReduce: {
        auto args = pop();
        NodePtr& func = top();
        func = call_global(nodes_, func, args);
        break;
      }
      case kBuild: {
        auto state = pop();
        build_numpy_object(nodes_, top(), state);
        break;
      }
      default:
        return false;
    }
    return true;
  }

  void push_global(const std::string& module, const std::string& name) {
    const Global g = resolve_global(in_.name(), module, name);
    auto n = nodes_.make(Node::Kind::kGlobal);
    n->global = g;
    push(n);
  }

  // ---- refused: these create arbitrary objects or reach outside the file ----
  [[noreturn]] void refuse(std::uint8_t op) {
    using namespace pickle_op;
    switch (op) {
      case kInst: {  // a global outside the table is refused by name first, as GLOBAL does
        const std::string module(in_.line());
        const std::string name(in_.line());
        resolve_global(in_.name(), module, name);
        bad("INST opcode (class instantiation) is not supported");
      }
      case kObj:
        bad("OBJ opcode (class instantiation) is not supported");
      case kNewObj:
        bad("NEWOBJ opcode (class instantiation) is not supported");
      case kNewObjEx:
        bad("NEWOBJ_EX opcode (class instantiation) is not supported");
      case kPersId:
      case kBinPersId:
        bad("persistent IDs are not supported");
      case kExt1:
      case kExt2:
      case kExt4:
        bad("extension-registry opcodes (EXT1/2/4) are not supported");
      case kNextBuffer:
        bad("out-of-band buffers (NEXT_BUFFER) are not supported");
      case kEmptySet:
      case kAddItems:
      case kFrozenSet:
        bad("sets are not supported (numpy does not write them)");
      default: {
        static const char* kHex = "0123456789abcdef";
        bad(std::string("unknown pickle opcode 0x") + kHex[op >> 4] + kHex[op & 15]);
      }
    }
  }

  ByteStream& in_;
  NodeFactory& nodes_;
  std::vector<NodePtr> stack_;
  std::vector<std::size_t> marks_;
  std::unordered_map<std::uint64_t, NodePtr> memo_;
};

}  // namespace

NodePtr run_pickle_machine(ByteStream& in, NodeFactory& nodes) { return PickleMachine(in, nodes).run(); }

}  // namespace vprbench::pickle_detail
