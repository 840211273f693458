#!/usr/bin/env bash
# rodyn quick start, step 2 of 2: run the whole test suite (after scripts/setup.sh).
# Usage: bash scripts/test.sh [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
[ -x "$build/bin/rodyn" ] || { echo "no build in $build: run bash scripts/setup.sh first"; exit 1; }
cmake --build "$build" -j2 > "$build.build.log" 2>&1 || { tail -50 "$build.build.log"; exit 1; }
ctest --test-dir "$build" -j2 --output-on-failure -LE slow
