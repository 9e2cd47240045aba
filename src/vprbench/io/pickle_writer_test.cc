// The pickle writer: the bytes of a small array worked out by hand from the pickle opcode table, every integer
// encoding read back by vprbench's restricted unpickler, and files loaded by numpy itself (/usr/bin/python3).
#include "vprbench/io/pickle_writer.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "vprbench/core/error.h"
#include "vprbench/io/npy.h"
#include "vprbench/testing/test_support.h"

namespace vprbench {
namespace {

namespace fs = std::filesystem;
using namespace std::string_literals;  // byte strings below hold NULs

PyValue pw_int(std::int64_t v) {
  PyValue x;
  x.type = PyValue::Type::kInt;
  x.integer = v;
  return x;
}

PyValue pw_list(const std::vector<std::int64_t>& values) {
  PyValue x;
  x.type = PyValue::Type::kList;
  for (auto v : values) x.items.push_back(std::make_shared<PyValue>(pw_int(v)));
  return x;
}

std::span<const std::uint8_t> pw_bytes(const std::string& s) {
  return {reinterpret_cast<const std::uint8_t*>(s.data()), s.size()};
}

// Runs /usr/bin/python3 on `script` and returns its stdout; empty string when python or numpy is missing.
std::string pw_python(const std::string& script, const fs::path& scratch) {
  const fs::path file = scratch / "check.py", out = scratch / "check.out";
  std::ofstream(file) << script;
  const std::string command = "/usr/bin/python3 " + file.string() + " > " + out.string() + " 2>&1";
  const int status = std::system(command.c_str());
  std::ifstream in(out);
  std::stringstream text;
  text << in.rdbuf();
  return status == 0 ? text.str() : "FAILED: " + text.str();
}

bool pw_numpy_available() {
  return fs::exists("/usr/bin/python3") && std::system("/usr/bin/python3 -c 'import numpy' >/dev/null 2>&1") == 0;
}

TEST(PickleWriter, BytesOfAOneElementArrayAsWorkedOutByHand) {
  // np.array([5], dtype=object) in the opcodes Python 2 pickled it with (protocol 2), less its memo entries:
  const std::string expected =
      "\x80\x02"                                // PROTO 2
      "cnumpy.core.multiarray\n_reconstruct\n"  // GLOBAL
      "cnumpy\nndarray\n"                       // GLOBAL
      "K\x00\x85"                               // (0,)
      "U\x01"
      "b"                                                        // 'b'
      "\x87R"                                                    // TUPLE3 REDUCE
      "(K\x01"                                                   // MARK 1 (version)
      "(K\x01t"                                                  // shape (1,)
      "cnumpy\ndtype\nU\x02O8\x89\x88\x87R"                      // dtype('O8', False, True)
      "(K\x03U\x01|NNNJ\xff\xff\xff\xffJ\xff\xff\xff\xffK\x3ft"  // its state
      "b"                                                        // BUILD
      "\x89"                                                     // is_fortran False
      "](K\x05"
      "e"      // [5]
      "tb."s;  // TUPLE BUILD STOP
  EXPECT_EQ(pickle_object_array({1}, {pw_int(5)}, "t"), expected);
}

TEST(PickleWriter, EveryIntegerEncodingReadsBack) {
  const std::vector<std::int64_t> values = {0,         1,         255,        256,           65535,     65536,
                                            -1,        -129,      2147483647, -2147483648LL, 1LL << 40, -(1LL << 40),
                                            INT64_MAX, INT64_MIN, 128};
  std::vector<PyValue> items;
  for (auto v : values) items.push_back(pw_int(v));
  items.push_back(pw_list({-1}));
  items.push_back(pw_list({}));
  const std::string pickle = pickle_object_array({items.size()}, items, "t");
  const auto value = unpickle(pw_bytes(pickle), "t");
  ASSERT_EQ(value->type, PyValue::Type::kArray);
  ASSERT_EQ(value->array->objects.size(), items.size());
  for (std::size_t i = 0; i < values.size(); ++i) {
    ASSERT_EQ(value->array->objects[i]->type, PyValue::Type::kInt) << i;
    EXPECT_EQ(value->array->objects[i]->integer, values[i]) << i;
  }
  const auto& minus_one = *value->array->objects[values.size()];
  ASSERT_EQ(minus_one.type, PyValue::Type::kList);
  ASSERT_EQ(minus_one.items.size(), 1u);
  EXPECT_EQ(minus_one.items[0]->integer, -1);
  EXPECT_TRUE(value->array->objects[values.size() + 1]->items.empty());
}

TEST(PickleWriter, ManyElementsSpanSeveralAppendBatches) {
  std::vector<PyValue> items;
  for (int i = 0; i < 2501; ++i) items.push_back(pw_int(i * 7));
  const auto value = unpickle(pw_bytes(pickle_object_array({2501}, items, "t")), "t");
  ASSERT_EQ(value->array->objects.size(), 2501u);
  EXPECT_EQ(value->array->objects[2500]->integer, 17500);
  EXPECT_EQ(value->array->shape, (std::vector<std::size_t>{2501}));
}

TEST(PickleWriter, RefusesWhatItCannotWriteAndAWrongCount) {
  PyValue dict;
  dict.type = PyValue::Type::kDict;
  EXPECT_EQ(testing::error_of([&] { pickle_object_array({1}, {dict}, "f.npy"); }),
            "f.npy: only None, bool, int, float, str, list and tuple elements can be pickled here");
  EXPECT_EQ(testing::error_of([&] {
              pickle_object_array({2, 2}, {pw_int(1)}, "f.npy");
            }),
            "f.npy: an object array of 4 elements given 1 items");
}

TEST(PickleWriter, NumpyLoadsTheFileAsTheObjectArrayWritten) {
  if (!pw_numpy_available()) GTEST_SKIP() << "/usr/bin/python3 with numpy not found; skipping the numpy check";
  testing::TempDir dir;
  PyValue text, real, none;
  text.type = PyValue::Type::kString;
  text.text = "caf\xc3\xa9";  // non-ASCII: BINUNICODE
  real.type = PyValue::Type::kFloat;
  real.number = -2.5;
  const fs::path file = dir.path() / "a.npy";
  write_npy_object_array(file, {3, 2}, {pw_int(0), pw_list({3, 70000, -1}), pw_int(1LL << 40), text, real, none});
  const std::string out = pw_python(
      "import numpy as np\n"
      "a = np.load('" +
          file.string() +
          "', allow_pickle=True)\n"
          "print(a.dtype, a.shape, a.flags['C_CONTIGUOUS'])\n"
          "print([type(x).__name__ for x in a.flat])\n"
          "print(a[0, 1], a[1, 0], a[1, 1] == 'caf\\u00e9', a[2, 0], a[2, 1])\n",
      dir.path());
  EXPECT_EQ(out,
            "object (3, 2) True\n"
            "['int', 'list', 'int', 'str', 'float', 'NoneType']\n"
            "[3, 70000, -1] 1099511627776 True -2.5 None\n");
  // And vprbench's own reader agrees on shape and dtype.
  const NpyArray back = read_npy(file);
  EXPECT_EQ(back.kind, NpyArray::Kind::kObject);
  EXPECT_EQ(back.shape, (std::vector<std::size_t>{3, 2}));
}

}  // namespace
}  // namespace vprbench
