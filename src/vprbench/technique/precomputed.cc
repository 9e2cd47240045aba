#include "vprbench/core/error.h"
#include "vprbench/technique/entries.h"

namespace vprbench {

TechniqueEntry precomputed_entry() {
  return {"precomputed", "scores computed elsewhere (work in progress)",
          [](const TechniqueSpec& spec, SpecParams&) -> std::unique_ptr<Technique> {
            throw Error(spec.text + ": not implemented yet");
          }};
}

}  // namespace vprbench
