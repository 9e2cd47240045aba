#!/usr/bin/env bash
# One command from a fresh clone: install what is missing, build, and run the built-in demo
# (a synthetic two-traversal dataset, evaluated with HOG and CoHOG end to end).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh -DVPRBENCH_BUILD_TESTS=OFF
exec build/vprbench demo "$@"
