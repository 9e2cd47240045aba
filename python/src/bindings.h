#pragma once
// One function per group of the module's bindings (module.cc calls them in order: data types first).
#include <pybind11/pybind11.h>

namespace vprbench::python {

void bind_data(pybind11::module_& m);        // GroundTruth, Dataset, load_dataset, load_ground_truth
void bind_evaluate(pybind11::module_& m);    // evaluate, evaluate_descriptors
void bind_techniques(pybind11::module_& m);  // Descriptor, Technique, techniques
void bind_run(pybind11::module_& m);         // run

}  // namespace vprbench::python
