#include "vprbench/cli/allocator.h"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#if VPRBENCH_WITH_MIMALLOC
#include <sys/mman.h>

#include <mimalloc.h>
#endif

namespace vprbench::cli {

#if VPRBENCH_WITH_MIMALLOC
namespace {

// Address space, not memory: a page only costs once it is touched.
constexpr std::size_t kArenaBytes = std::size_t{4} << 30;
constexpr std::size_t kArenaAlign = std::size_t{64} << 20;  // mimalloc's segments and 2 MiB pages both divide it

bool g_arena_given = false;

// One large region of address space offered for transparent huge pages, handed to mimalloc as its first arena.
// mimalloc's own large-page option only reaches the segments it maps after start-up; this covers them all.
bool give_huge_page_arena() {
  void* raw = mmap(nullptr, kArenaBytes + kArenaAlign, PROT_READ | PROT_WRITE,
                   MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE, -1, 0);
  if (raw == MAP_FAILED) return false;
  const auto begin = reinterpret_cast<std::uintptr_t>(raw);
  const std::uintptr_t aligned = (begin + kArenaAlign - 1) & ~(kArenaAlign - 1);
  void* start = reinterpret_cast<void*>(aligned);
  if (madvise(start, kArenaBytes, MADV_HUGEPAGE) != 0) return false;  // THP off: leave mimalloc as it is
  return mi_manage_os_memory(start, kArenaBytes, /*is_committed=*/true, /*is_large=*/false, /*is_zero=*/true,
                             /*numa_node=*/-1);
}

// mimalloc gave the main thread its first segment at start-up, before the arena existed, and keeps serving the
// main thread from it: offer that mapping for huge pages too (the thread that runs main also encodes and matches).
void advise_main_thread_segment() {
  void* probe = mi_malloc(64);
  const auto address = reinterpret_cast<std::uintptr_t>(probe);
  std::ifstream maps("/proc/self/maps");
  std::string line;
  while (std::getline(maps, line)) {
    unsigned long begin = 0, end = 0;
    if (std::sscanf(line.c_str(), "%lx-%lx", &begin, &end) != 2 || address < begin || address >= end) continue;
    madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
    break;
  }
  mi_free(probe);
}

}  // namespace
#endif

void tune_allocator() {
#if VPRBENCH_WITH_MIMALLOC
  // A user's own MIMALLOC_* settings win.
  if (std::getenv("MIMALLOC_LARGE_OS_PAGES") == nullptr) {
    mi_option_enable(mi_option_large_os_pages);
    g_arena_given = give_huge_page_arena();
    if (g_arena_given) advise_main_thread_segment();
  }
  // Freed memory goes back to the system after 25 ms by default, and then faults in again page by page when a
  // technique allocates its next batch of descriptors: keep it for 10 s instead.
  if (std::getenv("MIMALLOC_DECOMMIT_DELAY") == nullptr) mi_option_set(mi_option_decommit_delay, 10000);
#endif
}

const char* allocator_description() {
#if VPRBENCH_WITH_MIMALLOC
  if (g_arena_given) return "mimalloc (2 MiB pages)";
  return mi_option_is_enabled(mi_option_large_os_pages) ? "mimalloc (2 MiB pages after start-up)" : "mimalloc";
#else
  return "glibc malloc";
#endif
}

}  // namespace vprbench::cli
