#!/usr/bin/env bash
# One command from a fresh clone: install what is missing, build, and run every test.
# Tests that need the read-only shared/ folder beside the checkout (real datasets and reference outputs)
# skip with a visible reason where it is absent; set VPRBENCH_SHARED to point elsewhere.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh --test
scripts/build.sh -DVPRBENCH_BUILD_TESTS=ON
cd build
ctest --output-on-failure --parallel "$(nproc)" "$@"
