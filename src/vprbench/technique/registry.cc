#include "vprbench/technique/registry.h"

#include "vprbench/core/error.h"
#include "vprbench/technique/entries.h"

namespace vprbench {

const std::vector<TechniqueEntry>& technique_registry() {
  static const std::vector<TechniqueEntry> entries = {
      precomputed_entry(), hog_entry(),     cohog_entry(),       densevlad_entry(), cnn_entry(),
      alexnet_entry(),     amosnet_entry(), hybridnet_entry(),   calc_entry(),      netvlad_entry(),
      regionvlad_entry(),  apgem_entry(),   torchscript_entry(),
  };
  return entries;
}

std::unique_ptr<Technique> create_technique(const std::string& spec_text) {
  const TechniqueSpec spec = parse_technique_spec(spec_text);
  for (const auto& entry : technique_registry()) {
    if (entry.name != spec.name) continue;
    SpecParams params(spec.name, spec.params);
    return entry.create(spec, params);
  }
  std::string names;
  for (const auto& entry : technique_registry()) names += (names.empty() ? "" : ", ") + entry.name;
  throw Error("technique spec '" + spec_text + "': unknown technique '" + spec.name + "' (known: " + names + ")");
}

std::vector<SpecParams::Known> technique_parameters(const TechniqueEntry& entry) {
  // Build with every default; families that need a file throw after reading their parameters, which is
  // enough to list them.
  TechniqueSpec spec;
  spec.name = entry.name;
  spec.text = entry.name;
  SpecParams params(entry.name, {});
  try {
    entry.create(spec, params);
  } catch (const Error&) {
  }
  return params.known();
}

}  // namespace vprbench
