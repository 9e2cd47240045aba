#pragma once
// The globals a pickle may name: a fixed table of the few numpy callables that .npy object arrays use, and the two
// that Python 3 uses to pickle bytes for protocols below 3, each rebuilt here from its arguments. Nothing is
// imported or executed, and any other global is refused by name.
#include <string>

#include "vprbench/io/npy.h"
#include "vprbench/io/pickle_nodes.h"

namespace vprbench::pickle_detail {

// The global module.name, or throws vprbench::Error "<file>: pickle refers to <module>.<name>, which vprbench refuses
// to load (...)" when it is not in the table.
Global resolve_global(const std::string& file, const std::string& module, const std::string& name);

// The full name of a global, for error messages.
const char* global_name(Global g);

// REDUCE: the result of calling `func` (a kGlobal node) with `args` (a tuple).
NodePtr call_global(NodeFactory& nodes, const NodePtr& func, const NodePtr& args);

// BUILD: gives `target`, a numpy.dtype or numpy.ndarray made by call_global, its `state` (a tuple).
void build_numpy_object(NodeFactory& nodes, const NodePtr& target, const NodePtr& state);

// An empty array of the type that `dtype` (a kDtype node) describes.
NpyArray array_of_dtype(const ByteStream& in, const NodePtr& dtype);

}  // namespace vprbench::pickle_detail
