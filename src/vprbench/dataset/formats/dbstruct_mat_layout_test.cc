// The dbStruct .mat layout (Pittsburgh / Tokyo 24/7): files written here by /usr/bin/python3 with
// scipy.io.savemat (MAT v5) and h5py (MAT v7.3, HDF5 with MATLAB's attributes and 512-byte header) load to
// the ground truth worked out by hand below; bad files give one line naming the file and the field.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>

#include "vprbench/core/error.h"
#include "vprbench/dataset/dataset.h"
#include "vprbench/dataset/dataset_layouts.h"
#include "vprbench/testing/blank_png.h"
#include "vprbench/testing/cli_support.h"
#include "vprbench/testing/test_support.h"

namespace vprbench {
namespace {

namespace fs = std::filesystem;
using testing::error_of;
using testing::TempDir;

// Six refs and four queries around a Pittsburgh-like UTM origin (585000 E, 4477000 N). Offsets in metres:
//   refs    d0 (0,0)  d1 (20,0)  d2 (0,24.9)  d3 (30,0)  d4 (100,100)  d5 (0,-25)
//   queries q0 (0,0)  q1 (100,90)  q2 (1000,1000)  q3 (25,0)
// Within 25 m (<=; integers, so 25 is exact in double): q0 -> d0 d1 d2 d5 (d3 is 30 away); q1 -> d4 (10);
// q2 -> none (a new place); q3 -> d0 (25) d1 (5) d3 (5), not d2 (sqrt(625+620) = 35.3) nor d5 (35.4).
// Within 10 m: q0 -> d0; q1 -> d4 (exactly 10); q2 -> none; q3 -> d1 d3.
const std::vector<std::vector<int>> kWithin25 = {{0, 1, 2, 5}, {4}, {}, {0, 1, 3}};
const std::vector<std::vector<int>> kWithin10 = {{0}, {4}, {}, {1, 3}};

constexpr const char* kDbStructWriter = R"PY(
import sys, os, numpy as np, scipy.io
out, kind = sys.argv[1], sys.argv[2]
E, N = 585000.0, 4477000.0
db = ['000/d0.png', '000/d1.png', '001/d2.png', '001/d3.png', '002/d4.png', '002/d5.png']
q = ['q/q0.png', 'q/q1.png', 'q/q2.png', 'q/q3.png']
utmDb = np.array([[E+0, E+20, E+0, E+30, E+100, E+0], [N+0, N+0, N+24.9, N+0, N+100, N-25]])
utmQ = np.array([[E+0, E+100, E+1000, E+25], [N+0, N+90, N+1000, N+0]])
def fields():
    return [('whichSet', 'test'), ('dbImage', db), ('utmDb', utmDb), ('qImage', q), ('utmQ', utmQ),
            ('numImages', float(len(db))), ('numQueries', float(len(q))), ('posDistThr', 25.0),
            ('posDistSqThr', 625.0), ('nonTrivPosDistSqThr', 100.0)]
variants = {
    'good': fields(),
    'no_utmq': [f for f in fields() if f[0] != 'utmQ'],
    'no_posdist': [f for f in fields() if f[0] != 'posDistThr'],
    'bad_shape': [(k, np.vstack([v, v[:1]]) if k == 'utmDb' else v) for k, v in fields()],
    'bad_count': [(k, 7.0 if k == 'numImages' else v) for k, v in fields()],
    'numeric_names': [(k, np.arange(6.0) if k == 'dbImage' else v) for k, v in fields()],
    'escaping_name': [(k, v[:2] + ['../../etc/d2.png'] + v[3:] if k == 'dbImage' else v) for k, v in fields()],
}
def cell(names):
    c = np.empty((len(names), 1), dtype=object)
    for i, n in enumerate(names): c[i, 0] = n
    return c
def v5(path, items, var='dbStruct'):
    s = {k: (cell(v) if isinstance(v, list) else v) for k, v in items}
    scipy.io.savemat(path, {var: s})
def v73(path, items, var='dbStruct'):
    import h5py
    f = h5py.File(path, 'w', userblock_size=512)
    # MATLAB writes MATLAB_class as a NUL-terminated fixed string (libmatio reads it so) and lists a
    # struct's fields in MATLAB_fields; cells hold references into #refs#.
    def mclass(obj, c):
        tid = h5py.h5t.C_S1.copy(); tid.set_size(len(c)); tid.set_strpad(h5py.h5t.STR_NULLTERM)
        aid = h5py.h5a.create(obj.id, b'MATLAB_class', tid, h5py.h5s.create(h5py.h5s.SCALAR))
        aid.write(np.array(c.encode(), dtype='S%d' % len(c)), mtype=tid)
    refs = f.create_group('#refs#')
    count = [0]
    def char(parent, name, text):
        d = parent.create_dataset(name, data=np.array([[ord(ch)] for ch in text], dtype=np.uint16))
        mclass(d, 'char'); return d
    g = f.create_group(var); mclass(g, 'struct')
    names = np.empty(len(items), dtype=h5py.vlen_dtype(np.dtype('S1')))
    for i, (k, _) in enumerate(items): names[i] = np.frombuffer(k.encode(), dtype='S1')
    g.attrs.create('MATLAB_fields', names)
    for k, v in items:
        if isinstance(v, str):
            char(g, k, v)
        elif isinstance(v, list):
            rs = []
            for n in v:
                count[0] += 1; rs.append(char(refs, 'r%d' % count[0], n).ref)
            d = g.create_dataset(k, data=np.array([rs], dtype=h5py.ref_dtype)); mclass(d, 'cell')
        else:
            d = g.create_dataset(k, data=np.atleast_2d(np.asarray(v, dtype=np.float64)).T); mclass(d, 'double')
    f.close()
    header = b'MATLAB 7.3 MAT-file, Platform: GLNXA64, Created on: Wed Dec 16 10:00:00 2026 HDF5 schema 1.00 .'
    with open(path, 'r+b') as fh: fh.write(header.ljust(116, b' ') + b'\0' * 8 + b'\x00\x02' + b'IM')
write = v5 if kind == 'v5' else v73
if kind == 'v73':
    try:
        import h5py
    except ImportError:
        print('no h5py'); sys.exit(3)
for name, items in variants.items():
    os.makedirs(os.path.join(out, name)); write(os.path.join(out, name, 'pitts_' + name + '.mat'), items)
os.makedirs(os.path.join(out, 'no_dbstruct')); write(os.path.join(out, 'no_dbstruct', 'other.mat'), fields(), 'other')
print('ok')
)PY";

// Writes the variants into `out` as MAT `kind` (v5 or v73); "" when written, else why not (a skip reason).
std::string write_dbstruct_mats(const fs::path& out, const std::string& kind) {
  const fs::path script = out / "write_dbstruct.py";
  std::ofstream(script) << kDbStructWriter;
  const std::string command = "/usr/bin/python3 " + script.string() + " " + out.string() + " " + kind + " > " +
                              (out / "python.log").string() + " 2>&1";
  const int status = std::system(command.c_str());
  if (status == 0) return "";
  std::ifstream log(out / "python.log");
  std::string text((std::istreambuf_iterator<char>(log)), std::istreambuf_iterator<char>());
  return "/usr/bin/python3 could not write MAT " + kind + " files (scipy" + (kind == "v73" ? ", h5py" : "") +
         " needed): " + text;
}

DatasetLoadOptions dbstruct_radius(double metres) {
  DatasetLoadOptions options;
  options.positive_radius_m = metres;
  return options;
}

class DbStructMat : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    const std::string why = write_dbstruct_mats(dir_.path(), GetParam());
    if (!why.empty()) GTEST_SKIP() << why;
  }
  fs::path variant(const std::string& name) const { return dir_.path() / name; }
  fs::path mat(const std::string& name) const {
    return variant(name) / (std::string("pitts_").append(name).append(".mat"));
  }
  TempDir dir_;
};

TEST_P(DbStructMat, GroundTruthEqualsTheHandComputation) {
  EXPECT_EQ(detect_dataset_layout(variant("good")).name, "dbstruct-mat");
  const Dataset dataset = load_dataset(variant("good"));
  EXPECT_EQ(dataset.layout, "dbstruct-mat");
  EXPECT_EQ(dataset.ground_truth.refs, kWithin25);  // posDistThr = 25 from the file
  EXPECT_EQ(dataset.num_refs, 6u);
  EXPECT_EQ(dataset.num_queries, 4u);
  EXPECT_FALSE(dataset.has_images());  // no images beside the .mat: ground truth for precomputed techniques
  EXPECT_EQ(dataset.ground_truth_report.file, mat("good"));

  EXPECT_EQ(load_dataset(variant("good"), dbstruct_radius(10)).ground_truth.refs, kWithin10);
  // Without posDistThr the radius must be given.
  EXPECT_EQ(load_dataset(variant("no_posdist"), dbstruct_radius(25)).ground_truth.refs, kWithin25);
  EXPECT_EQ(error_of([&] { load_dataset(variant("no_posdist")); }),
            mat("no_posdist").string() + ": dbStruct has no field posDistThr (give --positive-radius METRES)");
}

// --soft-radius 36 beyond posDistThr 25: q0 gains d3 (30 m), q3 gains d2 (35.3) and d5 (35.36); q1 and q2 none.
TEST_P(DbStructMat, SoftRadiusAndPositions) {
  DatasetLoadOptions options;
  options.soft_radius_m = 36;
  const Dataset d = load_dataset(variant("good"), options);
  EXPECT_EQ(d.ground_truth.refs, kWithin25);
  EXPECT_EQ(d.ground_truth.soft_refs, (std::vector<std::vector<int>>{{3}, {}, {}, {2, 5}}));
  options.soft_radius_m = 20;
  EXPECT_EQ(error_of([&] { load_dataset(variant("good"), options); }),
            "--soft-radius: 20 m must be more than the positive radius (25 m)");
  ASSERT_TRUE(d.positions);
  ASSERT_EQ(d.positions->refs.size(), 6u);
  ASSERT_EQ(d.positions->queries.size(), 4u);
  EXPECT_DOUBLE_EQ(d.positions->refs[2].utm_east, 585000.0);
  EXPECT_NEAR(d.positions->refs[2].utm_north, 4477024.9, 1e-6);
  EXPECT_DOUBLE_EQ(d.positions->queries[3].utm_east, 585025.0);
  EXPECT_FALSE(d.positions->refs[0].utm_zone);  // a dbStruct gives bare metres
  EXPECT_FALSE(d.positions->refs[0].lat_deg);
}

TEST_P(DbStructMat, ImagesResolveUnderDatabaseAndQueriesFolders) {
  const fs::path dir = variant("good");
  const std::vector<std::string> db = {"000/d0.png", "000/d1.png", "001/d2.png",
                                       "001/d3.png", "002/d4.png", "002/d5.png"};
  for (const auto& name : db) {
    fs::create_directories((dir / "database" / name).parent_path());
    testing::write_blank_png(dir / "database" / name, 4, 4);
  }
  // The queries are missing: a partial copy is an error naming the first missing image.
  EXPECT_EQ(error_of([&] { load_dataset(dir); }),
            (dir / "q/q0.png").string() +
                ": image listed in pitts_good.mat not found (dbImage names are read under "
                "DIR/database/ or DIR, qImage names under DIR/queries/, "
                "DIR/queries_real/ or DIR)");
  for (int i = 0; i < 4; ++i) {
    const fs::path file = dir / "queries_real" / "q" / (std::string("q").append(std::to_string(i)).append(".png"));
    fs::create_directories(file.parent_path());
    testing::write_blank_png(file, 4, 4);
  }
  const Dataset dataset = load_dataset(dir);
  ASSERT_TRUE(dataset.has_images());
  EXPECT_EQ(dataset.ref_images.front(), dir / "database" / "000/d0.png");
  EXPECT_EQ(dataset.ref_images.back(), dir / "database" / "002/d5.png");
  EXPECT_EQ(dataset.query_images[3], dir / "queries_real" / "q/q3.png");
  EXPECT_EQ(dataset.ground_truth.refs, kWithin25);
}

TEST_P(DbStructMat, BadFilesNameTheFileAndTheField) {
  EXPECT_EQ(error_of([&] { load_dataset(variant("no_dbstruct")); }),
            (variant("no_dbstruct") / "other.mat").string() +
                ": has no variable dbStruct (a NetVLAD dbStruct .mat, as Pittsburgh and Tokyo 24/7 ship)");
  EXPECT_EQ(error_of([&] { load_dataset(variant("no_utmq")); }),
            mat("no_utmq").string() + ": dbStruct has no field utmQ");
  EXPECT_EQ(error_of([&] { load_dataset(variant("bad_shape")); }),
            mat("bad_shape").string() +
                ": dbStruct.utmDb is 3 x 6, expected 2 x 6 (easting; northing of each of the 6 dbImage names)");
  EXPECT_EQ(error_of([&] { load_dataset(variant("bad_count")); }),
            mat("bad_count").string() + ": dbStruct.numImages is 7 but dbStruct.dbImage lists 6 images");
  EXPECT_EQ(error_of([&] { load_dataset(variant("numeric_names")); }),
            mat("numeric_names").string() + ": dbStruct.dbImage is not a cell array of image names");
  EXPECT_EQ(error_of([&] { load_dataset(variant("escaping_name")); }),
            mat("escaping_name").string() +
                ": dbStruct.dbImage{3} '../../etc/d2.png' is not a path inside the dataset folder");
}

TEST_P(DbStructMat, EvalReadsItInPlaceWithPrecomputedScores) {
  // Scores best on the diagonal: q0 -> ref 0 (a positive), q1 -> ref 1 (not d4), q2 has no positive, q3 ->
  // ref 3 (a positive). R@1 over the 3 queries with a positive = 2/3.
  const fs::path scores = testing::write_scores(dir_.path() / "scores.npy", 4, 6);
  const auto run = testing::run_cli_with_stdout("eval --dataset " + variant("good").string() +
                                                    " --technique precomputed:" + scores.string() + " --out " +
                                                    (dir_.path() / "out").string() + " --bootstrap 0 --no-report",
                                                dir_.path());
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_NE((run.out + run.err).find("R@1 0.6667"), std::string::npos) << run.out << run.err;
  const auto bad = testing::run_cli("eval --dataset " + variant("bad_count").string() + " --technique precomputed:" +
                                        scores.string() + " --out " + (dir_.path() / "out2").string(),
                                    dir_.path());
  EXPECT_EQ(bad.status, 1);
  EXPECT_EQ(bad.err, "vprbench: error: " + mat("bad_count").string() +
                         ": dbStruct.numImages is 7 but dbStruct.dbImage lists 6 images\n");
}

INSTANTIATE_TEST_SUITE_P(MatVersions, DbStructMat, ::testing::Values("v5", "v73"));

// libmatio and HDF5 live in the plugin libvprbench_mat.so: without it, reading a .mat file is one error naming
// the file and the plugin.
TEST(DbStructMatLayout, AMissingMatPluginIsOneErrorNamingTheFileAndThePlugin) {
  testing::TempDir dir;
  const auto file = dir.path() / "ds" / "pitts.mat";
  fs::create_directories(file.parent_path());
  testing::write_text(file, "not read: the plugin is missing");
  const auto missing = dir.path() / "no-mat-plugin.so";
  ::setenv("VPRBENCH_MAT_PLUGIN", missing.c_str(), 1);
  const auto r = testing::run_cli("eval --no-report --dataset " + file.parent_path().string() +
                                      " --technique hog --out " + (dir.path() / "out").string(),
                                  dir.path());
  ::unsetenv("VPRBENCH_MAT_PLUGIN");
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_NE(r.err.find(file.string() +
                       ": reading a .mat file needs the plugin libvprbench_mat.so (libmatio and "
                       "HDF5), which could not be loaded: " +
                       missing.string() + ": not found"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

TEST(DbStructMatLayout, FolderErrors) {
  TempDir dir;
  std::ofstream(dir.path() / "a.mat") << "not a MAT file\n";
  EXPECT_EQ(detect_dataset_layout(dir.path()).name, "dbstruct-mat");
  const std::string error = error_of([&] { load_dataset(dir.path()); });
  EXPECT_EQ(error.rfind((dir.path() / "a.mat").string() + ": cannot read as a MATLAB .mat file (v5 or v7.3)", 0), 0u)
      << error;
  EXPECT_EQ(error.find('\n'), std::string::npos) << error;
  std::ofstream(dir.path() / "b.mat") << "another\n";
  EXPECT_EQ(error_of([&] { load_dataset(dir.path()); }),
            dir.path().string() +
                ": has 2 .mat files (a.mat, b.mat); a dbStruct dataset folder holds exactly one "
                "(make a folder per split, with links to the images)");
}

}  // namespace
}  // namespace vprbench
