#include "vprbench/analysis/sweep_plan.h"

#include <algorithm>
#include <set>

#include "vprbench/core/error.h"
#include "vprbench/technique/registry.h"
#include "vprbench/technique/spec.h"

namespace vprbench::analysis {

SweepParameter parse_sweep_parameter(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0)
    throw Error("--param '" + text + "': expected NAME=V1,V2,... (e.g. cell=8,16,32)");
  SweepParameter p;
  p.name = text.substr(0, eq);
  const std::string list = text.substr(eq + 1);
  std::set<std::string> seen;
  std::size_t start = 0;
  while (true) {
    const auto comma = list.find(',', start);
    const std::string value = list.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    if (value.empty()) throw Error("--param '" + text + "': an empty value");
    if (!seen.insert(value).second) throw Error("--param '" + text + "': value '" + value + "' given twice");
    p.values.push_back(value);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return p;
}

SweepPlan expand_sweep(const std::string& base_spec, const std::vector<SweepParameter>& parameters) {
  if (parameters.empty()) throw Error("sweep: give the parameter to sweep with --param NAME=V1,V2,...");
  const TechniqueSpec spec = parse_technique_spec(base_spec);
  const auto& registry = technique_registry();
  const auto entry = std::find_if(registry.begin(), registry.end(), [&](const auto& e) { return e.name == spec.name; });
  if (entry == registry.end()) (void)create_technique(base_spec);  // throws the registry's "unknown technique"
  if (spec.name == "precomputed")
    throw Error("--technique '" + base_spec + "': precomputed takes a path, not parameters to sweep");
  std::vector<std::string> known;
  for (const auto& k : technique_parameters(*entry)) known.push_back(k.key);

  SweepPlan plan;
  plan.base_spec = base_spec;
  plan.family = spec.name;
  for (const auto& p : parameters) {
    if (std::find(known.begin(), known.end(), p.name) == known.end()) {
      std::string names;
      for (const auto& k : known) names.append(names.empty() ? "" : ", ").append(k);
      throw Error("--param " + p.name + ": " + spec.name + " has no parameter '" + p.name +
                  "' (its parameters: " + (names.empty() ? std::string("none") : names) + ")");
    }
    if (spec.params.count(p.name))
      throw Error("--param " + p.name + ": the spec '" + base_spec + "' sets it already (" + p.name + "=" +
                  spec.params.at(p.name) + "); leave it out of --technique");
    if (std::find(plan.parameters.begin(), plan.parameters.end(), p.name) != plan.parameters.end())
      throw Error("--param " + p.name + ": given twice");
    if (p.values.size() != parameters.front().values.size())
      throw Error("--param " + p.name + ": " + std::to_string(p.values.size()) + " values, but --param " +
                  parameters.front().name + " has " + std::to_string(parameters.front().values.size()) +
                  " (parameters swept together step in lockstep)");
    plan.parameters.push_back(p.name);
  }
  const bool has_params = base_spec.find(':') != std::string::npos;
  for (std::size_t i = 0; i < parameters.front().values.size(); ++i) {
    SweepStep step;
    step.spec = base_spec;
    step.name = spec.name;
    for (std::size_t k = 0; k < parameters.size(); ++k) {
      const std::string& value = parameters[k].values[i];
      step.values.push_back(value);
      const bool first = k == 0 && !has_params;
      step.spec.append(first ? ":" : ",").append(parameters[k].name).append("=").append(value);
      step.name.append(" ").append(parameters[k].name).append("=").append(value);
    }
    plan.steps.push_back(std::move(step));
  }
  return plan;
}

}  // namespace vprbench::analysis
