// NPY reader: real numpy-written fixtures (generated at test time by /usr/bin/python3 + numpy, with values
// the test knows: arange), hand-built byte strings for malformed input, and write_npy read back by numpy.
#include "vprbench/io/npy.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>

#include "vprbench/core/error.h"
#include "vprbench/testing/test_support.h"

namespace vprbench {
namespace {

namespace fs = std::filesystem;
using vprbench::testing::TempDir;

constexpr const char* kPython = "/usr/bin/python3";

bool python_with_numpy() {
  static const bool ok =
      fs::exists(kPython) && std::system((std::string(kPython) + " -c 'import numpy' >/dev/null 2>&1").c_str()) == 0;
  return ok;
}

// Runs `script` with the output folder as argv[1].
void run_python(const std::string& script, const fs::path& dir) {
  const fs::path file = dir / "make_fixtures.py";
  std::ofstream(file) << script;
  const std::string cmd = std::string(kPython) + " '" + file.string() + "' '" + dir.string() + "'";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
}

#define REQUIRE_NUMPY() \
  if (!python_with_numpy()) GTEST_SKIP() << kPython << " with numpy not found; skipping numpy-generated fixtures"

std::vector<std::uint8_t> npy_bytes(const std::string& header, const std::string& payload, int major = 1) {
  std::string out("\x93NUMPY", 6);
  out.push_back(static_cast<char>(major));
  out.push_back('\0');
  const std::size_t n = header.size();
  out.push_back(static_cast<char>(n & 0xff));
  out.push_back(static_cast<char>((n >> 8) & 0xff));
  if (major >= 2) {
    out.push_back(static_cast<char>((n >> 16) & 0xff));
    out.push_back(static_cast<char>((n >> 24) & 0xff));
  }
  out += header + payload;
  return std::vector<std::uint8_t>(out.begin(), out.end());
}

std::string error_of(const std::vector<std::uint8_t>& bytes, bool allow_objects = true) {
  try {
    parse_npy(bytes, "x.npy", allow_objects);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

const char* kNumericScript = R"PY(
import sys, os, numpy as np
out = sys.argv[1]
base = np.arange(12).reshape(3, 4)
for name, dt in [('bool', '|b1'), ('int8', '|i1'), ('uint8', '|u1'), ('int16', '<i2'), ('uint16', '<u2'),
                 ('int32', '<i4'), ('uint32', '<u4'), ('int64', '<i8'), ('uint64', '<u8'), ('float32', '<f4'),
                 ('float64', '<f8'), ('be_uint16', '>u2'), ('be_int32', '>i4'), ('be_int64', '>i8'),
                 ('be_float32', '>f4'), ('be_float64', '>f8')]:
    a = (base % 2 == 1) if dt == '|b1' else base.astype(dt)
    np.save(os.path.join(out, name + '.npy'), a)
np.save(out + '/fortran_f8.npy', np.asfortranarray(base.astype('<f8')))
np.save(out + '/fortran_3d.npy', np.asfortranarray(np.arange(24).reshape(2, 3, 4).astype('<i2')))
np.save(out + '/be_fortran.npy', np.asfortranarray(base.astype('>f4')))
for v in (2, 3):
    with open(out + '/v%d.npy' % v, 'wb') as f:
        np.lib.format.write_array(f, base.astype('<f8'), version=(v, 0))
np.save(out + '/scalar.npy', np.float64(2.5))
np.save(out + '/empty.npy', np.zeros((0, 3)))
np.save(out + '/vector.npy', np.arange(5, dtype='<i8'))
np.save(out + '/strings.npy', np.array([b'ab', b'cde']))
np.save(out + '/unicode.npy', np.array(['ab', 'c']))
np.save(out + '/complex.npy', np.array([1 + 2j, -3.5j]))
np.save(out + '/half.npy', np.zeros(2, dtype='<f2'))
every_half = np.arange(65536, dtype='<u2').view('<f2')
np.save(out + '/half_all.npy', every_half)
np.save(out + '/half_all_be.npy', every_half.astype('>f2'))
with np.errstate(invalid='ignore'):
    np.save(out + '/half_all_as_f4.npy', every_half.astype('<f4'))
np.save(out + '/structured.npy', np.zeros(2, dtype=[('a', '<i4')]))
np.save(out + '/datetime.npy', np.zeros(2, dtype='M8[s]'))
np.save(out + '/object.npy', np.array([1, [2]], dtype=object), allow_pickle=True)
)PY";

class NpyNumpyFixtures : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    if (!python_with_numpy()) return;
    dir_ = new TempDir();
    run_python(kNumericScript, dir_->path());
  }
  static void TearDownTestSuite() {
    delete dir_;
    dir_ = nullptr;
  }
  void SetUp() override { REQUIRE_NUMPY(); }
  static fs::path file(const std::string& name) { return dir_->path() / name; }
  static TempDir* dir_;
};
TempDir* NpyNumpyFixtures::dir_ = nullptr;

TEST_F(NpyNumpyFixtures, EveryIntegerAndFloatDtypeReadsArangeInCOrder) {
  for (const char* name : {"int8", "uint8", "int16", "uint16", "int32", "uint32", "int64", "uint64", "float32",
                           "float64", "be_uint16", "be_int32", "be_int64", "be_float32", "be_float64"}) {
    SCOPED_TRACE(name);
    const NpyArray a = read_npy(file(std::string(name) + ".npy"));
    ASSERT_EQ(a.shape, (std::vector<std::size_t>{3, 4}));
    ASSERT_EQ(a.size(), 12u);
    for (std::size_t i = 0; i < 12; ++i) {
      EXPECT_EQ(a.as_double(i), static_cast<double>(i));
      EXPECT_EQ(a.as_int64(i), static_cast<std::int64_t>(i));
    }
    // Data is in host byte order after reading, whatever the file said.
    EXPECT_EQ(a.descr[0] == '>', false) << a.descr;
  }
}

TEST_F(NpyNumpyFixtures, BigEndianBytesAreSwappedToHostOrder) {
  const NpyArray a = read_npy(file("be_uint16.npy"));
  EXPECT_EQ(a.kind, NpyArray::Kind::kUInt);
  EXPECT_EQ(a.item_size, 2u);
  std::uint16_t v;
  std::memcpy(&v, a.data.data() + 2 * 7, 2);
  EXPECT_EQ(v, 7);
  const NpyArray f = read_npy(file("be_float64.npy"));
  double d;
  std::memcpy(&d, f.data.data() + 8 * 11, 8);
  EXPECT_EQ(d, 11.0);
}

TEST_F(NpyNumpyFixtures, BoolArray) {
  const NpyArray a = read_npy(file("bool.npy"));
  EXPECT_EQ(a.kind, NpyArray::Kind::kBool);
  for (std::size_t i = 0; i < 12; ++i) EXPECT_EQ(a.as_double(i), i % 2 == 1 ? 1.0 : 0.0);
}

TEST_F(NpyNumpyFixtures, FortranOrderIsTransposedToCOrder) {
  for (const char* name : {"fortran_f8.npy", "be_fortran.npy"}) {
    SCOPED_TRACE(name);
    const NpyArray a = read_npy(file(name));
    ASSERT_EQ(a.shape, (std::vector<std::size_t>{3, 4}));
    EXPECT_FALSE(a.fortran_order);
    for (std::size_t i = 0; i < 12; ++i) EXPECT_EQ(a.as_double(i), static_cast<double>(i));
  }
  const NpyArray a = read_npy(file("fortran_3d.npy"));
  ASSERT_EQ(a.shape, (std::vector<std::size_t>{2, 3, 4}));
  for (std::size_t i = 0; i < 24; ++i) EXPECT_EQ(a.as_int64(i), static_cast<std::int64_t>(i));
}

// The descriptor reader (one read for float32, read_npy otherwise) gives numpy's values in C order for every float
// width, byte order and layout, and says "not float" (without values) for integers and 1-d arrays.
TEST_F(NpyNumpyFixtures, FloatMatrixReaderGivesArangeForEveryFloatLayout) {
  for (const char* name : {"float32.npy", "float64.npy", "be_float32.npy", "be_float64.npy", "fortran_f8.npy",
                           "be_fortran.npy", "v2.npy", "v3.npy"}) {
    SCOPED_TRACE(name);
    const NpyFloatMatrix m = read_npy_float_matrix(file(name));
    ASSERT_TRUE(m.is_float);
    ASSERT_EQ(m.shape, (std::vector<std::size_t>{3, 4}));
    ASSERT_EQ(m.values.size(), 12u);
    for (std::size_t i = 0; i < 12; ++i) EXPECT_EQ(m.values[i], static_cast<float>(i));
  }
  EXPECT_EQ(read_npy_float_matrix(file("float32.npy")).descr, "<f4");
  EXPECT_EQ(read_npy_float_matrix(file("float64.npy")).item_size, 8u);
  const NpyFloatMatrix ints = read_npy_float_matrix(file("int32.npy"));
  EXPECT_FALSE(ints.is_float);
  EXPECT_TRUE(ints.values.empty());
  EXPECT_EQ(read_npy_float_matrix(file("vector.npy")).shape, (std::vector<std::size_t>{5}));
}

TEST(NpyFloatMatrix, TruncatedPayloadAndMissingFileAreOneLine) {
  TempDir dir;
  const std::vector<float> values = {1, 2, 3, 4, 5, 6};
  write_npy(dir.path() / "m.npy", values.data(), {2, 3});
  std::ifstream in(dir.path() / "m.npy", std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  bytes.resize(bytes.size() - 4);
  std::ofstream(dir.path() / "short.npy", std::ios::binary) << bytes;
  const std::string e = testing::error_of([&] { read_npy_float_matrix(dir.path() / "short.npy"); });
  EXPECT_NE(e.find("short.npy: truncated npy data: 20 bytes, shape needs 24"), std::string::npos) << e;
  const std::string missing = testing::error_of([&] { read_npy_float_matrix(dir.path() / "none.npy"); });
  EXPECT_NE(missing.find("none.npy: file does not exist"), std::string::npos) << missing;
  const NpyFloatMatrix m = read_npy_float_matrix(dir.path() / "m.npy");
  EXPECT_EQ(m.values, values);
}

TEST_F(NpyNumpyFixtures, Version2And3Headers) {
  for (const char* name : {"v2.npy", "v3.npy"}) {
    SCOPED_TRACE(name);
    const NpyArray a = read_npy(file(name));
    ASSERT_EQ(a.shape, (std::vector<std::size_t>{3, 4}));
    EXPECT_EQ(a.as_double(5), 5.0);
  }
}

TEST_F(NpyNumpyFixtures, ScalarEmptyAndVectorShapes) {
  const NpyArray s = read_npy(file("scalar.npy"));
  EXPECT_TRUE(s.shape.empty());
  EXPECT_EQ(s.size(), 1u);
  EXPECT_EQ(s.as_double(0), 2.5);
  const NpyArray e = read_npy(file("empty.npy"));
  EXPECT_EQ(e.shape, (std::vector<std::size_t>{0, 3}));
  EXPECT_EQ(e.size(), 0u);
  const NpyArray v = read_npy(file("vector.npy"));
  EXPECT_EQ(v.shape, (std::vector<std::size_t>{5}));
  EXPECT_EQ(v.as_int64(4), 4);
}

TEST_F(NpyNumpyFixtures, StringAndComplexAreStoredButNotNumeric) {
  const NpyArray s = read_npy(file("strings.npy"));
  EXPECT_EQ(s.kind, NpyArray::Kind::kString);
  EXPECT_EQ(s.item_size, 3u);
  EXPECT_EQ(std::string(s.data.begin(), s.data.end()), std::string("ab\0cde", 6));
  EXPECT_THROW(s.as_double(0), Error);
  const NpyArray u = read_npy(file("unicode.npy"));
  EXPECT_EQ(u.kind, NpyArray::Kind::kString);
  EXPECT_EQ(u.item_size, 8u);  // '<U2': two UCS-4 characters
  EXPECT_EQ(u.data[0], 'a');
  const NpyArray c = read_npy(file("complex.npy"));
  EXPECT_EQ(c.kind, NpyArray::Kind::kComplex);
  double parts[4];
  std::memcpy(parts, c.data.data(), 32);
  EXPECT_EQ(parts[0], 1.0);
  EXPECT_EQ(parts[1], 2.0);
  EXPECT_EQ(parts[3], -3.5);
  EXPECT_THROW(c.to_doubles(), Error);
}

// numpy's own float16 -> float32 for every one of the 65536 halves, both byte orders: the same float, bit for
// bit, except that a NaN need only stay a NaN of the same sign (hardware conversions may quiet a payload).
TEST_F(NpyNumpyFixtures, Float16MatchesNumpysConversionForEveryHalf) {
  const std::vector<float> expected = read_npy(file("half_all_as_f4.npy")).to_floats();
  ASSERT_EQ(expected.size(), 65536u);
  for (const char* name : {"half_all.npy", "half_all_be.npy"}) {
    SCOPED_TRACE(name);
    const NpyArray a = read_npy(file(name));
    EXPECT_EQ(a.kind, NpyArray::Kind::kFloat);
    EXPECT_EQ(a.item_size, 2u);
    const std::vector<float> got = a.to_floats();
    ASSERT_EQ(got.size(), expected.size());
    int mismatches = 0;
    for (std::size_t i = 0; i < got.size(); ++i) {
      const bool same = std::isnan(expected[i])
                            ? std::isnan(got[i]) && std::signbit(got[i]) == std::signbit(expected[i])
                            : std::bit_cast<std::uint32_t>(got[i]) == std::bit_cast<std::uint32_t>(expected[i]);
      if (!same && ++mismatches <= 5)
        ADD_FAILURE() << "half 0x" << std::hex << i << ": " << got[i] << " vs " << expected[i];
    }
    EXPECT_EQ(mismatches, 0);
  }
}

TEST_F(NpyNumpyFixtures, UnsupportedDtypesAreRefusedByName) {
  for (const char* name : {"structured.npy", "datetime.npy"}) {
    SCOPED_TRACE(name);
    try {
      read_npy(file(name));
      FAIL() << "expected an error";
    } catch (const Error& e) {
      const std::string msg = e.what();
      EXPECT_NE(msg.find(name), std::string::npos) << msg;
      EXPECT_TRUE(msg.find("unsupported dtype") != std::string::npos || msg.find("structured") != std::string::npos)
          << msg;
      EXPECT_EQ(msg.find('\n'), std::string::npos);
    }
  }
}

TEST_F(NpyNumpyFixtures, ObjectArrayWhereNumericExpected) {
  try {
    read_npy(file("object.npy"), /*allow_objects=*/false);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("object array"), std::string::npos) << e.what();
  }
}

TEST_F(NpyNumpyFixtures, WriteNpyIsReadBackByNumpy) {
  const float f[6] = {0, 1, 2, 3, 4, 5.5f};
  const double d[3] = {-1, 0.25, 1e300};
  write_npy(file("ours_f4.npy"), f, {2, 3});
  write_npy(file("ours_f8.npy"), d, {3});
  const std::string check = std::string(kPython) + " -c \"import numpy as np, sys; d='" + dir_->path().string() +
                            "'; a=np.load(d+'/ours_f4.npy'); b=np.load(d+'/ours_f8.npy'); "
                            "sys.exit(0 if a.dtype=='<f4' and a.shape==(2,3) and a[1,2]==5.5 and b.shape==(3,) "
                            "and b[2]==1e300 and b[1]==0.25 else 1)\"";
  EXPECT_EQ(std::system(check.c_str()), 0);
  const NpyArray back = read_npy(file("ours_f4.npy"));
  EXPECT_EQ(back.shape, (std::vector<std::size_t>{2, 3}));
  EXPECT_EQ(back.to_floats()[5], 5.5f);
}

// ---- hand-built malformed input ----

const std::string kHeaderF8 = "{'descr': '<f8', 'fortran_order': False, 'shape': (2,), }\n";

TEST(NpyMalformed, HandBuiltHeaderParses) {
  std::string payload(16, '\0');
  const double two[2] = {1.5, -2.0};
  std::memcpy(payload.data(), two, 16);
  const NpyArray a = parse_npy(npy_bytes(kHeaderF8, payload), "x.npy");
  EXPECT_EQ(a.to_doubles(), (std::vector<double>{1.5, -2.0}));
  // Python 2 numpy wrote longs in the shape: (2L,).
  const NpyArray b =
      parse_npy(npy_bytes("{'descr': '<f8', 'fortran_order': False, 'shape': (2L,), }", payload), "x.npy");
  EXPECT_EQ(b.shape, (std::vector<std::size_t>{2}));
  const NpyArray c = parse_npy(npy_bytes(kHeaderF8, payload, 2), "x.npy");
  EXPECT_EQ(c.size(), 2u);
}

TEST(NpyMalformed, WrongMagic) {
  auto bytes = npy_bytes(kHeaderF8, std::string(16, '\0'));
  bytes[1] = 'X';
  EXPECT_NE(error_of(bytes).find("x.npy: not an npy file (bad magic)"), std::string::npos);
  EXPECT_NE(error_of({}).find("bad magic"), std::string::npos);
  EXPECT_NE(error_of({'P', 'K', 3, 4}).find("bad magic"), std::string::npos);
}

TEST(NpyMalformed, TruncatedHeaderAndData) {
  const auto full = npy_bytes(kHeaderF8, std::string(16, '\0'));
  for (std::size_t cut : {7u, 9u, 20u}) {
    std::vector<std::uint8_t> bytes(full.begin(), full.begin() + cut);
    EXPECT_NE(error_of(bytes).find("truncated npy header"), std::string::npos) << cut << ": " << error_of(bytes);
  }
  std::vector<std::uint8_t> short_data(full.begin(), full.end() - 1);
  EXPECT_NE(error_of(short_data).find("truncated npy data: 15 bytes, shape needs 16"), std::string::npos)
      << error_of(short_data);
}

TEST(NpyMalformed, BadHeaders) {
  const std::pair<const char*, const char*> cases[] = {
      {"{'descr': '<f8', 'shape': (2,), }", "missing 'fortran_order'"},
      {"{'descr': '<f8', 'fortran_order': Maybe, 'shape': (2,), }", "neither True nor False"},
      {"{'descr': '<f8', 'fortran_order': False, 'shape': 2, }", "not a tuple"},
      {"{'descr': '<f8', 'fortran_order': False, 'shape': (2), }", "not a tuple"},
      {"{'descr': '<f8', 'fortran_order': False, 'shape': (-2,), }", "non-negative"},
      {"{'descr': '<f8', 'fortran_order': False, 'shape': (2,), 'extra': 1}", "unexpected key"},
      {"['descr', '<f8']", "expected '{'"},
      {"{'descr': '<f8', 'fortran_order': False, 'shape': (2,)", "expected ',' or '}'"},
      {"{'descr': [('a', '<i4')], 'fortran_order': False, 'shape': (2,), }", "structured"},
      {"{'descr': '<f8', 'fortran_order': False, 'shape': (99999999999999999999999,), }", "too large"},
  };
  for (const auto& [header, expected] : cases) {
    const std::string msg = error_of(npy_bytes(header, std::string(16, '\0')));
    EXPECT_NE(msg.find("malformed npy header"), std::string::npos) << header << " -> " << msg;
    EXPECT_NE(msg.find(expected), std::string::npos) << header << " -> " << msg;
  }
}

TEST(NpyMalformed, UnsupportedVersionAndDtypes) {
  EXPECT_NE(error_of(npy_bytes(kHeaderF8, std::string(16, '\0'), 4)).find("unsupported npy format version 4"),
            std::string::npos);
  for (const char* descr : {"<f16", "<V8", "<M8[s]", "xf8", "<i3", "|b2", "<", "|f8", "|f2"}) {
    const std::string header = std::string("{'descr': '") + descr + "', 'fortran_order': False, 'shape': (1,), }";
    const std::string msg = error_of(npy_bytes(header, std::string(16, '\0')));
    EXPECT_NE(msg.find("unsupported dtype"), std::string::npos) << descr << " -> " << msg;
  }
}

// Every half, decoded by an independent formula (sign * mantissa * 2^exponent in doubles), so this runs
// without numpy: normals, subnormals, signed zeros, infinities, and NaNs that keep their sign and payload.
TEST(NpyFloat16, EveryHalfWidensExactly) {
  std::vector<std::uint16_t> halves(65536);
  for (std::size_t i = 0; i < halves.size(); ++i) halves[i] = static_cast<std::uint16_t>(i);
  std::string little(reinterpret_cast<const char*>(halves.data()), halves.size() * 2), big = little;
  for (std::size_t i = 0; i < big.size(); i += 2) std::swap(big[i], big[i + 1]);
  for (const auto& [descr, payload] : {std::pair<std::string, std::string>{"<f2", little}, {">f2", big}}) {
    SCOPED_TRACE(descr);
    const std::string header = "{'descr': '" + descr + "', 'fortran_order': False, 'shape': (65536,), }\n";
    const NpyArray a = parse_npy(npy_bytes(header, payload), "half.npy");
    const std::vector<float> floats = a.to_floats();
    int mismatches = 0;
    for (std::uint32_t h = 0; h < 65536; ++h) {
      const int sign = (h & 0x8000) ? -1 : 1;
      const int exponent = static_cast<int>((h >> 10) & 0x1f);
      const int mantissa = static_cast<int>(h & 0x3ff);
      const double got = a.as_double(h);
      bool same;
      if (exponent == 31 && mantissa != 0) {
        // NaN: quiet or signalling, its sign and payload bits carried into the float's top mantissa bits.
        const std::uint32_t bits = std::bit_cast<std::uint32_t>(floats[h]);
        same = std::isnan(got) && (bits >> 31) == (h >> 15) && ((bits >> 13) & 0x1ff) == (h & 0x1ff);
      } else {
        const double want = exponent == 31  ? sign * HUGE_VAL
                            : exponent == 0 ? sign * std::ldexp(mantissa, -24)
                                            : sign * std::ldexp(1024 + mantissa, exponent - 25);
        same = got == want && std::signbit(got) == std::signbit(want) && static_cast<double>(floats[h]) == want;
      }
      if (!same && ++mismatches <= 5) ADD_FAILURE() << "half 0x" << std::hex << h << " read as " << got;
    }
    EXPECT_EQ(mismatches, 0);
  }
  // Spot checks a reader can see at a glance: the smallest subnormal, the largest normal, -0.
  const std::uint16_t spot[3] = {0x0001, 0x7bff, 0x8000};
  const NpyArray s = parse_npy(npy_bytes("{'descr': '<f2', 'fortran_order': False, 'shape': (3,), }\n",
                                         std::string(reinterpret_cast<const char*>(spot), sizeof(spot))),
                               "spot.npy");
  EXPECT_EQ(s.as_double(0), std::ldexp(1.0, -24));
  EXPECT_EQ(s.as_double(1), 65504.0);
  EXPECT_TRUE(s.as_double(2) == 0.0 && std::signbit(s.as_double(2)));
}

TEST(NpyMalformed, HugeShapeDoesNotAllocate) {
  const std::string header = "{'descr': '<f8', 'fortran_order': False, 'shape': (4294967296, 4294967296), }";
  const std::string msg = error_of(npy_bytes(header, std::string(16, '\0')));
  EXPECT_TRUE(msg.find("too large") != std::string::npos || msg.find("truncated") != std::string::npos) << msg;
}

TEST(NpyMalformed, ControlBytesInHeaderStayOnOneLine) {
  const std::string header = "{'descr': '<f8', 'fortran_order': False, 'shape': (1,), 'x\n\x01': 1}";
  const std::string msg = error_of(npy_bytes(header, std::string(8, '\0')));
  EXPECT_NE(msg.find("malformed npy header"), std::string::npos);
  EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
}

TEST(NpyFiles, MissingFileAndFolder) {
  TempDir dir;
  try {
    read_npy(dir.path() / "nope.npy");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("nope.npy: file does not exist"), std::string::npos) << e.what();
  }
  EXPECT_THROW(read_npy(dir.path()), Error);
}

TEST(NpyArrayAccess, AsInt64RefusesNonIntegralFloatsAndOutOfRange) {
  NpyArray a = npy_array_of_dtype("<f8", "t");
  const double v[2] = {3.0, 2.5};
  std::vector<std::uint8_t> raw(16);
  std::memcpy(raw.data(), v, 16);
  set_npy_payload(a, {2}, false, raw, "t");
  EXPECT_EQ(a.as_int64(0), 3);
  EXPECT_THROW(a.as_int64(1), Error);
  EXPECT_THROW(a.as_double(2), Error);
}

}  // namespace
}  // namespace vprbench
