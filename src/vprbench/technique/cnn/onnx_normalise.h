#pragma once
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace vprbench::cnn {

// What normalise_onnx changed, for messages and tests.
struct OnnxNormalisation {
  std::vector<std::uint8_t> bytes;      // the normalised ModelProto
  int identities_removed = 0;           // Identity nodes, their consumers rewired
  int clips_rewritten = 0;              // Clip nodes whose constant min/max inputs became attributes
  int constants_folded = 0;             // nodes replaced by initializers (Constant, Shape of a static shape, ...)
  std::vector<std::string> folded_ops;  // op types folded, each once, in the order first met

  bool changed() const { return identities_removed + clips_rewritten + constants_folded > 0; }
  // "removed 47 Identity; 2 Clip min/max inputs -> attributes; folded 7 constant nodes (Constant, Shape, ...)".
  std::string summary() const;
};

// Rewrites an ONNX model as PyTorch's exporter writes it into a graph OpenCV 4.6's importer takes:
//  1. removes Identity nodes (the exporter writes one per shared weight), rewiring their consumers; an Identity
//     that writes a graph output renames its producer's output instead, so the graph outputs keep their names;
//  2. folds constant subgraphs into initializers: Constant nodes, Shape of a value whose shape ONNX shape
//     inference knows statically, and nodes of simple ops (Add, Sub, Mul, Div, Pow, Neg, Sqrt, Reciprocal,
//     Equal, Where, Cast, Gather, Concat, Unsqueeze, Squeeze, Reshape, Slice, ConstantOfShape) whose inputs are
//     all constant, up to 16M values each;
//  3. turns Clip's min/max inputs (opset >= 11) into the min/max attributes when they are constant;
//  4. drops initializers no node uses any more.
// The model's other fields are kept as they were. Throws vprbench::Error naming `name` when the bytes are not
// an ONNX ModelProto.
OnnxNormalisation normalise_onnx(std::span<const std::uint8_t> bytes, const std::string& name);

}  // namespace vprbench::cnn
