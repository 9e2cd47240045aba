// The invariance analysis (analysis/invariance.h; docs/invariance.md). Every distinct image of the set is
// decoded and encoded once, scored once against the keyframe (a step's score depends on its image only),
// and the steps read their scores from there.
#include "vprbench/analysis/invariance.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <system_error>
#include <unordered_map>

#include "vprbench/core/error.h"
#include "vprbench/core/number_text.h"
#include "vprbench/core/parallel.h"
#include "vprbench/metrics/invariance.h"
#include "vprbench/technique/encode_stage.h"

namespace vprbench::analysis {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

// Missing and damaged images named in a note, before "and N more".
constexpr std::size_t kNamed = 3;

// The distinct images of a set, the keyframe first, then in order of first appearance (axis by axis,
// step by step, same before different), with whether each is on disk.
struct ImageList {
  std::vector<std::string> paths;  // relative to the set's root
  std::vector<bool> missing;
  std::unordered_map<std::string, std::size_t> index;

  std::size_t add(const std::string& path) {
    const auto [it, added] = index.emplace(path, paths.size());
    if (added) paths.push_back(path);
    return it->second;
  }
  std::size_t count_missing() const {
    return static_cast<std::size_t>(std::count(missing.begin(), missing.end(), true));
  }
};

bool on_disk(const fs::path& file) {
  std::error_code error;
  // A dangling link or an unreadable entry is missing; a folder of that name is not, and fails to decode.
  return fs::exists(file, error) && !error;
}

ImageList list_images(const VariationSet& set) {
  ImageList list;
  list.add(set.keyframe);
  for (const auto& axis : set.axes)
    for (const auto& step : axis.steps) {
      list.add(step.same_image);
      list.add(step.different_image);
    }
  list.missing.resize(list.paths.size());
  for (std::size_t i = 0; i < list.paths.size(); ++i) list.missing[i] = !on_disk(set.resolve(list.paths[i]));
  return list;
}

// "FILE, FILE, FILE, and 4 more" of the flagged entries.
std::string named_files(const std::vector<std::string>& files) {
  std::string named;
  for (std::size_t i = 0; i < files.size() && i < kNamed; ++i) {
    if (i > 0) named.append(", ");
    named.append(files[i]);
  }
  if (files.size() > kNamed) named.append(", and ").append(std::to_string(files.size() - kNamed)).append(" more");
  return named;
}

std::string missing_note(const ImageList& list, Protocol protocol) {
  std::vector<std::string> files;
  for (std::size_t i = 0; i < list.paths.size(); ++i)
    if (list.missing[i]) files.push_back(list.paths[i]);
  std::string note = std::to_string(files.size());
  note.append(" of ")
      .append(std::to_string(list.paths.size()))
      .append(files.size() == 1 ? " images was" : " images were")
      .append(" not found and scored 0");
  note.append(protocol == Protocol::kVprBench ? " (as the original: both scores of a step with a missing image are 0)"
                                              : " (the missing image only)");
  return note.append(": ").append(named_files(files));
}

// Which side of match_one each image takes (docs/invariance.md, "Direction"): under standard the keyframe
// is the single-image map and the varied image the query, as the paper describes; under vprbench the
// original's perform_VPR(query = keyframe, map = [varied image]).
double score(const ImageTechnique& technique, const Descriptor& keyframe, const Descriptor& image, Protocol protocol) {
  double out = 0;
  if (protocol == Protocol::kVprBench)
    technique.match_one(keyframe, {image}, &out, protocol);
  else
    technique.match_one(image, {keyframe}, &out, protocol);
  return out;
}

}  // namespace

results::VariationSetFacts describe_variation_set(const VariationSet& set) {
  const ImageList list = list_images(set);
  results::VariationSetFacts facts;
  facts.name = set.name;
  facts.path = set.root.string();
  facts.layout = set.layout;
  facts.keyframe = set.keyframe;
  facts.images = list.paths.size();
  facts.missing_images = list.count_missing();
  return facts;
}

results::InvarianceRun analyse_invariance(const VariationSet& set, const ImageTechnique& technique,
                                          const std::string& technique_name, const std::string& technique_spec,
                                          const InvarianceOptions& options) {
  const ImageList list = list_images(set);
  if (list.missing[0]) throw Error(set.resolve(set.keyframe).string() + ": keyframe not found");
  const int threads = resolve_threads(options.threads);
  const ProgressStyle progress_style = ProgressStyle::for_stderr(options.show_progress);
  const Protocol protocol = options.protocol;

  // The images on disk, in list order.
  std::vector<std::size_t> present;
  for (std::size_t i = 0; i < list.paths.size(); ++i)
    if (!list.missing[i]) present.push_back(i);

  // Decode and encode each present image once (technique/encode_stage.h: one image per thread with the libraries
  // single-threaded, so that the per-image encode timer is the paper's single-thread t_e; through --cache DIR).
  std::vector<Descriptor> descriptors(list.paths.size());
  std::vector<std::filesystem::path> present_paths;
  present_paths.reserve(present.size());
  for (const std::size_t i : present) present_paths.push_back(set.resolve(list.paths[i]));
  EncodeStageOptions stage;
  stage.threads = options.threads;
  stage.show_progress = options.show_progress;
  stage.images = options.images;
  stage.cache_dir = options.cache_dir;
  stage.producer = "invariance";
  stage.label = technique_name + ": encoding " + set.name;
  EncodedImages encoded = encode_images(technique, present_paths, stage);
  for (std::size_t k = 0; k < present.size(); ++k) descriptors[present[k]] = std::move(encoded.descriptors[k]);
  const std::vector<double>& decode_s = encoded.decode_s;
  const std::vector<double>& encode_s = encoded.encode_s;
  const double encode_wall_s = encoded.encode_wall_s;
  std::vector<std::string> damaged;
  for (std::size_t k = 0; k < present.size(); ++k)
    if (!encoded.damage[k].empty()) damaged.push_back(list.paths[present[k]] + " (" + encoded.damage[k] + ")");

  // Every present image against the keyframe (the keyframe itself included: its self-score), each match
  // timed on its own thread, single-threaded libraries: t_m per pair with a single-image map.
  std::vector<double> raw(list.paths.size(), 0.0);
  std::vector<double> match_s(present.size());
  const auto match0 = Clock::now();
  {
    ScopedLibraryThreads single(1, 1);
    Progress progress(technique_name + ": matching " + set.name, "images", present.size(), progress_style);
    parallel_for_index(present.size(), threads, [&](std::size_t k) {
      const auto t0 = Clock::now();
      raw[present[k]] = score(technique, descriptors[0], descriptors[present[k]], protocol);
      match_s[k] = seconds_since(t0);
      progress.advance();
    });
    progress.finish();
  }
  const double match_wall_s = seconds_since(match0);

  results::InvarianceRun run;
  run.set = set.name;
  run.technique = {technique_name, technique_spec};
  run.self_score = raw[0];
  if (!std::isfinite(run.self_score) || run.self_score <= 0)
    throw Error(std::string(technique_name)
                    .append(": the keyframe ")
                    .append(set.resolve(set.keyframe).string())
                    .append(" scores ")
                    .append(number_text(run.self_score))
                    .append(" against itself; the common scale divides by that score, which must be positive and "
                            "finite"));

  for (const auto& axis : set.axes) {
    results::InvarianceAxisResult result;
    result.axis = axis.name;
    result.unit = axis.unit;
    std::vector<double> same, different;
    for (const auto& step : axis.steps) {
      results::InvariancePoint point;
      point.value = step.value;
      point.label = step.label;
      point.same_image = step.same_image;
      point.different_image = step.different_image;
      const std::size_t s = list.index.at(step.same_image), d = list.index.at(step.different_image);
      point.same_missing = list.missing[s];
      point.different_missing = list.missing[d];
      // A missing image scores 0 (raw and scaled); under vprbench, as the original, so does the other image
      // of its step.
      const bool step_zero = protocol == Protocol::kVprBench && (point.same_missing || point.different_missing);
      if (!point.same_missing && !step_zero) point.same_raw = raw[s];
      if (!point.different_missing && !step_zero) point.different_raw = raw[d];
      point.same = point.same_raw / run.self_score;
      point.different = point.different_raw / run.self_score;
      result.missing_images += (point.same_missing ? 1 : 0) + (point.different_missing ? 1 : 0);
      same.push_back(point.same);
      different.push_back(point.different);
      result.points.push_back(std::move(point));
    }
    const CurveSeparation separation = separate_curves(same, different, protocol);
    for (std::size_t i = 0; i < result.points.size(); ++i) result.points[i].margin = separation.margins[i];
    result.area_between = separation.area_between;
    result.limit = separation.limit;
    result.shoelace = separation.shoelace;
    run.axes.push_back(std::move(result));
  }

  const auto mean = [](const std::vector<double>& v) {
    return std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
  };
  run.timing.encode_s_per_image = mean(encode_s);
  run.timing.match_s_per_pair = mean(match_s);
  run.timing.decode_s_per_image = mean(decode_s);
  run.timing.encode_wall_s = encode_wall_s;
  run.timing.match_wall_s = match_wall_s;
  run.timing.source = encoded.from_cache == 0 ? "measured"
                      : encoded.encoded == 0  ? "measured (descriptor cache)"
                                              : "measured (partly from the descriptor cache)";
  if (encoded.from_cache > 0)
    run.notes.push_back(std::string("descriptor cache ")
                            .append(encoded.cache_folder.string())
                            .append(": ")
                            .append(std::to_string(encoded.from_cache))
                            .append(" of ")
                            .append(std::to_string(present.size()))
                            .append(" images read from it; t_e and the decode time are those measured when each image "
                                    "was encoded"));

  if (list.count_missing() > 0) run.notes.push_back(missing_note(list, protocol));
  if (!damaged.empty())
    run.notes.push_back(std::to_string(damaged.size())
                            .append(damaged.size() == 1 ? " damaged image" : " damaged images")
                            .append(" decoded anyway (--allow-damaged-images): ")
                            .append(named_files(damaged)));
  for (const auto& note : run.notes)
    std::fprintf(stderr, "vprbench: warning: %s on %s: %s\n", technique_name.c_str(), set.name.c_str(), note.c_str());
  return run;
}

}  // namespace vprbench::analysis
