#pragma once
// The pickle virtual machine: it interprets opcodes as data only, on a stack of nodes with a memo and MARKs. The
// globals it meets are resolved by pickle_numpy_globals.h, every node is made by a NodeFactory, and every argument
// is read through a ByteStream, so that what a hostile file can make it allocate stays bounded.
#include "vprbench/io/pickle_byte_stream.h"
#include "vprbench/io/pickle_nodes.h"

namespace vprbench::pickle_detail {

// Runs the pickle in `in` up to its STOP opcode and returns the object then on top of the stack.
NodePtr run_pickle_machine(ByteStream& in, NodeFactory& nodes);

}  // namespace vprbench::pickle_detail
