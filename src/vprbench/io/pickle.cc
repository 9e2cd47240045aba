// A restricted unpickler: it interprets pickle opcodes as data only. Globals are looked up in a fixed
// table of the few numpy callables that .npy object arrays use, each rebuilt here from its arguments;
// nothing is imported or executed, and any other global is refused by name.
//
// Safety by construction, against hostile files:
// - every length is checked against the bytes left before anything is allocated;
// - node count, stack, memo, marks and nesting depth are bounded;
// - an object fetched a second time (GET, DUP, or an object scalar's value) is frozen: a later
//   APPEND/SETITEM/BUILD on it is refused.
//   numpy's pickles never mutate a shared object (the pickler writes an object whole before referring to
//   it again), and the rule makes reference cycles impossible, so the result is a finite DAG.
#include "vprbench/io/pickle.h"

#include <charconv>
#include <cstring>
#include <limits>
#include <unordered_map>

#include "vprbench/core/error.h"
#include "vprbench/io/printable_text.h"

namespace vprbench {

namespace {

constexpr std::size_t kMaxDepth = 64;        // nesting of containers and arrays
constexpr std::size_t kMaxNodes = 1u << 23;  // objects created (about 1 GB at worst)
constexpr std::size_t kMaxStack = 1u << 22;  // stack entries
constexpr std::size_t kMaxMarks = 4096;      // open MARKs
constexpr std::size_t kMaxMemo = 1u << 22;   // memo entries

// The callables a numpy pickle may name.
enum class Global { kReconstruct, kNdarray, kDtype, kScalar, kFrombuffer, kCodecsEncode, kBytes };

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

bool lookup_global(const std::string& module, const std::string& name, Global& out) {
  const bool multiarray = module == "numpy.core.multiarray" || module == "numpy._core.multiarray";
  const bool numeric = module == "numpy.core.numeric" || module == "numpy._core.numeric";
  if (multiarray && name == "_reconstruct")
    out = Global::kReconstruct;
  else if (multiarray && name == "scalar")
    out = Global::kScalar;
  else if (numeric && name == "_frombuffer")
    out = Global::kFrombuffer;
  else if (module == "numpy" && name == "ndarray")
    out = Global::kNdarray;
  else if (module == "numpy" && name == "dtype")
    out = Global::kDtype;
  else if (module == "_codecs" && name == "encode")
    out = Global::kCodecsEncode;
  else if ((module == "builtins" || module == "__builtin__") && name == "bytes")
    out = Global::kBytes;
  else
    return false;
  return true;
}

// The unpickler's own object, converted to PyValue at the end. Differs from PyValue where the pickle needs
// more: globals, dtypes, arrays awaiting their state, and Python 2 str kept as raw bytes.
struct Node {
  enum class Kind : std::uint8_t {
    kNone,
    kBool,
    kInt,
    kFloat,
    kStr,
    kPy2Str,
    kBytes,
    kList,
    kTuple,
    kDict,
    kGlobal,
    kDtype,
    kArray
  };
  Kind kind = Kind::kNone;
  bool frozen = false;      // referenced twice: never mutated again
  bool built = false;       // kArray: received its state; kDtype: BUILD applied
  bool memoized = false;    // in the memo: a later GET may still want its bytes
  std::uint16_t depth = 0;  // nesting below this node
  bool boolean = false;
  std::int64_t integer = 0;
  double number = 0.0;
  Global global = Global::kReconstruct;
  std::string text;                          // kStr: UTF-8; kDtype: type string such as "f8"
  std::vector<std::uint8_t> raw;             // kPy2Str (latin-1 bytes), kBytes
  char endian = '=';                         // kDtype
  std::vector<std::shared_ptr<Node>> items;  // kList, kTuple, kDict (k, v, ...), kArray of objects
  std::shared_ptr<NpyArray> array;           // kArray
};
using NodePtr = std::shared_ptr<Node>;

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

void append_utf8(std::string& out, std::uint32_t cp) {
  if (cp < 0x80) {
    out.push_back(static_cast<char>(cp));
  } else if (cp < 0x800) {
    out.push_back(static_cast<char>(0xC0 | (cp >> 6)));
    out.push_back(static_cast<char>(0x80 | (cp & 0x3F)));
  } else if (cp < 0x10000) {  // lone surrogates are kept as Python's surrogatepass does
    out.push_back(static_cast<char>(0xE0 | (cp >> 12)));
    out.push_back(static_cast<char>(0x80 | ((cp >> 6) & 0x3F)));
    out.push_back(static_cast<char>(0x80 | (cp & 0x3F)));
  } else {
    out.push_back(static_cast<char>(0xF0 | (cp >> 18)));
    out.push_back(static_cast<char>(0x80 | ((cp >> 12) & 0x3F)));
    out.push_back(static_cast<char>(0x80 | ((cp >> 6) & 0x3F)));
    out.push_back(static_cast<char>(0x80 | (cp & 0x3F)));
  }
}

// Decodes UTF-8 (surrogates allowed) into code points; false on malformed input.
bool decode_utf8(std::string_view s, std::vector<std::uint32_t>* out) {
  for (std::size_t i = 0; i < s.size();) {
    const auto b0 = static_cast<unsigned char>(s[i]);
    std::uint32_t cp;
    std::size_t n;
    if (b0 < 0x80) {
      cp = b0;
      n = 1;
    } else if ((b0 & 0xE0) == 0xC0) {
      cp = b0 & 0x1F;
      n = 2;
    } else if ((b0 & 0xF0) == 0xE0) {
      cp = b0 & 0x0F;
      n = 3;
    } else if ((b0 & 0xF8) == 0xF0) {
      cp = b0 & 0x07;
      n = 4;
    } else
      return false;
    if (i + n > s.size()) return false;
    for (std::size_t k = 1; k < n; ++k) {
      const auto b = static_cast<unsigned char>(s[i + k]);
      if ((b & 0xC0) != 0x80) return false;
      cp = (cp << 6) | (b & 0x3F);
    }
    static constexpr std::uint32_t kMin[5] = {0, 0, 0x80, 0x800, 0x10000};
    if (cp < kMin[n] || cp > 0x10FFFF) return false;
    if (out) out->push_back(cp);
    i += n;
  }
  return true;
}

class Unpickler {
 public:
  Unpickler(std::span<const std::uint8_t> bytes, const std::string& name) : in_(bytes), name_(name) {}

  std::shared_ptr<PyValue> run() {
    while (true) {
      if (pos_ >= in_.size()) bad("pickle ends without a STOP opcode (truncated?)");
      op_pos_ = pos_;
      const std::uint8_t op = in_[pos_++];
      if (op == '.') break;  // STOP
      step(op);
    }
    if (stack_.size() <= frame_base()) bad("STOP with an empty stack");
    const NodePtr result = stack_.back();
    std::unordered_map<const Node*, std::shared_ptr<PyValue>> converted;
    return convert(result, converted);
  }

 private:
  [[noreturn]] void bad(const std::string& problem) const {
    throw Error(name_ + ": pickle byte " + std::to_string(op_pos_) + ": " + problem);
  }

  // ---- reading the byte stream ----
  std::span<const std::uint8_t> take(std::uint64_t n) {
    if (n > in_.size() - pos_)
      bad("truncated pickle: an argument needs " + std::to_string(n) + " bytes, " + std::to_string(in_.size() - pos_) +
          " left");
    const auto out = in_.subspan(pos_, static_cast<std::size_t>(n));
    pos_ += static_cast<std::size_t>(n);
    return out;
  }
  std::uint64_t le(std::size_t n) {
    const auto b = take(n);
    std::uint64_t v = 0;
    for (std::size_t i = n; i-- > 0;) v = (v << 8) | b[i];
    return v;
  }
  std::string_view line() {
    const auto* begin = in_.data() + pos_;
    const void* nl = std::memchr(begin, '\n', in_.size() - pos_);
    if (!nl) bad("truncated pickle: a text argument has no end of line");
    const auto len = static_cast<std::size_t>(static_cast<const std::uint8_t*>(nl) - begin);
    pos_ += len + 1;
    std::string_view s(reinterpret_cast<const char*>(begin), len);
    if (!s.empty() && s.back() == '\r') s.remove_suffix(1);
    return s;
  }

  // ---- objects ----
  NodePtr make(Node::Kind kind) {
    if (++nodes_ > kMaxNodes) bad("pickle creates more than " + std::to_string(kMaxNodes) + " objects");
    auto n = std::make_shared<Node>();
    n->kind = kind;
    return n;
  }
  NodePtr make_int(std::int64_t v) {
    auto n = make(Node::Kind::kInt);
    n->integer = v;
    return n;
  }
  NodePtr make_bool(bool v) {
    auto n = make(Node::Kind::kBool);
    n->boolean = v;
    n->integer = v ? 1 : 0;
    return n;
  }
  NodePtr make_str(std::string text) {
    auto n = make(Node::Kind::kStr);
    n->text = std::move(text);
    return n;
  }
  NodePtr make_raw(Node::Kind kind, std::span<const std::uint8_t> bytes) {
    auto n = make(kind);
    charge(bytes.size());
    n->raw.assign(bytes.begin(), bytes.end());
    return n;
  }
  // Bytes allocated beyond the input (copies of shared buffers, array payloads) are bounded too.
  void charge(std::size_t n) {
    if (n > byte_budget_) bad("pickle expands beyond " + std::to_string(byte_limit()) + " bytes");
    byte_budget_ -= n;
  }
  std::size_t byte_limit() const { return 4 * in_.size() + (64u << 20); }

  void add_child(Node& parent, const NodePtr& child) {
    if (parent.frozen)
      bad("pickle modifies a " + std::string(kind_name(parent.kind)) +
          " it has already referred to (a recursive structure), which vprbench refuses");
    const std::size_t depth = static_cast<std::size_t>(child->depth) + 1;
    if (depth > kMaxDepth) bad("pickle nests deeper than " + std::to_string(kMaxDepth) + " levels");
    if (depth > parent.depth) parent.depth = static_cast<std::uint16_t>(depth);
    parent.items.push_back(child);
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

  NodePtr make_tuple(std::vector<NodePtr> items) {
    auto t = make(Node::Kind::kTuple);
    t->items.reserve(items.size());
    for (auto& item : items) add_child(*t, item);
    return t;
  }

  // ---- memo ----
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

  // ---- text arguments (protocol 0) ----
  std::int64_t parse_int(std::string_view s, const char* what) {
    while (!s.empty() && s.front() == ' ') s.remove_prefix(1);
    while (!s.empty() && s.back() == ' ') s.remove_suffix(1);
    if (!s.empty() && s.front() == '+') s.remove_prefix(1);
    std::int64_t v = 0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (s.empty() || ec == std::errc::result_out_of_range)
      bad(std::string(what) + " '" + printable_text(s) + "' is not an integer vprbench can hold (int64)");
    if (ec != std::errc() || end != s.data() + s.size())
      bad(std::string(what) + " '" + printable_text(s) + "' is not an integer");
    return v;
  }
  std::uint64_t parse_index(std::string_view s) {
    const std::int64_t v = parse_int(s, "memo index");
    if (v < 0) bad("negative memo index");
    return static_cast<std::uint64_t>(v);
  }

  // Python's escape decoding of a STRING argument (the repr of a str).
  std::vector<std::uint8_t> unescape_string(std::string_view s) {
    if (s.size() < 2 || s.front() != s.back() || (s.front() != '\'' && s.front() != '"'))
      bad("the STRING opcode argument must be quoted");
    s = s.substr(1, s.size() - 2);
    std::vector<std::uint8_t> out;
    const auto hex = [](char c) -> int {
      if (c >= '0' && c <= '9') return c - '0';
      if (c >= 'a' && c <= 'f') return c - 'a' + 10;
      if (c >= 'A' && c <= 'F') return c - 'A' + 10;
      return -1;
    };
    for (std::size_t i = 0; i < s.size(); ++i) {
      if (s[i] != '\\') {
        out.push_back(static_cast<std::uint8_t>(s[i]));
        continue;
      }
      if (++i >= s.size()) bad("STRING argument ends with a backslash");
      const char c = s[i];
      switch (c) {
        case '\n':
          break;
        case '\\':
          out.push_back('\\');
          break;
        case '\'':
          out.push_back('\'');
          break;
        case '"':
          out.push_back('"');
          break;
        case 'a':
          out.push_back('\a');
          break;
        case 'b':
          out.push_back('\b');
          break;
        case 'f':
          out.push_back('\f');
          break;
        case 'n':
          out.push_back('\n');
          break;
        case 'r':
          out.push_back('\r');
          break;
        case 't':
          out.push_back('\t');
          break;
        case 'v':
          out.push_back('\v');
          break;
        case 'x': {
          const int h = i + 1 < s.size() ? hex(s[i + 1]) : -1, l = i + 2 < s.size() ? hex(s[i + 2]) : -1;
          if (h < 0 || l < 0) bad("STRING argument has an invalid \\x escape");
          out.push_back(static_cast<std::uint8_t>(h * 16 + l));
          i += 2;
          break;
        }
        default:
          if (c >= '0' && c <= '7') {
            int v = c - '0';
            for (int k = 0; k < 2 && i + 1 < s.size() && s[i + 1] >= '0' && s[i + 1] <= '7'; ++k)
              v = v * 8 + (s[++i] - '0');
            out.push_back(static_cast<std::uint8_t>(v & 0xFF));
          } else {  // unknown escapes stay as written
            out.push_back('\\');
            out.push_back(static_cast<std::uint8_t>(c));
          }
      }
    }
    return out;
  }

  // Python's raw-unicode-escape decoding of a UNICODE argument, into UTF-8.
  std::string raw_unicode_escape(std::string_view s) {
    std::string out;
    for (std::size_t i = 0; i < s.size();) {
      if (s[i] != '\\') {
        append_utf8(out, static_cast<unsigned char>(s[i++]));
        continue;
      }
      // \u escapes count only after an odd number of backslashes.
      std::size_t run = 0;
      while (i < s.size() && s[i] == '\\') {
        ++run;
        ++i;
      }
      if (run % 2 == 0 || i >= s.size() || (s[i] != 'u' && s[i] != 'U')) {
        out.append(run, '\\');
        continue;
      }
      out.append(run - 1, '\\');
      const std::size_t digits = s[i] == 'u' ? 4 : 8;
      ++i;
      if (i + digits > s.size()) bad("UNICODE argument has a truncated \\u escape");
      std::uint32_t cp = 0;
      for (std::size_t k = 0; k < digits; ++k) {
        const char c = s[i + k];
        int h = (c >= '0' && c <= '9')   ? c - '0'
                : (c >= 'a' && c <= 'f') ? c - 'a' + 10
                : (c >= 'A' && c <= 'F') ? c - 'A' + 10
                                         : -1;
        if (h < 0) bad("UNICODE argument has an invalid \\u escape");
        cp = (cp << 4) | static_cast<std::uint32_t>(h);
      }
      if (cp > 0x10FFFF) bad("UNICODE argument has a code point beyond U+10FFFF");
      append_utf8(out, cp);
      i += digits;
    }
    return out;
  }

  NodePtr utf8_node(std::span<const std::uint8_t> bytes) {
    const std::string_view s(reinterpret_cast<const char*>(bytes.data()), bytes.size());
    if (!decode_utf8(s, nullptr)) bad("string is not valid UTF-8");
    charge(bytes.size());
    return make_str(std::string(s));
  }

  // Big-endian-free little-endian two's complement of LONG1 / LONG4.
  NodePtr long_node(std::span<const std::uint8_t> b) {
    if (b.empty()) return make_int(0);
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
    return make_int(s);
  }

  void push_global(const std::string& module, const std::string& name) {
    Global g;
    if (!lookup_global(module, name, g))
      throw Error(name_ + ": pickle refers to " + printable_text(module, 100) + "." + printable_text(name, 100) +
                  ", which vprbench refuses to load (only numpy arrays, dtypes and plain containers are allowed)");
    auto n = make(Node::Kind::kGlobal);
    n->global = g;
    push(n);
  }

  void step(std::uint8_t op) {
    switch (op) {
      // --- protocol framing ---
      case 0x80: {  // PROTO
        const auto v = le(1);
        if (v > 5) bad("pickle protocol " + std::to_string(v) + " is not supported (0-5)");
        return;
      }
      case 0x95: {  // FRAME: a length hint only
        const auto n = le(8);
        if (n > in_.size() - pos_) bad("truncated pickle: FRAME announces more bytes than remain");
        return;
      }
      // --- marks and stack ---
      case '(':
        if (marks_.size() >= kMaxMarks) bad("pickle opens more than " + std::to_string(kMaxMarks) + " MARKs");
        marks_.push_back(stack_.size());
        return;
      case '0':  // POP: an empty frame pops its MARK, as CPython does
        if (stack_.size() <= frame_base() && !marks_.empty())
          pop_mark();
        else
          pop();
        return;
      case '1':
        pop_mark();
        return;    // POP_MARK
      case '2': {  // DUP
        NodePtr n = top();
        n->frozen = true;
        push(n);
        return;
      }
      // --- constants and numbers ---
      case 'N':
        push(none());
        return;
      case 0x88:
        push(make_bool(true));
        return;
      case 0x89:
        push(make_bool(false));
        return;
      case 'I': {
        const auto s = line();
        if (s == "00" || s == "01")
          push(make_bool(s == "01"));
        else
          push(make_int(parse_int(s, "INT argument")));
        return;
      }
      case 'J':
        push(make_int(static_cast<std::int32_t>(static_cast<std::uint32_t>(le(4)))));
        return;
      case 'K':
        push(make_int(static_cast<std::int64_t>(le(1))));
        return;
      case 'M':
        push(make_int(static_cast<std::int64_t>(le(2))));
        return;
      case 'L': {
        auto s = line();
        if (!s.empty() && s.back() == 'L') s.remove_suffix(1);
        push(make_int(parse_int(s, "LONG argument")));
        return;
      }
      case 0x8a:
        push(long_node(take(le(1))));
        return;     // LONG1
      case 0x8b: {  // LONG4
        const auto n = static_cast<std::int32_t>(static_cast<std::uint32_t>(le(4)));
        if (n < 0) bad("LONG4 with a negative length");
        push(long_node(take(static_cast<std::uint64_t>(n))));
        return;
      }
      case 'F': {
        const auto s = line();
        double v = 0;
        const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
        if (s.empty() || ec != std::errc() || end != s.data() + s.size())
          bad("FLOAT argument '" + printable_text(s) + "' is not a number");
        auto n = make(Node::Kind::kFloat);
        n->number = v;
        push(n);
        return;
      }
      case 'G': {  // BINFLOAT: big-endian IEEE double
        const auto b = take(8);
        std::uint64_t bits = 0;
        for (int i = 0; i < 8; ++i) bits = (bits << 8) | b[static_cast<std::size_t>(i)];
        auto n = make(Node::Kind::kFloat);
        std::memcpy(&n->number, &bits, 8);
        push(n);
        return;
      }
      // --- strings ---
      case 'S': {  // STRING (Python 2 str, as repr)
        auto bytes = unescape_string(line());
        auto n = make(Node::Kind::kPy2Str);
        charge(bytes.size());
        n->raw = std::move(bytes);
        push(n);
        return;
      }
      case 'T': {  // BINSTRING
        const auto len = static_cast<std::int32_t>(static_cast<std::uint32_t>(le(4)));
        if (len < 0) bad("BINSTRING with a negative length");
        push(make_raw(Node::Kind::kPy2Str, take(static_cast<std::uint64_t>(len))));
        return;
      }
      case 'U':
        push(make_raw(Node::Kind::kPy2Str, take(le(1))));
        return;  // SHORT_BINSTRING
      case 'B':
        push(make_raw(Node::Kind::kBytes, take(le(4))));
        return;  // BINBYTES
      case 'C':
        push(make_raw(Node::Kind::kBytes, take(le(1))));
        return;  // SHORT_BINBYTES
      case 0x8e:
        push(make_raw(Node::Kind::kBytes, take(le(8))));
        return;  // BINBYTES8
      case 0x96:
        push(make_raw(Node::Kind::kBytes, take(le(8))));
        return;  // BYTEARRAY8 (read as bytes)
      case 0x98:
        top();
        return;    // READONLY_BUFFER: in-band buffers are plain bytes here
      case 'V': {  // UNICODE
        const auto s = line();
        std::string text = raw_unicode_escape(s);
        charge(text.size());
        push(make_str(std::move(text)));
        return;
      }
      case 'X':
        push(utf8_node(take(le(4))));
        return;  // BINUNICODE
      case 0x8c:
        push(utf8_node(take(le(1))));
        return;  // SHORT_BINUNICODE
      case 0x8d:
        push(utf8_node(take(le(8))));
        return;  // BINUNICODE8
      // --- containers ---
      case ']':
        push(make(Node::Kind::kList));
        return;
      case ')':
        push(make(Node::Kind::kTuple));
        return;
      case '}':
        push(make(Node::Kind::kDict));
        return;
      case 'l': {  // LIST from MARK
        auto items = pop_mark();
        auto l = make(Node::Kind::kList);
        for (auto& item : items) add_child(*l, item);
        push(l);
        return;
      }
      case 't':
        push(make_tuple(pop_mark()));
        return;
      case 0x85: {
        auto a = pop();
        push(make_tuple({a}));
        return;
      }
      case 0x86: {
        auto b = pop(), a = pop();
        push(make_tuple({a, b}));
        return;
      }
      case 0x87: {
        auto c = pop(), b = pop(), a = pop();
        push(make_tuple({a, b, c}));
        return;
      }
      case 'd': {  // DICT from MARK
        auto items = pop_mark();
        if (items.size() % 2) bad("DICT with an odd number of items");
        auto d = make(Node::Kind::kDict);
        for (auto& item : items) add_child(*d, item);
        push(d);
        return;
      }
      case 'a': {  // APPEND
        auto value = pop();
        append_to(top(), {value});
        return;
      }
      case 'e': {  // APPENDS
        auto items = pop_mark();
        append_to(top(), std::move(items));
        return;
      }
      case 's': {  // SETITEM
        auto value = pop(), key = pop();
        set_items(top(), {key, value});
        return;
      }
      case 'u': {  // SETITEMS
        auto items = pop_mark();
        if (items.size() % 2) bad("SETITEMS with an odd number of items");
        set_items(top(), std::move(items));
        return;
      }
      // --- memo ---
      case 'p':
        memo_put(parse_index(line()));
        return;
      case 'q':
        memo_put(le(1));
        return;
      case 'r':
        memo_put(le(4));
        return;
      case 0x94:
        memo_put(memo_.size());
        return;  // MEMOIZE
      case 'g':
        memo_get(parse_index(line()));
        return;
      case 'h':
        memo_get(le(1));
        return;
      case 'j':
        memo_get(le(4));
        return;
      // --- globals and calls ---
      case 'c': {  // GLOBAL "module\nname\n"
        const std::string module(line());
        const std::string name(line());
        push_global(module, name);
        return;
      }
      case 0x93: {  // STACK_GLOBAL
        auto name = pop(), module = pop();
        if (module->kind != Node::Kind::kStr || name->kind != Node::Kind::kStr)
          bad("STACK_GLOBAL needs two str arguments");
        push_global(module->text, name->text);
        return;
      }
      case 'R': {  // REDUCE
        auto args = pop();
        NodePtr& func = top();
        func = call(func, args);
        return;
      }
      case 'b': {  // BUILD
        auto state = pop();
        build(top(), state);
        return;
      }
      // --- refused: these create arbitrary objects or reach outside the file ---
      case 'i': {
        const std::string module(line());
        const std::string name(line());
        Global g;
        if (!lookup_global(module, name, g))
          throw Error(name_ + ": pickle refers to " + printable_text(module, 100) + "." + printable_text(name, 100) +
                      ", which vprbench refuses to load (only numpy arrays, dtypes and plain containers are allowed)");
        bad("INST opcode (class instantiation) is not supported");
      }
      case 'o':
        bad("OBJ opcode (class instantiation) is not supported");
      case 0x81:
        bad("NEWOBJ opcode (class instantiation) is not supported");
      case 0x92:
        bad("NEWOBJ_EX opcode (class instantiation) is not supported");
      case 'P':
      case 'Q':
        bad("persistent IDs are not supported");
      case 0x82:
      case 0x83:
      case 0x84:
        bad("extension-registry opcodes (EXT1/2/4) are not supported");
      case 0x97:
        bad("out-of-band buffers (NEXT_BUFFER) are not supported");
      case 0x8f:
      case 0x90:
      case 0x91:
        bad("sets are not supported (numpy does not write them)");
      default: {
        static const char* kHex = "0123456789abcdef";
        bad(std::string("unknown pickle opcode 0x") + kHex[op >> 4] + kHex[op & 15]);
      }
    }
  }

  NodePtr none() {
    if (!none_) none_ = make(Node::Kind::kNone);
    return none_;
  }

  void append_to(NodePtr& target, std::vector<NodePtr> items) {
    if (target->kind != Node::Kind::kList)
      bad("APPEND to a " + std::string(kind_name(target->kind)) + " (only lists are supported)");
    for (auto& item : items) add_child(*target, item);
  }
  void set_items(NodePtr& target, std::vector<NodePtr> items) {
    if (target->kind != Node::Kind::kDict)
      bad("SETITEM on a " + std::string(kind_name(target->kind)) + " (only dicts are supported)");
    for (auto& item : items) add_child(*target, item);
  }

  // ---- numpy reconstruction ----
  std::vector<std::size_t> shape_of(const NodePtr& n) {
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
  std::size_t element_count(const std::vector<std::size_t>& shape) {
    std::size_t count = 1;
    for (auto d : shape) {
      if (d != 0 && count > (std::numeric_limits<std::size_t>::max() / 16) / d) bad("array shape is too large");
      count *= d;
    }
    return count;
  }
  // The bytes of a Python 2 str (latin-1), bytes, or a str that Python 3 would latin-1 encode.
  std::vector<std::uint8_t> bytes_of(const NodePtr& n, const char* what) {
    if (n->kind == Node::Kind::kBytes || n->kind == Node::Kind::kPy2Str) {
      if (!n->frozen && !n->memoized) return std::move(n->raw);  // sole owner: hand the buffer over
      charge(n->raw.size());
      return n->raw;
    }
    if (n->kind == Node::Kind::kStr) return latin1(n->text, what);
    bad(std::string(what) + " is a " + kind_name(n->kind) + ", not bytes");
  }
  std::vector<std::uint8_t> latin1(const std::string& text, const char* what) {
    std::vector<std::uint32_t> cps;
    if (!decode_utf8(text, &cps)) bad(std::string(what) + " is not valid text");
    std::vector<std::uint8_t> out;
    charge(cps.size());
    out.reserve(cps.size());
    for (auto cp : cps) {
      if (cp > 0xFF) bad(std::string(what) + " has a character beyond latin-1");
      out.push_back(static_cast<std::uint8_t>(cp));
    }
    return out;
  }
  std::string text_of(const NodePtr& n, const char* what) {
    if (n->kind == Node::Kind::kStr) return n->text;
    if (n->kind == Node::Kind::kPy2Str || n->kind == Node::Kind::kBytes)
      return std::string(n->raw.begin(), n->raw.end());
    bad(std::string(what) + " is a " + kind_name(n->kind) + ", not a string");
  }
  NpyArray array_of_dtype(const NodePtr& dtype) {
    if (dtype->kind != Node::Kind::kDtype)
      bad("array dtype is a " + std::string(kind_name(dtype->kind)) + ", not a numpy.dtype");
    const std::string& type = dtype->text;
    char endian = dtype->endian;
    if (!type.empty() && (type[0] == '<' || type[0] == '>' || type[0] == '|' || type[0] == '=')) {
      return npy_array_of_dtype(type, name_);  // a full descr given as the type string
    }
    if (!type.empty() && (type[0] == 'O' || type[0] == 'b' || type[0] == 'S' || type == "i1" || type == "u1"))
      endian = '|';
    return npy_array_of_dtype(std::string(1, endian) + type, name_);
  }
  static void require_args(bool ok, const char* call, const char* expected, Unpickler& self) {
    if (!ok) self.bad(std::string(call) + " called with unexpected arguments (expected " + expected + ")");
  }

  NodePtr call(const NodePtr& func, const NodePtr& args) {
    if (func->kind != Node::Kind::kGlobal)
      bad("REDUCE on a " + std::string(kind_name(func->kind)) + ", which is not callable");
    if (args->kind != Node::Kind::kTuple)
      bad("REDUCE arguments are a " + std::string(kind_name(args->kind)) + ", not a tuple");
    const auto& a = args->items;
    switch (func->global) {
      case Global::kReconstruct: {
        // _reconstruct(ndarray, shape, typecode): an empty array that BUILD then fills.
        require_args(a.size() == 3 && a[0]->kind == Node::Kind::kGlobal && a[0]->global == Global::kNdarray,
                     "_reconstruct", "numpy.ndarray, shape, typecode", *this);
        auto n = make(Node::Kind::kArray);
        n->array = std::make_shared<NpyArray>();
        return n;
      }
      case Global::kDtype: {
        require_args(!a.empty() && a.size() <= 3, "numpy.dtype", "type string, align, copy", *this);
        auto n = make(Node::Kind::kDtype);
        n->text = text_of(a[0], "dtype type string");
        if (n->text.size() > 16) bad("dtype type string '" + printable_text(n->text) + "' is not supported");
        return n;
      }
      case Global::kScalar: {
        // scalar(dtype, bytes): a numpy scalar, kept as a 0-d array; object scalars are the object itself.
        require_args(a.size() == 1 || a.size() == 2, "scalar", "dtype, data", *this);
        NpyArray arr = array_of_dtype(a[0]);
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
        set_npy_payload(arr, {}, false, std::move(raw), name_);
        return array_node(std::move(arr));
      }
      case Global::kFrombuffer: {
        // Protocol 5: _frombuffer(buffer, dtype, shape, order).
        require_args(a.size() == 4, "_frombuffer", "buffer, dtype, shape, order", *this);
        NpyArray arr = array_of_dtype(a[1]);
        if (arr.kind == NpyArray::Kind::kObject) bad("_frombuffer with an object dtype");
        const auto shape = shape_of(a[2]);
        const std::string order = text_of(a[3], "_frombuffer order");
        if (order != "C" && order != "F") bad("_frombuffer order '" + printable_text(order) + "' is not C or F");
        auto raw = bytes_of(a[0], "_frombuffer buffer");
        const std::size_t needed = element_count(shape) * arr.item_size;
        if (raw.size() != needed)
          bad("array data has " + std::to_string(raw.size()) + " bytes, shape needs " + std::to_string(needed));
        set_npy_payload(arr, shape, order == "F", std::move(raw), name_);
        return array_node(std::move(arr));
      }
      case Global::kCodecsEncode: {
        // How Python 3 pickles bytes for protocols < 3: _codecs.encode(str, 'latin1').
        require_args(a.size() == 2, "_codecs.encode", "text, 'latin1'", *this);
        const std::string encoding = text_of(a[1], "encoding");
        if (encoding != "latin1" && encoding != "latin-1")
          bad("_codecs.encode with encoding '" + printable_text(encoding) + "' (only latin1 is supported)");
        auto n = make(Node::Kind::kBytes);
        if (a[0]->kind == Node::Kind::kStr)
          n->raw = latin1(a[0]->text, "encoded text");
        else
          n->raw = bytes_of(a[0], "encoded text");
        return n;
      }
      case Global::kBytes: {
        // How Python 3 pickles b'' for protocols < 3: bytes().
        require_args(
            a.empty() || (a.size() == 1 && (a[0]->kind == Node::Kind::kBytes || a[0]->kind == Node::Kind::kPy2Str)),
            "bytes", "nothing, or bytes", *this);
        auto n = make(Node::Kind::kBytes);
        if (!a.empty()) n->raw = bytes_of(a[0], "bytes argument");
        return n;
      }
      case Global::kNdarray:
        bad("numpy.ndarray called directly (numpy pickles use _reconstruct)");
    }
    bad("unknown callable");
  }

  NodePtr array_node(NpyArray arr) {
    auto n = make(Node::Kind::kArray);
    n->array = std::make_shared<NpyArray>(std::move(arr));
    n->built = true;
    return n;
  }

  void build(NodePtr& target, const NodePtr& state) {
    if (target->frozen)
      bad("BUILD on a " + std::string(kind_name(target->kind)) + " it has already referred to, which vprbench refuses");
    if (state->kind != Node::Kind::kTuple)
      bad("BUILD state is a " + std::string(kind_name(state->kind)) + ", not a tuple");
    const auto& s = state->items;
    if (target->kind == Node::Kind::kDtype) {
      // (version, endian, subarray, names, fields, elsize, alignment, flags[, metadata])
      if (target->built) bad("BUILD applied twice to a numpy.dtype");
      if (s.size() < 2 || s.size() > 9) bad("numpy.dtype state has " + std::to_string(s.size()) + " items");
      const std::string endian = text_of(s[1], "dtype byte order");
      if (endian.size() != 1 || std::string_view("<>|=").find(endian[0]) == std::string_view::npos)
        bad("dtype byte order '" + printable_text(endian) + "' is not one of < > | =");
      // Versions 3 and 4 hold subarray, names, fields at 2..4; older ones subarray, fields at 2..3.
      const bool v3 = s[0]->kind == Node::Kind::kInt && s[0]->integer >= 3;
      for (std::size_t i = 2; i <= (v3 ? 4u : 3u) && i < s.size(); ++i)
        if (s[i]->kind != Node::Kind::kNone) bad("structured or sub-array dtypes are not supported");
      target->endian = endian[0];
      target->built = true;
      return;
    }
    if (target->kind != Node::Kind::kArray)
      bad("BUILD on a " + std::string(kind_name(target->kind)) + " is not supported");
    if (target->built) bad("BUILD applied twice to a numpy.ndarray");
    // ndarray.__setstate__((version, shape, dtype, is_fortran, data)); version-less 4-tuples are older numpy.
    if (s.size() != 5 && s.size() != 4)
      bad("numpy.ndarray state has " + std::to_string(s.size()) + " items, not 4 or 5");
    const std::size_t o = s.size() == 5 ? 1 : 0;
    const auto shape = shape_of(s[o]);
    NpyArray arr = array_of_dtype(s[o + 1]);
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
      for (const auto& item : data->items) add_child(*target, item);
    } else {
      auto raw = bytes_of(data, "array data");
      const std::size_t needed = count * arr.item_size;
      if (raw.size() != needed)
        bad("array data has " + std::to_string(raw.size()) + " bytes, shape needs " + std::to_string(needed));
      set_npy_payload(arr, shape, fortran, std::move(raw), name_);
    }
    *target->array = std::move(arr);
    target->built = true;
  }

  // ---- conversion to the public PyValue (shared objects stay shared, so a DAG stays linear) ----
  std::shared_ptr<PyValue> convert(const NodePtr& n, std::unordered_map<const Node*, std::shared_ptr<PyValue>>& done) {
    if (const auto it = done.find(n.get()); it != done.end()) return it->second;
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
        for (const auto& item : n->items) v->items.push_back(convert(item, done));
        break;
      case Node::Kind::kDtype:  // a bare dtype object: its descr is all a caller could use
        v->type = PyValue::Type::kString;
        v->text = array_of_dtype(n).descr;
        break;
      case Node::Kind::kArray:
        if (!n->built) bad("a numpy array in the pickle never received its data (no BUILD)");
        v->type = PyValue::Type::kArray;
        v->array = n->array;
        if (n->array->kind == NpyArray::Kind::kObject && n->array->objects.empty() && !n->items.empty()) {
          n->array->objects.reserve(n->items.size());
          for (const auto& item : n->items) n->array->objects.push_back(convert(item, done));
        }
        break;
      case Node::Kind::kGlobal:
        bad(std::string("pickle result holds the callable ") + global_name(n->global) + ", not data");
    }
    done.emplace(n.get(), v);
    return v;
  }

  std::span<const std::uint8_t> in_;
  const std::string& name_;
  std::size_t pos_ = 0;
  std::size_t op_pos_ = 0;
  std::size_t nodes_ = 0;
  std::size_t byte_budget_ = byte_limit();
  std::vector<NodePtr> stack_;
  std::vector<std::size_t> marks_;
  std::unordered_map<std::uint64_t, NodePtr> memo_;
  NodePtr none_;
};

}  // namespace

std::shared_ptr<PyValue> unpickle(std::span<const std::uint8_t> bytes, const std::string& name) {
  return Unpickler(bytes, name).run();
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
