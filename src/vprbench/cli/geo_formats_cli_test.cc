// A gmberton-layout set made from corridor's images with planted UTM names, evaluated
// directly by `vprbench eval --technique hog`, must give the R@1/5/10/20 that an independent computation gives:
// /usr/bin/python3 finds and orders the images itself (sorted recursive glob, or <folder>_images_paths.txt),
// builds the ground truth with scikit-learn's NearestNeighbors (radius 25 m) and ranks the saved scores with
// numpy. Two plantings: a line of places with some queries far from every ref, and a random one (kept aside)
// whose order comes from _images_paths.txt files. Skips visibly without corridor or scikit-learn.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <random>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "vprbench/dataset/image_search.h"
#include "vprbench/io/npy.h"
#include "vprbench/testing/cli_support.h"
#include "vprbench/testing/test_support.h"

namespace vprbench {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr const char* kGeoPython = "/usr/bin/python3";

// argv: set folder, scores .npy, output file. Writes "N standard all" lines.
constexpr const char* kGeoOracle = R"PY(
import glob, os, sys
import numpy as np
from sklearn.neighbors import NearestNeighbors

def paths(folder):
    listed = folder + "_images_paths.txt"
    if os.path.exists(listed):
        return [os.path.join(folder, p) for p in open(listed).read().splitlines() if p]
    found = sorted(glob.glob(folder + "/**/*", recursive=True))
    return [p for p in found if os.path.isfile(p) and os.path.splitext(p)[1].lower() in (".jpg", ".jpeg", ".png")]

def utm(p):
    f = os.path.basename(p).split("@")
    return float(f[1]), float(f[2])

root, scores_file, out_file = sys.argv[1:4]
db = np.array([utm(p) for p in paths(os.path.join(root, "database"))])
q = np.array([utm(p) for p in paths(os.path.join(root, "queries"))])
positives = NearestNeighbors(radius=25).fit(db).radius_neighbors(q, return_distance=False)
scores = np.load(scores_file)
assert scores.shape == (len(q), len(db)), scores.shape
order = np.argsort(-scores, axis=1, kind="stable")[:, :20]
with_positive = sum(len(p) > 0 for p in positives)
with open(out_file, "w") as out:
    for n in (1, 5, 10, 20):
        hits = sum(np.any(np.isin(order[i, :n], positives[i])) for i in range(len(q)))
        out.write("%d %r %r %d %d\n" % (n, hits / with_positive, hits / len(q), with_positive, len(q)))
)PY";

// A gmberton name holding the UTM position (to the millimetre).
std::string geo_cli_name(double east, double north) {
  char text[128];
  std::snprintf(text, sizeof(text), "@%.3f@%.3f@17@T@40.0@-80.0@@@@@@@@.jpg", east, north);
  return text;
}

struct GeoPlanting {
  std::vector<std::pair<double, double>> refs, queries;
  bool images_paths_files = false;  // write <folder>_images_paths.txt in a shuffled order
};

// Refs at 10 m steps along a line; query i 3 m past ref i (positives i-2..i+2), every 9th far away.
GeoPlanting geo_line_planting(std::size_t n) {
  GeoPlanting p;
  for (std::size_t i = 0; i < n; ++i) {
    p.refs.push_back({500000.0 + 10.0 * static_cast<double>(i), 4400000.0});
    const bool far = i % 9 == 4;
    p.queries.push_back({500003.0 + 10.0 * static_cast<double>(i), far ? 4410000.0 : 4400000.0});
  }
  return p;
}

// Random positions in a 300 m square (fixed seed): positives by chance, some queries with none.
GeoPlanting geo_random_planting(std::size_t n) {
  GeoPlanting p;
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> u(0.0, 300.0);
  for (std::size_t i = 0; i < n; ++i) p.refs.push_back({650000.0 + u(rng), 5200000.0 + u(rng)});
  for (std::size_t i = 0; i < n; ++i) p.queries.push_back({650000.0 + u(rng), 5200000.0 + u(rng)});
  p.images_paths_files = true;
  return p;
}

// Links corridor's query i / ref i under the planted names (in subfolders, so the search must recurse).
void make_geo_set(const fs::path& corridor, const fs::path& set, const GeoPlanting& p) {
  const auto refs = list_images_in_frame_order(corridor / "ref");
  const auto queries = list_images_in_frame_order(corridor / "query");
  std::mt19937 rng(3);
  const auto side = [&](const std::vector<fs::path>& images, const std::vector<std::pair<double, double>>& at,
                        const std::string& folder) {
    std::vector<std::string> relative;
    for (std::size_t i = 0; i < at.size(); ++i) {
      const std::string rel = "part" + std::to_string(i % 3) + "/" + geo_cli_name(at[i].first, at[i].second);
      fs::create_directories((set / folder / rel).parent_path());
      fs::create_symlink(fs::absolute(images[i]), set / folder / rel);
      relative.push_back(rel);
    }
    if (!p.images_paths_files) return;
    std::shuffle(relative.begin(), relative.end(), rng);
    std::string text;
    for (const auto& r : relative) text.append(r).append("\n");
    testing::write_text(set / (folder + "_images_paths.txt"), text);
  };
  side(refs, p.refs, "database");
  side(queries, p.queries, "queries");
}

void check_geo_set_against_sklearn(const GeoPlanting& planting, const std::string& label) {
  VPRBENCH_REQUIRE_SHARED(corridor, "datasets/corridor");
  const std::string probe = std::string(kGeoPython) + " -c 'import sklearn, numpy' >/dev/null 2>&1";
  if (std::system(probe.c_str()) != 0)
    GTEST_SKIP() << kGeoPython << " with scikit-learn and numpy not found; skipping the acceptance check";
  testing::TempDir dir;
  const fs::path set = dir.path() / "geo", out = dir.path() / "out";
  make_geo_set(corridor, set, planting);
  const auto r = testing::run_cli(
      "eval --dataset " + set.string() + " --technique hog --save-scores --no-report --out " + out.string(),
      dir.path());
  ASSERT_EQ(r.status, 0) << r.err;
  std::ifstream results_in(out / "results.json");
  const json results = json::parse(results_in);
  const json& run = results["runs"][0];
  EXPECT_EQ(run["dataset"]["name"], "geo");
  EXPECT_NE(run["notes"].dump().find("ground truth built by the gmberton layout: refs within 25 m"), std::string::npos)
      << run["notes"].dump();
  const fs::path scores = out / run["scores_npy"].get<std::string>();

  const fs::path script = dir.path() / "oracle.py", oracle_out = dir.path() / "oracle.txt";
  std::ofstream(script) << kGeoOracle;
  const std::string command = std::string(kGeoPython) + " " + script.string() + " " + set.string() + " " +
                              scores.string() + " " + oracle_out.string();
  ASSERT_EQ(std::system(command.c_str()), 0) << command;

  std::map<int, double> ours;
  for (const auto& entry : run["metrics"]["recall_at_n"]) ours[entry["n"].get<int>()] = entry["value"].get<double>();
  std::string note;
  for (const auto& n : run["notes"])
    if (n.get<std::string>().find("Over all queries") != std::string::npos) note = n.get<std::string>();
  std::ifstream oracle(oracle_out);
  int n = 0, with_positive = 0, total = 0;
  double standard = 0, all = 0;
  int lines = 0;
  while (oracle >> n >> standard >> all >> with_positive >> total) {
    ++lines;
    EXPECT_NEAR(ours.at(n), standard, 1e-12) << label << " R@" << n;
    ASSERT_LT(with_positive, total) << label << ": the planting must leave queries without a positive";
    const auto at = note.find("R@" + std::to_string(n) + " ");
    ASSERT_NE(at, std::string::npos) << note;
    const double ours_all = std::strtod(note.c_str() + at + 3 + std::to_string(n).size(), nullptr);
    EXPECT_NEAR(ours_all, all, 1e-12) << label << " R@" << n << " over all queries: " << note;
    std::cout << "[ " << label << " ] R@" << n << " standard " << ours.at(n) << " (sklearn " << standard
              << "), over all " << total << " queries " << ours_all << " (sklearn " << all << "); " << with_positive
              << " queries have a positive\n";
  }
  EXPECT_EQ(lines, 4);
  EXPECT_NE(note.find(std::to_string(total - with_positive) + " of " + std::to_string(total) + " queries"),
            std::string::npos)
      << note;
}

TEST(GeoFormatsAcceptance, GmbertonSetFromCorridorMatchesSklearn) {
  check_geo_set_against_sklearn(geo_line_planting(111), "line");
}

TEST(GeoFormatsAcceptance, KeptAsideRandomPlantingWithImagesPathsFiles) {
  check_geo_set_against_sklearn(geo_random_planting(111), "random");
}

// Soft ground truth through eval: 5 frames, --frame-tolerance 0, --soft-tolerance 1. Query 2's best score is
// ref 3 (a neighbouring frame: soft), its second ref 2 (the positive). Without soft ground truth that top-1 is
// wrong (R@1 = 4/5); with it, ref 3 is neither correct nor wrong and ref 2 is the top-1 (R@1 = 5/5).
TEST(GeoFormatsCli, SoftRefThatWouldBeAWrongTop1IsExcluded) {
  testing::TempDir dir;
  const fs::path set = testing::make_dataset(dir.path() / "frames", 5);
  fs::remove(set / "ground_truth.csv");  // ref/ + query/ without ground truth: frame-aligned
  std::vector<double> values(25, 0.1);
  for (std::size_t i = 0; i < 5; ++i) values[i * 5 + i] = 0.8;
  values[2 * 5 + 3] = 0.9;
  const fs::path scores = dir.path() / "s.npy";
  write_npy(scores, values.data(), {5, 5});
  const auto r1 = [&](const std::string& extra, const std::string& out) {
    const auto r = testing::run_cli("eval --dataset " + set.string() + " --technique 'precomputed:" + scores.string() +
                                        ",name=P' --frame-tolerance 0 --no-report --out " + out + " " + extra,
                                    dir.path());
    EXPECT_EQ(r.status, 0) << r.err;
    std::ifstream in(fs::path(out) / "results.json");
    const json results = json::parse(in);
    const json& run = results["runs"][0];
    return std::make_pair(run["metrics"]["recall_at_n"][0]["value"].get<double>(), run["notes"].dump());
  };
  const auto hard = r1("", (dir.path() / "hard").string());
  EXPECT_DOUBLE_EQ(hard.first, 4.0 / 5.0);
  const auto soft = r1("--soft-tolerance 1", (dir.path() / "soft").string());
  EXPECT_DOUBLE_EQ(soft.first, 1.0);
  // Frames 0 and 4 have one neighbour, the others two: 8 pairs moved.
  EXPECT_NE(soft.second.find("soft ground truth: 8 query-ref pairs"), std::string::npos) << soft.second;
  // results.json says how the ground truth was built.
  EXPECT_NE(soft.second.find("ground truth built by the frame-aligned layout: query i matches refs i-0..i+0"),
            std::string::npos)
      << soft.second;
  EXPECT_NE(soft.second.find("soft ground truth within 1 frames (--soft-tolerance)"), std::string::npos) << soft.second;
  // Without --frame-tolerance: one line naming it.
  const auto bad = testing::run_cli("eval --dataset " + set.string() + " --technique 'precomputed:" + scores.string() +
                                        ",name=P' --no-report --out " + (dir.path() / "bad").string(),
                                    dir.path());
  EXPECT_EQ(bad.status, 1);
  EXPECT_NE(bad.err.find("--frame-tolerance"), std::string::npos) << bad.err;
}

}  // namespace
}  // namespace vprbench
