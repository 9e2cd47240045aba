#pragma once
#include "vprbench/technique/registry.h"

// One line per technique family: each is defined in the technique's own file. Add yours here and in
// registry.cc.
namespace vprbench {
TechniqueEntry precomputed_entry();
TechniqueEntry hog_entry();
TechniqueEntry cohog_entry();
TechniqueEntry densevlad_entry();
TechniqueEntry cnn_entry();
TechniqueEntry alexnet_entry();
TechniqueEntry amosnet_entry();
TechniqueEntry hybridnet_entry();
TechniqueEntry calc_entry();
TechniqueEntry netvlad_entry();
TechniqueEntry regionvlad_entry();
TechniqueEntry apgem_entry();
TechniqueEntry torchscript_entry();
}  // namespace vprbench
