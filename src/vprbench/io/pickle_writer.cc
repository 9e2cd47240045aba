// Opcodes as Python 2's pickle (protocol 2) writes a numpy object array, without memo entries (nothing is
// shared): the _reconstruct call, BUILD with (version, shape, dtype('O8') and its state, is_fortran, list of
// elements). ASCII text goes as SHORT_BINSTRING/BINSTRING (a Python 2 str, which Python 3 reads as str under
// np.load's default encoding), other text as BINUNICODE.
#include "vprbench/io/pickle_writer.h"

#include <cstdint>
#include <cstring>

#include "vprbench/core/error.h"
#include "vprbench/io/atomic_file.h"
#include "vprbench/io/npy.h"

namespace vprbench {

namespace {

constexpr std::size_t kPickleAppendBatch = 1000;  // APPENDS per MARK, as Python's pickler batches them

class PickleEmitter {
 public:
  explicit PickleEmitter(const std::string& name) : name_(name) {}

  void op(char c) { out_.push_back(c); }
  void raw(const void* data, std::size_t n) { out_.append(static_cast<const char*>(data), n); }
  void le(std::uint64_t v, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) out_.push_back(static_cast<char>((v >> (8 * i)) & 0xff));
  }

  void global(const char* module, const char* symbol) {
    op('c');
    out_.append(module).push_back('\n');
    out_.append(symbol).push_back('\n');
  }

  void integer(std::int64_t v) {
    if (v >= 0 && v < 256) {
      op('K');  // BININT1
      le(static_cast<std::uint64_t>(v), 1);
    } else if (v >= 0 && v < 65536) {
      op('M');  // BININT2
      le(static_cast<std::uint64_t>(v), 2);
    } else if (v >= INT32_MIN && v <= INT32_MAX) {
      op('J');  // BININT, signed
      le(static_cast<std::uint32_t>(static_cast<std::int32_t>(v)), 4);
    } else {
      // LONG1: the shortest two's-complement little-endian bytes.
      std::string bytes;
      auto u = static_cast<std::uint64_t>(v);
      for (int i = 0; i < 8; ++i) bytes.push_back(static_cast<char>((u >> (8 * i)) & 0xff));
      while (bytes.size() > 1) {
        const auto last = static_cast<unsigned char>(bytes.back());
        const auto prev = static_cast<unsigned char>(bytes[bytes.size() - 2]);
        if ((last == 0x00 && !(prev & 0x80)) || (last == 0xff && (prev & 0x80)))
          bytes.pop_back();
        else
          break;
      }
      op('\x8a');
      le(bytes.size(), 1);
      out_ += bytes;
    }
  }

  void text(const std::string& s) {
    bool ascii = true;
    for (unsigned char c : s) ascii = ascii && c < 0x80;
    if (ascii && s.size() < 256) {
      op('U');  // SHORT_BINSTRING
      le(s.size(), 1);
    } else if (ascii && s.size() <= INT32_MAX) {
      op('T');  // BINSTRING
      le(s.size(), 4);
    } else if (s.size() <= UINT32_MAX) {
      op('X');  // BINUNICODE (UTF-8)
      le(s.size(), 4);
    } else {
      throw Error(name_ + ": a string of " + std::to_string(s.size()) + " bytes is too long to pickle");
    }
    out_ += s;
  }

  void value(const PyValue& v, std::size_t depth) {
    if (depth > 32) throw Error(name_ + ": value nests too deep to pickle");
    switch (v.type) {
      case PyValue::Type::kNone:
        op('N');
        return;
      case PyValue::Type::kBool:
        op(v.boolean ? '\x88' : '\x89');
        return;
      case PyValue::Type::kInt:
        integer(v.integer);
        return;
      case PyValue::Type::kFloat: {
        op('G');  // BINFLOAT, big-endian IEEE 754
        std::uint64_t bits = 0;
        std::memcpy(&bits, &v.number, sizeof bits);
        for (int i = 7; i >= 0; --i) out_.push_back(static_cast<char>((bits >> (8 * i)) & 0xff));
        return;
      }
      case PyValue::Type::kString:
        text(v.text);
        return;
      case PyValue::Type::kList:
        op(']');  // EMPTY_LIST, then APPENDS in batches
        for (std::size_t i = 0; i < v.items.size(); i += kPickleAppendBatch) {
          op('(');
          for (std::size_t k = i; k < v.items.size() && k < i + kPickleAppendBatch; ++k) value(*v.items[k], depth + 1);
          op('e');
        }
        return;
      case PyValue::Type::kTuple:
        if (v.items.empty()) {
          op(')');  // EMPTY_TUPLE
          return;
        }
        op('(');
        for (const auto& item : v.items) value(*item, depth + 1);
        op('t');
        return;
      case PyValue::Type::kBytes:
      case PyValue::Type::kDict:
      case PyValue::Type::kArray:
        break;
    }
    throw Error(name_ + ": only None, bool, int, float, str, list and tuple elements can be pickled here");
  }

  std::string take() { return std::move(out_); }

 private:
  const std::string& name_;
  std::string out_;
};

}  // namespace

std::string pickle_object_array(const std::vector<std::size_t>& shape, const std::vector<PyValue>& items,
                                const std::string& name) {
  std::size_t count = 1;
  for (auto d : shape) count *= d;
  if (count != items.size())
    throw Error(name + ": an object array of " + std::to_string(count) + " elements given " +
                std::to_string(items.size()) + " items");
  PickleEmitter p(name);
  p.op('\x80');  // PROTO 2
  p.le(2, 1);
  // _reconstruct(ndarray, (0,), 'b'): an empty array that BUILD fills.
  p.global("numpy.core.multiarray", "_reconstruct");
  p.global("numpy", "ndarray");
  p.integer(0);
  p.op('\x85');  // TUPLE1
  p.text("b");
  p.op('\x87');  // TUPLE3
  p.op('R');     // REDUCE
  // BUILD state: (1, shape, dtype('O8'), False, [elements]).
  p.op('(');
  p.integer(1);
  p.op('(');
  for (auto d : shape) p.integer(static_cast<std::int64_t>(d));
  p.op('t');
  p.global("numpy", "dtype");
  p.text("O8");
  p.op('\x89');  // align False
  p.op('\x88');  // copy True
  p.op('\x87');
  p.op('R');
  // The dtype's state: (3, '|', None, None, None, -1, -1, 63), numpy's for object arrays.
  p.op('(');
  p.integer(3);
  p.text("|");
  p.op('N');
  p.op('N');
  p.op('N');
  p.integer(-1);
  p.integer(-1);
  p.integer(63);
  p.op('t');
  p.op('b');     // BUILD (the dtype)
  p.op('\x89');  // is_fortran False
  p.op(']');
  for (std::size_t i = 0; i < items.size(); i += kPickleAppendBatch) {
    p.op('(');
    for (std::size_t k = i; k < items.size() && k < i + kPickleAppendBatch; ++k) p.value(items[k], 0);
    p.op('e');
  }
  p.op('t');
  p.op('b');  // BUILD (the array)
  p.op('.');  // STOP
  return p.take();
}

void write_npy_object_array(const std::filesystem::path& file, const std::vector<std::size_t>& shape,
                            const std::vector<PyValue>& items) {
  std::string bytes = npy_v1_header("|O", shape, file.string());
  bytes += pickle_object_array(shape, items, file.string());
  write_file_atomically(file, bytes);
}

}  // namespace vprbench
