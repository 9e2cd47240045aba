#include "vprbench/pipeline/invariance.h"

#include <chrono>
#include <cstdio>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "vprbench/analysis/invariance.h"
#include "vprbench/core/error.h"
#include "vprbench/core/file_names.h"
#include "vprbench/core/protocol.h"
#include "vprbench/dataset/variations/variation_layouts.h"
#include "vprbench/pipeline/invariance_console.h"
#include "vprbench/pipeline/prepare.h"
#include "vprbench/pipeline/record_folder.h"
#include "vprbench/report/invariance_report.h"
#include "vprbench/results/invariance_csv.h"
#include "vprbench/results/invariance_json.h"
#include "vprbench/results/provenance.h"

namespace vprbench {

namespace fs = std::filesystem;

namespace {

// The image techniques of the analysis: prepare_techniques() builds and names them as an eval does.
std::vector<pipeline::PreparedTechnique> build_techniques(const std::vector<std::string>& specs) {
  PrepareOptions options;
  options.techniques = specs;
  std::vector<pipeline::PreparedTechnique> out = pipeline::prepare_techniques(options);
  for (const auto& t : out)
    // Precomputed scores answer the queries of a dataset; the analysis matches a keyframe against images.
    if (!t.technique->image_technique())
      throw Error("invariance: technique '" + t.spec_as_given +
                  "' does not work from images (it reads precomputed scores); the invariance analysis matches a "
                  "keyframe against images, so it needs an image technique such as hog or cohog");
  return out;
}

struct PreparedSet {
  VariationSet set;
  results::VariationSetFacts facts;  // name unique in the run
};

std::vector<PreparedSet> load_sets(const std::vector<fs::path>& dirs, const std::string& layout) {
  std::vector<PreparedSet> out;
  std::vector<std::string> names;
  for (const auto& dir : dirs) {
    PreparedSet p{load_variation_set(dir, layout), {}};
    p.facts = analysis::describe_variation_set(p.set);
    if (p.facts.missing_images)
      std::fprintf(stderr, "vprbench: warning: %s: %zu of the %zu images the set names are missing (they score 0)\n",
                   dir.c_str(), p.facts.missing_images, p.facts.images);
    names.push_back(p.facts.name.empty() ? p.set.name : p.facts.name);
    out.push_back(std::move(p));
  }
  const auto unique = unique_display_names(names);
  for (std::size_t i = 0; i < out.size(); ++i) out[i].facts.name = unique[i];
  return out;
}

}  // namespace

InvarianceSummary run_invariance(const InvarianceCommandOptions& options) {
  options.check();
  // Everything that can be refused is refused before the output folder is touched.
  const std::vector<pipeline::PreparedTechnique> techniques = build_techniques(options.techniques);
  const std::vector<PreparedSet> sets = load_sets(options.datasets, options.layout);

  results::InvarianceDocument document;  // before the folder, whose signal watch writes it until the folder is gone
  static_cast<results::Provenance&>(document) = results::provenance_now(options.command_line, options.protocol);
  for (const auto& s : sets) document.sets.push_back(s.facts);

  pipeline::RecordFolder folder(options.out, options.command_line);
  const fs::path json_file = options.out / "invariance.json";
  const fs::path csv_file = options.out / "invariance.csv";
  pipeline::RecordFiles files;
  files.command = "invariance";
  files.what = "an invariance analysis";
  files.main = "invariance.json";
  files.beside = {"invariance.csv"};
  if (const auto earlier = folder.claim_record(files, options.mode, options.force, &results::read_invariance_json)) {
    results::check_same_protocol(*earlier, options.protocol, json_file);
    bool same_sets = earlier->sets.size() == document.sets.size();
    for (std::size_t i = 0; same_sets && i < earlier->sets.size(); ++i)
      same_sets = earlier->sets[i].name == document.sets[i].name;
    if (!same_sets)
      throw Error(json_file.string() +
                  ": the analysis there was made of other variation sets; resume with the command that made it: " +
                  earlier->command);
    document.runs = earlier->runs;
  }
  const auto write_record = [&] {
    results::write_invariance_json(document, json_file);
    results::write_invariance_csv(document, csv_file);
  };
  folder.watch_record(
      files,
      [&] {
        document.complete = false;
        write_record();
        return "the " + std::to_string(document.runs.size()) + " finished runs";
      },
      options.exit_on_interrupt);

  analysis::InvarianceOptions analysis_options;
  analysis_options.protocol = options.protocol;
  analysis_options.threads = options.threads;
  analysis_options.show_progress = options.show_progress;
  analysis_options.images = options.images;
  analysis_options.cache_dir = options.cache_dir;

  // The runs in the order an uninterrupted analysis makes them; a resumed one finds the first ones recorded.
  const std::size_t total = sets.size() * techniques.size();
  std::size_t index = 0;
  for (const auto& s : sets) {
    for (const auto& t : techniques) {
      ++index;
      if (index <= document.runs.size()) {
        const results::InvarianceRun& done = document.runs[index - 1];
        if (done.set != s.facts.name || done.technique.name != t.name || done.technique.spec != t.technique->spec())
          throw Error(json_file.string() + ": run " + std::to_string(index) + " there is " + done.technique.name +
                      " on " + done.set + ", not " + t.name + " on " + s.facts.name +
                      "; resume with the command that made it");
        continue;
      }
      const auto start = std::chrono::steady_clock::now();
      results::InvarianceRun run = analysis::analyse_invariance(s.set, *t.technique->image_technique(), t.name,
                                                                t.technique->spec(), analysis_options);
      run.set = s.facts.name;
      run.technique.name = t.name;
      folder.write([&] {
        document.runs.push_back(std::move(run));
        // Keep what is finished on disk at every step: a later failure loses nothing already computed.
        write_record();
      });
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      std::fprintf(stderr, "%s\n", pipeline::invariance_run_line(document.runs.back(), index, total, seconds).c_str());
    }
  }
  folder.write_last([&] {
    document.complete = true;
    write_record();
  });

  for (const auto& s : sets) std::printf("\n%s", pipeline::invariance_table(document, s.facts.name).c_str());
  std::fflush(stdout);
  // Drawn from the record alone and made last, so that a failure there loses no result.
  if (options.write_report) report::write_invariance_report(document, options.out);
  return {json_file, csv_file, document.runs.size()};
}

}  // namespace vprbench
