#pragma once

namespace vprbench::cli {

// Sets the CLI's memory allocator up for large buffers, before the first command runs. Built with mimalloc
// (libmimalloc-dev), the binary allocates through it, and this asks for its memory in 2 MiB transparent huge
// pages: an evaluation touches a few hundred MB of fresh descriptors, float64 copies and image buffers, and one
// fault per 4 KiB page cost about a fifth of an end-to-end corridor run on the virtual machines we measure on
// (bench/README.md). Honours a MIMALLOC_LARGE_OS_PAGES the user set. Without mimalloc it does nothing.
void tune_allocator();

// "mimalloc (2 MiB pages)", "glibc malloc", ...: what tune_allocator() set up, for VPRBENCH_PHASES.
const char* allocator_description();

}  // namespace vprbench::cli
