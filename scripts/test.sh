#!/usr/bin/env bash
# Runs every test of a build made by scripts/setup.sh.  Usage: bash scripts/test.sh
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=${BUILD_DIR:-build}
ctest --test-dir "${BUILD_DIR}" --output-on-failure -j 2 --timeout 600
