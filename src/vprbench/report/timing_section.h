#pragma once
// The report's "Retrieval time against map size" section, drawn from OUTDIR/timing.json (`vprbench timing`):
// a log-log figure of the measured t_R(Z) and the model t_e + Z t_m per technique, a table with the ratios, the
// DNN backends compared (or why not), and the machine record. One line in analysis_sections.cc lists it.
#include <filesystem>

#include "vprbench/report/analysis_sections.h"
#include "vprbench/results/timing_record.h"

namespace vprbench::report {

// Writes OUTDIR/figures/timing_retrieval.{png,svg} and returns the section.
PageSection build_timing_section(const results::TimingDocument& document, const std::filesystem::path& outdir);
// Reads OUTDIR/timing.json (results::read_timing_json) and builds the section.
PageSection build_timing_section_from(const std::filesystem::path& outdir);

}  // namespace vprbench::report
