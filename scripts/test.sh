#!/usr/bin/env bash
# Runs every test, installing and building first where that is not done yet (scripts/setup.sh,
# which skips in seconds what is already done). Arguments go to ctest, e.g. -R BvhReader.
# Usage: bash scripts/test.sh [ctest arguments]      (env: BUILD_DIR=build, JOBS=2)
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=${BUILD_DIR:-build}
bash scripts/setup.sh
echo "== testing"
ctest --test-dir "${BUILD_DIR}" --output-on-failure -j 2 --timeout 600 "$@"
