#pragma once
#include "vprbench/technique/registry.h"

// One line per technique family: each is defined in the technique's own file. Add yours here and in
// registry.cc.
namespace vprbench {
TechniqueEntry precomputed_entry();
}  // namespace vprbench
