// Restricted unpickler: refusal of code-running pickles (proved live by letting Python run them), hand-built
// opcode sequences with values worked out by hand, hostile-input bounds, numpy-written object arrays for
// every pickle protocol, and the VPR-Bench authors' precomputed files against their plain renderings.
#include "vprbench/io/pickle.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>

#include "vprbench/core/error.h"
#include "vprbench/io/npy.h"
#include "vprbench/testing/test_support.h"

namespace vprbench {
namespace {

namespace fs = std::filesystem;
using vprbench::testing::TempDir;
using namespace std::string_literals;  // byte strings below hold NULs

constexpr const char* kPython = "/usr/bin/python3";

bool python_available(const char* module) {
  return fs::exists(kPython) &&
         std::system((std::string(kPython) + " -c 'import " + module + "' >/dev/null 2>&1").c_str()) == 0;
}

std::span<const std::uint8_t> as_bytes(const std::string& s) {
  return {reinterpret_cast<const std::uint8_t*>(s.data()), s.size()};
}

std::shared_ptr<PyValue> load(const std::string& pickle) { return unpickle(as_bytes(pickle), "t.pkl"); }

std::string error_of(const std::string& pickle) {
  try {
    load(pickle);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

std::string npy_object_file(const std::string& shape, const std::string& pickle) {
  std::string header = "{'descr': '|O', 'fortran_order': False, 'shape': " + shape + ", }";
  std::string out = "\x93NUMPY\x01\x00"s;
  out.push_back(static_cast<char>(header.size()));
  out.push_back('\0');
  return out + header + pickle;
}

// ---- refusal: pickles that would run a command if executed ----

struct Hostile {
  const char* label;
  const char* refused_name;
  std::string (*build)(const std::string& command, const std::string& marker);
};

const Hostile kHostile[] = {
    {"protocol 0 os.system", "os.system",
     [](const std::string& cmd, const std::string&) { return "cos\nsystem\n(S'" + cmd + "'\ntR."; }},
    {"posix.system via INST", "posix.system",
     [](const std::string& cmd, const std::string&) { return "(S'" + cmd + "'\niposix\nsystem\n."; }},
    {"protocol 4 builtins.eval via STACK_GLOBAL", "builtins.eval",
     [](const std::string& cmd, const std::string&) {
       const std::string code = "__import__('os').system('" + cmd + "')";
       return "\x80\x04\x8c\x08"
              "builtins\x8c\x04"
              "eval\x93\x8c"s +
              static_cast<char>(code.size()) + code + "\x85R.";
     }},
    {"protocol 2 subprocess.Popen", "subprocess.Popen",
     [](const std::string&, const std::string& marker) {
       return "\x80\x02"
              "csubprocess\nPopen\n((S'touch'\nS'" +
              marker + "'\nltR.";
     }},
    {"os.system after a valid numpy prefix", "os.system",
     [](const std::string& cmd, const std::string&) {
       return "\x80\x02"
              "cnumpy.core.multiarray\n_reconstruct\nq\x01"
              "cos\nsystem\n(S'" +
              cmd + "'\ntR.";
     }},
};

TEST(PickleRefusal, CodeRunningGlobalsAreRefusedByNameAndNothingRuns) {
  for (const auto& h : kHostile) {
    SCOPED_TRACE(h.label);
    TempDir dir;
    const fs::path marker = dir.path() / "marker";
    const std::string pickle = h.build("touch " + marker.string(), marker.string());
    const std::string msg = error_of(pickle);
    EXPECT_NE(msg.find(std::string("pickle refers to ") + h.refused_name + ", which vprbench refuses to load"),
              std::string::npos)
        << msg;
    EXPECT_NE(msg.find("t.pkl"), std::string::npos);
    EXPECT_FALSE(fs::exists(marker)) << "the pickle ran";

    // The same bytes inside an npy object array.
    const std::string npy = npy_object_file("(1,)", pickle);
    try {
      parse_npy(as_bytes(npy), "evil.npy");
      ADD_FAILURE() << "expected a refusal";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(h.refused_name), std::string::npos) << e.what();
    }
    EXPECT_FALSE(fs::exists(marker));

    // The fixture is live: Python's own unpickler runs it and creates the marker.
    if (python_available("pickle")) {
      const fs::path file = dir.path() / "evil.pkl";
      std::ofstream(file, std::ios::binary) << pickle;
      const std::string cmd = std::string(kPython) + " -c \"import pickle; r = pickle.loads(open('" + file.string() +
                              "', 'rb').read()); getattr(r, 'wait', lambda: 0)()\" >/dev/null 2>&1";
      (void)std::system(cmd.c_str());
      EXPECT_TRUE(fs::exists(marker)) << "fixture did not run under Python: the refusal test proves nothing";
    }
  }
}

TEST(PickleRefusal, OtherGlobalsAndObjectOpcodes) {
  EXPECT_NE(error_of("cbuiltins\ngetattr\n.").find("builtins.getattr"), std::string::npos);
  EXPECT_NE(error_of("c__builtin__\nopen\n.").find("__builtin__.open"), std::string::npos);
  EXPECT_NE(error_of("cnumpy\nload\n.").find("numpy.load"), std::string::npos);
  EXPECT_NE(error_of("cnumpy.core.multiarray\n_reconstruct\n)\x81.").find("NEWOBJ"), std::string::npos);
  EXPECT_NE(error_of("\x80\x02K\x01Q.").find("persistent"), std::string::npos);
  EXPECT_NE(error_of("\x82\x01."s).find("extension"), std::string::npos);
  EXPECT_NE(error_of("\x80\x04\x8f.").find("sets"), std::string::npos);
  // Allowed names used in ways numpy never does.
  EXPECT_NE(error_of("cnumpy\nndarray\n(K\x01tR.").find("called directly"), std::string::npos);
  EXPECT_NE(error_of("c_codecs\nencode\n(X\x01\x00\x00\x00"
                     "aX\x05\x00\x00\x00rot13tR."s)
                .find("rot13"),
            std::string::npos);
  EXPECT_NE(error_of("cnumpy\ndtype\n.").find("callable"), std::string::npos);
}

// ---- hand-built opcode sequences, values worked out by hand ----

TEST(PickleOpcodes, Protocol0PythonTwoList) {
  // [1, True, 123456789012, 1.5, -7, None] as Python 2 protocol 0 writes it.
  const auto v = load("(lp0\nI1\naI01\naL123456789012L\naF1.5\naI-7\naNa.");
  ASSERT_EQ(v->type, PyValue::Type::kList);
  ASSERT_EQ(v->items.size(), 6u);
  EXPECT_EQ(v->items[0]->integer, 1);
  EXPECT_EQ(v->items[1]->type, PyValue::Type::kBool);
  EXPECT_TRUE(v->items[1]->boolean);
  EXPECT_EQ(v->items[2]->integer, 123456789012);
  EXPECT_EQ(v->items[3]->number, 1.5);
  EXPECT_EQ(v->items[4]->integer, -7);
  EXPECT_EQ(v->items[5]->type, PyValue::Type::kNone);
}

TEST(PickleOpcodes, PythonTwoStrIsLatin1) {
  // repr-escaped STRING: a \0 \n ' b \xe9  -> text "a\0\n'bé" (é as UTF-8).
  const auto v = load("S'a\\x00\\n\\'b\\xe9'\n.");
  EXPECT_EQ(v->type, PyValue::Type::kString);
  EXPECT_EQ(v->text, "a\0\n'b\xc3\xa9"s);
  const auto octal = load("S\"\\101\\7x\"\n.");
  EXPECT_EQ(octal->text, std::string("A\7x"));
  const auto bin = load("\x80\x02U\x02\xff\x01."s);  // SHORT_BINSTRING
  EXPECT_EQ(bin->text, std::string("\xc3\xbf\x01"));
  EXPECT_NE(error_of("Sabc\n.").find("must be quoted"), std::string::npos);
}

TEST(PickleOpcodes, UnicodeAndBytes) {
  // Protocol 0 UNICODE is raw-unicode-escape: \u20ac is the euro sign, \\u stays literal.
  const auto v = load("V\\u20ac\\\\u0041\xe9\n.");
  EXPECT_EQ(v->text, std::string("\xe2\x82\xac\\\\u0041\xc3\xa9"));
  const auto b = load(
      "\x80\x03"
      "C\x03\x00\xff\n."s);
  EXPECT_EQ(b->type, PyValue::Type::kBytes);
  EXPECT_EQ(b->text, "\x00\xff\n"s);
  const auto enc = load(
      "\x80\x02"
      "c_codecs\nencode\nX\x02\x00\x00\x00\xc3\xbfX\x06\x00\x00\x00latin1\x86R."s);
  EXPECT_EQ(enc->type, PyValue::Type::kBytes);
  EXPECT_EQ(enc->text, "\xff");
  const auto empty = load(
      "\x80\x02"
      "c__builtin__\nbytes\n)R.");
  EXPECT_EQ(empty->type, PyValue::Type::kBytes);
  EXPECT_TRUE(empty->text.empty());
  EXPECT_NE(error_of("\x80\x04\x8c\x02\xc3(.").find("UTF-8"), std::string::npos);
}

TEST(PickleOpcodes, IntegersOfEveryWidth) {
  EXPECT_EQ(load("\x80\x02K\xff.")->integer, 255);
  EXPECT_EQ(load("\x80\x02M\x01\x02.")->integer, 0x0201);
  EXPECT_EQ(load("\x80\x02J\xfe\xff\xff\xff.")->integer, -2);
  EXPECT_EQ(load("\x80\x02\x8a\x00."s)->integer, 0);
  EXPECT_EQ(load("\x80\x02\x8a\x01\xff.")->integer, -1);
  EXPECT_EQ(load("\x80\x02\x8a\x06\x00\x00\x00\x00\x00\x01."s)->integer, 1ll << 40);
  // 2**63 - 1 fits; 2**63 needs a ninth byte and does not.
  EXPECT_EQ(load("\x80\x02\x8a\x08\xff\xff\xff\xff\xff\xff\xff\x7f."s)->integer, INT64_MAX);
  EXPECT_EQ(load("\x80\x02\x8a\x09\x00\x00\x00\x00\x00\x00\x00\x80\xff."s)->integer, INT64_MIN);
  EXPECT_NE(error_of("\x80\x02\x8a\x09\x00\x00\x00\x00\x00\x00\x00\x80\x00."s).find("64 bits"), std::string::npos);
  EXPECT_EQ(load("\x80\x02\x8b\x02\x00\x00\x00\x00\x80."s)->integer, -32768);
  EXPECT_NE(error_of("L99999999999999999999999L\n.").find("int64"), std::string::npos);
  EXPECT_EQ(load("\x80\x02G\x3f\xf8\x00\x00\x00\x00\x00\x00."s)->number, 1.5);
}

TEST(PickleOpcodes, ContainersMemoAndMarks) {
  // {'a': (1, 2), 'b': [x, x]} with x fetched twice from the memo.
  const auto v = load(
      "\x80\x02}q\x00(X\x01\x00\x00\x00"
      "aK\x01K\x02\x86X\x01\x00\x00\x00"
      "b]q\x01(K\x07\x85q\x02h\x02"
      "eu."s);
  ASSERT_EQ(v->type, PyValue::Type::kDict);
  ASSERT_EQ(v->items.size(), 4u);
  EXPECT_EQ(v->items[0]->text, "a");
  EXPECT_EQ(v->items[1]->type, PyValue::Type::kTuple);
  EXPECT_EQ(v->items[1]->items[1]->integer, 2);
  const auto& list = v->items[3];
  ASSERT_EQ(list->items.size(), 2u);
  EXPECT_EQ(list->items[0], list->items[1]);  // shared, as in Python
  EXPECT_EQ(list->items[0]->items[0]->integer, 7);
  // POP, POP_MARK, DUP.
  const auto p = load(
      "K\x01K\x02"
      "0(K\x03K\x04"
      "1"
      "2\x86.");
  ASSERT_EQ(p->type, PyValue::Type::kTuple);
  EXPECT_EQ(p->items[0]->integer, 1);
  EXPECT_EQ(p->items[1]->integer, 1);
}

TEST(PickleOpcodes, Protocol4FramesAndMemoize) {
  const auto v = load("\x80\x04\x95\x05\x00\x00\x00\x00\x00\x00\x00]\x94K\x05\x85\x94h\x00."s);
  EXPECT_EQ(v->type, PyValue::Type::kList);
}

TEST(PickleOpcodes, NumpyScalarIsAZeroDimensionalArray) {
  const std::string p =
      "\x80\x02"
      "cnumpy.core.multiarray\nscalar\ncnumpy\ndtype\nU\x02"
      "f8K\x00K\x01\x87R(K\x03U\x01<NNNJ\xff\xff\xff\xffJ\xff\xff\xff\xffK\x00tbU\x08"s +
      "\x00\x00\x00\x00\x00\x00\xf8\x3f"s + "\x86R.";
  const auto v = load(p);
  ASSERT_EQ(v->type, PyValue::Type::kArray);
  EXPECT_TRUE(v->array->shape.empty());
  EXPECT_EQ(v->to_double(), 1.5);
}

// ---- hostile input: bounds, not crashes ----

TEST(PickleHostile, MalformedStreams) {
  const std::pair<std::string, const char*> cases[] = {
      {"", "without a STOP"},
      {"K\x01", "without a STOP"},
      {"a.", "underflow"},
      {"\x80\x06.", "protocol 6"},
      {"\xff.", "unknown pickle opcode 0xff"},
      {"h\x05.", "memo entry 5"},
      {"e.", "MARK"},
      {"(K\x01K\x02K\x03"
       "d.",
       "odd"},
      {".", "empty stack"},
      {"K\x01]K\x02s.", "only dicts"},
      {"K\x01K\x02\x86K\x03"
       "a.",
       "only lists"},
      {"I12x\n.", "not an integer"},
      {"F1.5.5\n.", "not a number"},
      {"Vabc", "no end of line"},
      {"(K\x01t(K\x01tR.", "not callable"},
  };
  for (const auto& [bytes, expected] : cases) {
    const std::string msg = error_of(bytes);
    EXPECT_NE(msg.find(expected), std::string::npos) << "input " << ::testing::PrintToString(bytes) << " -> " << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
  }
}

TEST(PickleHostile, HugeLengthsAreCheckedBeforeAllocating) {
  for (const std::string& p :
       {"\x80\x04\x8e\xff\xff\xff\xff\xff\xff\xff\x7f"s, "\x80\x04\x8d\xff\xff\xff\xff\xff\xff\xff\xff"s,
        "\x80\x05\x96\x00\x00\x00\x00\x01\x00\x00\x00"s, std::string("X\xff\xff\xff\xff"),
        std::string("T\xff\xff\xff\x7f"), std::string("\x8b\xff\xff\xff\x7f"),
        std::string("\x80\x04\x95\xff\xff\xff\xff\xff\xff\xff\xff")}) {
    const std::string msg = error_of(p);
    EXPECT_NE(msg.find("truncated pickle"), std::string::npos) << msg;
  }
  EXPECT_NE(error_of("T\xff\xff\xff\xff.").find("negative length"), std::string::npos);
}

TEST(PickleHostile, DeepNestingIsBounded) {
  std::string deep = "\x80\x02";
  for (int i = 0; i < 100000; ++i) deep += ']';
  for (int i = 0; i < 99999; ++i) deep += 'a';
  deep += '.';
  EXPECT_NE(error_of(deep).find("deeper than 64"), std::string::npos);
  std::string tuples = "K\x01";
  for (int i = 0; i < 1000; ++i) tuples += "\x85";
  EXPECT_NE(error_of(tuples + ".").find("deeper"), std::string::npos);
  std::string marks;
  for (int i = 0; i < 10000; ++i) marks += '(';
  EXPECT_NE(error_of(marks + ".").find("MARKs"), std::string::npos);
}

TEST(PickleHostile, CyclesAreRefused) {
  // l = []; l.append(l)
  EXPECT_NE(error_of("]q\x00h\x00"
                     "a."s)
                .find("already referred to"),
            std::string::npos);
  EXPECT_NE(error_of("]2a.").find("already referred to"), std::string::npos);
  // d = {}; d['k'] = d
  EXPECT_NE(error_of("}q\x00K\x01h\x00s."s).find("already referred to"), std::string::npos);
  // l = scalar(dtype('O'), l_list) keeps l reachable through the memoized argument tuple t; then l.append(t).
  const std::string object_dtype =
      "cnumpy\ndtype\nU\x02O8K\x00K\x01\x87R(K\x03U\x01|NNNJ\xff\xff\xff\xffJ\xff\xff\xff\xffK?tb"s;
  const std::string through_scalar =
      "\x80\x02"
      "cnumpy.core.multiarray\nscalar\n" +
      object_dtype +
      "]\x86q\x07Rh\x07"
      "a.";
  EXPECT_NE(error_of(through_scalar).find("already referred to"), std::string::npos) << error_of(through_scalar);
}

TEST(PickleHostile, ArrayStateMismatches) {
  const std::string reconstruct =
      "\x80\x02"
      "cnumpy.core.multiarray\n_reconstruct\ncnumpy\nndarray\nK\x00\x85U\x01"
      "b\x87R"s;
  const std::string f8 =
      "cnumpy\ndtype\nU\x02"
      "f8K\x00K\x01\x87R(K\x03U\x01<NNNJ\xff\xff\xff\xffJ\xff\xff\xff\xffK\x00tb"s;
  // shape (2,) needs 16 bytes; 8 given.
  const std::string short_data = reconstruct + "(K\x01K\x02\x85" + f8 + "\x89U\x08" + std::string(8, 'x') + "tb.";
  EXPECT_NE(error_of(short_data).find("8 bytes, shape needs 16"), std::string::npos) << error_of(short_data);
  // An array that never gets BUILD.
  EXPECT_NE(error_of(reconstruct + ".").find("never received"), std::string::npos);
  // A structured dtype.
  const std::string structured =
      "cnumpy\ndtype\nU\x02V8K\x00K\x01\x87R(K\x03U\x01|N(U\x01"
      "at}K\x08K\x01K\x10tb."s;
  EXPECT_NE(error_of("\x80\x02" + structured).find("structured"), std::string::npos)
      << error_of("\x80\x02" + structured);
}

// ---- numpy-written object arrays, every protocol ----

const char* kObjectScript = R"PY(
import sys, pickle, numpy as np
out = sys.argv[1]
shared = [9, 8]
a = np.empty(18, dtype=object)
a[0] = [0, [1, 2]]
a[1] = (3, -4)
a[2] = np.array([5, 4], dtype=np.int64)
a[3] = 2**40
a[4] = -2**62
a[5] = 1.25
a[6] = 'h\u00e9\n\\ \u20ac\r\x00'
a[7] = b'\x00\xff\n\\'
a[8] = None
a[9] = True
a[10] = {'k': 7}
a[11] = np.float64(0.5)
a[12] = np.asfortranarray(np.arange(6, dtype='>f4').reshape(2, 3))
a[13] = np.zeros(0)
a[14] = shared
a[15] = shared
a[16] = np.array([True, False])
a[17] = np.int32(-3)
f = np.asfortranarray(np.array([[1, 2, 3], [4, 5, 6]], dtype=object))
for name, arr in (('items', a), ('fortran', f)):
    for p in range(0, pickle.HIGHEST_PROTOCOL + 1):
        with open('%s/%s_p%d.npy' % (out, name, p), 'wb') as fh:
            np.lib.format.write_array_header_1_0(fh, np.lib.format.header_data_from_array_1_0(arr))
            pickle.dump(arr, fh, protocol=p)
np.save(out + '/items_npsave.npy', a, allow_pickle=True)
with open(out + '/items_v2.npy', 'wb') as fh:
    np.lib.format.write_array(fh, a, version=(2, 0))
with open(out + '/max_protocol.txt', 'w') as fh:
    fh.write(str(pickle.HIGHEST_PROTOCOL))
)PY";

void check_items(const NpyArray& a) {
  ASSERT_EQ(a.kind, NpyArray::Kind::kObject);
  ASSERT_EQ(a.objects.size(), 18u);
  const auto& o = a.objects;
  ASSERT_EQ(o[0]->type, PyValue::Type::kList);
  EXPECT_EQ(o[0]->items[1]->items[1]->integer, 2);
  ASSERT_EQ(o[1]->type, PyValue::Type::kTuple);
  EXPECT_EQ(o[1]->items[1]->integer, -4);
  ASSERT_EQ(o[2]->type, PyValue::Type::kArray);
  EXPECT_EQ(o[2]->array->shape, (std::vector<std::size_t>{2}));
  EXPECT_EQ(o[2]->array->as_int64(0), 5);
  EXPECT_EQ(o[2]->array->as_int64(1), 4);
  EXPECT_EQ(o[3]->integer, 1ll << 40);
  EXPECT_EQ(o[4]->integer, -(1ll << 62));
  EXPECT_EQ(o[5]->number, 1.25);
  EXPECT_EQ(o[6]->type, PyValue::Type::kString);
  EXPECT_EQ(o[6]->text, "h\xc3\xa9\n\\ \xe2\x82\xac\r\0"s);
  EXPECT_EQ(o[7]->type, PyValue::Type::kBytes);
  EXPECT_EQ(o[7]->text, "\x00\xff\n\\"s);
  EXPECT_EQ(o[8]->type, PyValue::Type::kNone);
  EXPECT_EQ(o[9]->type, PyValue::Type::kBool);
  EXPECT_TRUE(o[9]->boolean);
  ASSERT_EQ(o[10]->type, PyValue::Type::kDict);
  EXPECT_EQ(o[10]->items[0]->text, "k");
  EXPECT_EQ(o[10]->items[1]->integer, 7);
  EXPECT_EQ(o[11]->to_double(), 0.5);
  ASSERT_EQ(o[12]->type, PyValue::Type::kArray);
  EXPECT_EQ(o[12]->array->shape, (std::vector<std::size_t>{2, 3}));
  EXPECT_EQ(o[12]->array->to_doubles(), (std::vector<double>{0, 1, 2, 3, 4, 5}));
  ASSERT_EQ(o[13]->type, PyValue::Type::kArray);
  EXPECT_EQ(o[13]->array->size(), 0u);
  EXPECT_EQ(o[14]->items[1]->integer, 8);
  EXPECT_EQ(o[15]->items[0]->integer, 9);
  EXPECT_EQ(o[16]->array->kind, NpyArray::Kind::kBool);
  EXPECT_EQ(o[16]->array->to_doubles(), (std::vector<double>{1, 0}));
  EXPECT_EQ(o[17]->to_double(), -3.0);
}

TEST(PickleNumpyFixtures, ObjectArraysInEveryProtocol) {
  if (!python_available("numpy")) GTEST_SKIP() << kPython << " with numpy not found; skipping";
  TempDir dir;
  const fs::path script = dir.path() / "make.py";
  std::ofstream(script) << kObjectScript;
  ASSERT_EQ(std::system((std::string(kPython) + " '" + script.string() + "' '" + dir.path().string() + "'").c_str()),
            0);
  int max_protocol = 0;
  std::ifstream(dir.path() / "max_protocol.txt") >> max_protocol;
  EXPECT_GE(max_protocol, 4);
  for (int p = 0; p <= max_protocol; ++p) {
    SCOPED_TRACE("protocol " + std::to_string(p));
    check_items(read_npy(dir.path() / ("items_p" + std::to_string(p) + ".npy")));
    const NpyArray f = read_npy(dir.path() / ("fortran_p" + std::to_string(p) + ".npy"));
    ASSERT_EQ(f.shape, (std::vector<std::size_t>{2, 3}));
    ASSERT_EQ(f.objects.size(), 6u);
    for (std::size_t i = 0; i < 6; ++i) EXPECT_EQ(f.objects[i]->integer, static_cast<std::int64_t>(i + 1));
  }
  SCOPED_TRACE("np.save and a v2 header");
  check_items(read_npy(dir.path() / "items_npsave.npy"));
  check_items(read_npy(dir.path() / "items_v2.npy"));
}

// ---- the VPR-Bench authors' precomputed files (Python 2 pickles) ----

std::vector<std::int64_t> top1_column(const fs::path& csv) {
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);
  std::vector<std::int64_t> out;
  while (std::getline(in, line)) {
    std::stringstream row(line);
    std::string q, ref;
    std::getline(row, q, ',');
    std::getline(row, ref, ',');
    out.push_back(std::stoll(ref));
  }
  return out;
}

TEST(PicklePrecomputed, AllTenCorridorFilesMatchTheirPlainRenderings) {
  VPRBENCH_REQUIRE_SHARED(root, "reference_outputs/vprbench_precomputed/corridor");
  int checked = 0;
  for (const char* method : {"AMOSNet", "AlexNet_VPR", "CALC", "CoHOG", "HOG", "HybridNet", "NetVLAD", "RegionVLAD",
                             "ap-gem-r101", "denseVLAD"}) {
    SCOPED_TRACE(method);
    const fs::path dir = root / method;
    const NpyArray a = read_npy(dir / "precomputed_data_corrected.npy");
    ASSERT_EQ(a.kind, NpyArray::Kind::kObject);
    ASSERT_EQ(a.objects.size(), 6u);
    const auto& scores = a.objects[3];
    ASSERT_EQ(scores->type, PyValue::Type::kArray);
    const NpyArray plain = read_npy(dir / "similarity.npy", /*allow_objects=*/false);
    ASSERT_EQ(scores->array->shape, plain.shape);
    ASSERT_EQ(plain.shape, (std::vector<std::size_t>{111, 111}));
    const auto ours = scores->array->to_doubles();
    const auto theirs = plain.to_doubles();
    EXPECT_EQ(std::memcmp(ours.data(), theirs.data(), ours.size() * sizeof(double)), 0) << "not bit for bit";
    // Item 1 (top-1 ref per query) against top1.csv, read independently.
    const auto& top1 = a.objects[1];
    ASSERT_EQ(top1->type, PyValue::Type::kArray);
    const auto expected_top1 = top1_column(dir / "top1.csv");
    ASSERT_EQ(top1->array->size(), expected_top1.size());
    for (std::size_t q = 0; q < expected_top1.size(); ++q) EXPECT_EQ(top1->array->as_int64(q), expected_top1[q]);
    EXPECT_GT(a.objects[4]->to_double(), 0.0);
    EXPECT_GT(a.objects[5]->to_double(), 0.0);
    const bool external = std::string(method) == "denseVLAD" || std::string(method) == "ap-gem-r101";
    EXPECT_EQ(a.objects[0]->array->kind, external ? NpyArray::Kind::kFloat : NpyArray::Kind::kInt);
    if (external) {
      EXPECT_EQ(a.objects[4]->to_double(), 1.33);
      EXPECT_EQ(a.objects[5]->to_double(), 7e-05);
    }
    if (std::string(method) == "CoHOG") {
      EXPECT_EQ(scores->array->descr, "<f4");
    }
    ++checked;
  }
  EXPECT_EQ(checked, 10);
}

}  // namespace
}  // namespace vprbench

namespace vprbench {
namespace {

TEST(PicklePrecomputed, TruncatedCopiesFailWithOneLineErrors) {
  VPRBENCH_REQUIRE_SHARED(file, "reference_outputs/vprbench_precomputed/corridor/HOG/precomputed_data_corrected.npy");
  std::ifstream in(file, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  TempDir dir;
  // Cut inside the header, inside the pickle's opening, inside the score matrix's raw bytes, before STOP.
  for (const std::size_t cut : {std::size_t{40}, std::size_t{200}, bytes.size() / 2, bytes.size() - 1}) {
    SCOPED_TRACE(cut);
    const fs::path copy = dir.path() / "cut.npy";
    std::ofstream(copy, std::ios::binary | std::ios::trunc) << bytes.substr(0, cut);
    try {
      read_npy(copy);
      ADD_FAILURE() << "expected an error";
    } catch (const Error& e) {
      const std::string msg = e.what();
      EXPECT_EQ(msg.rfind(copy.string() + ": ", 0), 0u) << msg;
      EXPECT_NE(msg.find("truncated"), std::string::npos) << msg;
      EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
    }
  }
}

}  // namespace
}  // namespace vprbench
