#pragma once
// How results were made, the header every record shares (results.json, sweep.json, gt_sweep.json,
// invariance.json): which vprbench, when, by which command, on which machine, under which protocol.
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "vprbench/core/protocol.h"

namespace vprbench::results {

class StrictJsonReader;

// Each record's document derives from it.
struct Provenance {
  std::string vprbench_version, created_utc, command, protocol;  // protocol: "standard" | "vprbench"
  nlohmann::json machine = nlohmann::json::object();             // free-form: hostname, cpu, cores, os
};

// This build, now, on this machine.
Provenance provenance_now(const std::string& command, Protocol protocol);

// The five header keys, into `out` (an object).
void provenance_to_json(const Provenance& p, nlohmann::json& out);
// The five header keys of a strict record (sweep.json, gt_sweep.json, invariance.json), each checked.
Provenance provenance_from_json(const StrictJsonReader& r, const nlohmann::json& root);

// The reader side of --resume and --append: the earlier record in `file` must have been made under `protocol`.
// Throws vprbench::Error "<file>: made with --protocol vprbench, not standard".
void check_same_protocol(const Provenance& earlier, Protocol protocol, const std::filesystem::path& file);

// Hostname, CPU model, cores, OS.
nlohmann::json machine_to_json();
// UTC now as ISO 8601, e.g. 2026-12-13T06:00:00Z.
std::string utc_timestamp();

}  // namespace vprbench::results
