#!/usr/bin/env bash
# The pytest suite (python/tests) under AddressSanitizer and UndefinedBehaviorSanitizer: builds the module and the
# CLI with -DVPRBENCH_SANITIZE=ON into build-asan/ (Debug), then runs /usr/bin/python3, which is not sanitized
# itself, with the sanitizer runtimes preloaded (they must come first in the process). Leak detection is off:
# CPython keeps its interned objects and modules until exit, which LeakSanitizer reports by the thousand.
# Any ASan or UBSan report aborts the test process, so a pass means no report. Extra arguments go to pytest
# (e.g. -k 'not torch'). JOBS (default 1) sets the build's parallelism. docs/python.md, "Build and install".
set -euo pipefail
cd "$(dirname "$0")/.."
if [[ ! -f build-asan/CMakeCache.txt ]]; then
  generator=()
  command -v ninja >/dev/null && generator=(-G Ninja)
  cmake -S . -B build-asan "${generator[@]}" -DCMAKE_BUILD_TYPE=Debug -DVPRBENCH_SANITIZE=ON -DVPRBENCH_BUILD_BENCH=OFF
fi
cmake --build build-asan --target _vprbench vprbench --parallel "${JOBS:-1}"
# The runtimes of the compiler that built build-asan/.
compiler=$(sed -n 's/^CMAKE_CXX_COMPILER:[A-Z]*=//p' build-asan/CMakeCache.txt)
preload="$("${compiler:-c++}" -print-file-name=libasan.so) $("${compiler:-c++}" -print-file-name=libubsan.so)"
export LD_PRELOAD="$preload"
export ASAN_OPTIONS="detect_leaks=0:abort_on_error=1${ASAN_OPTIONS:+:$ASAN_OPTIONS}"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1${UBSAN_OPTIONS:+:$UBSAN_OPTIONS}"
export PYTHONPATH=build-asan/python
export VPRBENCH_BINARY=build-asan/vprbench
exec /usr/bin/python3 -m pytest python/tests -q -rs -p no:cacheprovider "$@"
