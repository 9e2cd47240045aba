#pragma once
// The objects the unpickler builds, and the one place that creates and links them, so that the bounds on what a
// hostile file can make the unpickler allocate hold whichever opcode or numpy call asks:
// - at most kMaxNodes objects, nested at most kMaxDepth deep;
// - bytes allocated beyond the input (copies of shared buffers, array payloads) within a budget that grows with the
//   input's size;
// - an object fetched a second time (GET, DUP, or an object scalar's value) is frozen: a later APPEND/SETITEM/BUILD
//   on it is refused.
//   numpy's pickles never mutate a shared object (the pickler writes an object whole before referring to it again),
//   and the rule makes reference cycles impossible, so the result is a finite DAG.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "vprbench/io/npy.h"
#include "vprbench/io/pickle_byte_stream.h"

namespace vprbench::pickle_detail {

constexpr std::size_t kMaxDepth = 64;        // nesting of containers and arrays
constexpr std::size_t kMaxNodes = 1u << 23;  // objects created (about 1 GB at worst)

// The callables a numpy pickle may name; pickle_numpy_globals.h resolves them and rebuilds what they return.
enum class Global { kReconstruct, kNdarray, kDtype, kScalar, kFrombuffer, kCodecsEncode, kBytes };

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

// The Python name of a kind, for error messages.
const char* kind_name(Node::Kind k);

class NodeFactory {
 public:
  explicit NodeFactory(const ByteStream& in) : in_(in), byte_budget_(byte_limit()) {}

  // Where errors are reported: the file and the opcode being read.
  const ByteStream& in() const { return in_; }

  NodePtr make(Node::Kind kind);
  NodePtr make_int(std::int64_t v);
  NodePtr make_bool(bool v);
  NodePtr make_str(std::string text);
  NodePtr make_raw(Node::Kind kind, std::span<const std::uint8_t> bytes);  // kPy2Str or kBytes
  NodePtr make_tuple(std::vector<NodePtr> items);
  NodePtr make_array(NpyArray arr);  // an array that has its data already
  NodePtr none();                    // None is one shared object

  // Accounts for `n` bytes allocated beyond the input.
  void charge(std::size_t n);
  // Appends `child` to a container or object array, refusing a frozen parent and nesting beyond kMaxDepth.
  void add_child(Node& parent, const NodePtr& child);

 private:
  std::size_t byte_limit() const { return 4 * in_.size() + (64u << 20); }

  const ByteStream& in_;
  std::size_t nodes_ = 0;
  std::size_t byte_budget_;
  NodePtr none_;
};

}  // namespace vprbench::pickle_detail
