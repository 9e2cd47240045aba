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
#include "vprbench/core/version.h"
#include "vprbench/dataset/variations/variation_layouts.h"
#include "vprbench/pipeline/invariance_console.h"
#include "vprbench/pipeline/output_folder.h"
#include "vprbench/report/invariance_report.h"
#include "vprbench/results/invariance_csv.h"
#include "vprbench/results/invariance_json.h"
#include "vprbench/results/provenance.h"
#include "vprbench/technique/registry.h"

namespace vprbench {

namespace fs = std::filesystem;

namespace {

struct PreparedTechnique {
  std::unique_ptr<Technique> technique;
  const ImageTechnique* image = nullptr;  // the same object, as what the analysis runs
  std::string name;                       // unique in the run: "HOG", "HOG-2", ...
};

std::vector<PreparedTechnique> build_techniques(const std::vector<std::string>& specs) {
  std::vector<PreparedTechnique> out;
  std::vector<std::string> names;
  for (const auto& spec : specs) {
    PreparedTechnique t;
    t.technique = create_technique(spec);
    t.image = dynamic_cast<const ImageTechnique*>(t.technique.get());
    // Precomputed scores answer the queries of a dataset; the analysis matches a keyframe against images.
    if (!t.image)
      throw Error("invariance: technique '" + spec +
                  "' does not work from images (it reads precomputed scores); the invariance analysis matches a "
                  "keyframe against images, so it needs an image technique such as hog or cohog");
    names.push_back(t.technique->name());
    out.push_back(std::move(t));
  }
  const auto unique = unique_display_names(names);
  for (std::size_t i = 0; i < out.size(); ++i) out[i].name = unique[i];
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

void write_record(const results::InvarianceDocument& document, const fs::path& json_file, const fs::path& csv_file) {
  results::write_invariance_json(document, json_file);
  results::write_invariance_csv(document, csv_file);
}

}  // namespace

InvarianceSummary run_invariance(const InvarianceCommandOptions& options) {
  options.check();
  const Protocol protocol = parse_protocol(options.protocol);
  // Everything that can be refused is refused before the output folder is touched.
  const std::vector<PreparedTechnique> techniques = build_techniques(options.techniques);
  const std::vector<PreparedSet> sets = load_sets(options.datasets, options.layout);

  pipeline::OutputFolder folder(options.out, OutputMode::kBeside, options.command_line);
  const fs::path json_file = options.out / "invariance.json";
  const fs::path csv_file = options.out / "invariance.csv";
  for (const auto& file : {json_file, csv_file}) {
    if (!fs::exists(file)) continue;
    if (!options.force)
      throw Error(file.string() +
                  ": an invariance analysis is already there; use --force to replace it, or choose another --out");
    // Never leave the old record beside a new one that fails half-way.
    std::error_code ec;
    fs::remove(file, ec);
    if (ec) throw Error(file.string() + ": cannot remove the earlier file (" + ec.message() + ")");
  }

  results::InvarianceDocument document;
  document.vprbench_version = kVersion;
  document.created_utc = results::utc_timestamp();
  document.command = options.command_line;
  document.machine = results::machine_to_json();
  document.protocol = protocol_name(protocol);
  for (const auto& s : sets) document.sets.push_back(s.facts);

  analysis::InvarianceOptions analysis_options;
  analysis_options.protocol = protocol;
  analysis_options.threads = options.threads;
  analysis_options.show_progress = options.show_progress;
  analysis_options.images = options.images;
  analysis_options.cache_dir = options.cache_dir;

  const std::size_t total = sets.size() * techniques.size();
  std::size_t index = 0;
  for (const auto& s : sets) {
    for (const auto& t : techniques) {
      ++index;
      const auto start = std::chrono::steady_clock::now();
      results::InvarianceRun run =
          analysis::analyse_invariance(s.set, *t.image, t.name, t.technique->spec(), analysis_options);
      run.set = s.facts.name;
      run.technique.name = t.name;
      document.runs.push_back(std::move(run));
      // Keep what is finished on disk at every step: a later failure loses nothing already computed.
      write_record(document, json_file, csv_file);
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      std::fprintf(stderr, "%s\n", pipeline::invariance_run_line(document.runs.back(), index, total, seconds).c_str());
    }
  }
  document.complete = true;
  write_record(document, json_file, csv_file);

  for (const auto& s : sets) std::printf("\n%s", pipeline::invariance_table(document, s.facts.name).c_str());
  std::fflush(stdout);
  // Drawn from the record alone and made last, so that a failure there loses no result.
  if (options.write_report) report::write_invariance_report(document, options.out);
  return {json_file, csv_file, document.runs.size()};
}

}  // namespace vprbench
