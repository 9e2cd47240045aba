#pragma once
// Folding one ONNX node of a simple op whose inputs are all constant. Includes libonnx's headers (through
// onnx_constants.h), so only the ONNX sources of CMakeLists.txt may include it.
#include <optional>
#include <vector>

#include "vprbench/technique/cnn/onnx_constants.h"

namespace vprbench::cnn {

// The value of `node` (of the default domain) computed from its constant inputs, `in` (nullptr: an absent
// optional input, named ""). The ops: Add, Sub, Mul, Div, Pow, Equal, Where (numpy broadcasting), Neg, Sqrt,
// Reciprocal (floating types), Cast, ConstantOfShape, Unsqueeze, Squeeze, Reshape, Concat, Gather and Slice.
// nullopt: not folded (another op, a case not handled, more than kMaxFoldedValues values).
std::optional<OnnxConst> fold_onnx_node(const onnx::NodeProto& node, const std::vector<const OnnxConst*>& in);

}  // namespace vprbench::cnn
