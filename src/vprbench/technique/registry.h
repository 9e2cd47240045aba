#pragma once
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "vprbench/technique/spec.h"
#include "vprbench/technique/technique.h"

namespace vprbench {

// One registered technique family.
struct TechniqueEntry {
  std::string name;
  std::string summary;  // one line for `vprbench techniques`
  // Builds the technique; reads its parameters from `params` (and must call params.reject_unknown()).
  std::function<std::unique_ptr<Technique>(const TechniqueSpec& spec, SpecParams& params)> create;
};

// All technique families, in the order `vprbench techniques` lists them.
const std::vector<TechniqueEntry>& technique_registry();

// Builds a technique from a spec string. Throws vprbench::Error with the list of known names when the
// name is unknown, or the technique's own message when a parameter is wrong.
std::unique_ptr<Technique> create_technique(const std::string& spec_text);

// The parameters (key, default, help) a family accepts, found by building it with defaults when it can
// be built without files; families that need a file list their parameters from `describe`.
std::vector<SpecParams::Known> technique_parameters(const TechniqueEntry& entry);

}  // namespace vprbench
