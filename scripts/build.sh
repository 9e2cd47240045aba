#!/usr/bin/env bash
# Configures and builds vprbench into build/ (Release). Extra arguments go to cmake.
set -euo pipefail
cd "$(dirname "$0")/.."
# VPRBENCH_WERROR=ON in the environment (CI) makes every warning an error.
werror=(-DVPRBENCH_WERROR="${VPRBENCH_WERROR:-OFF}")
generator=()
command -v ninja >/dev/null && generator=(-G Ninja)
if [[ ! -f build/CMakeCache.txt ]]; then
  cmake -S . -B build "${generator[@]}" -DCMAKE_BUILD_TYPE=Release "${werror[@]}" "$@"
else
  cmake -S . -B build "${werror[@]}" "$@" >/dev/null
fi
cmake --build build --parallel "$(nproc)"
