#!/usr/bin/env bash
# Installs what is missing, builds with warnings as errors, and runs the whole test suite.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
BUILD_DIR=${BUILD_DIR:-build} bash scripts/build.sh -DMANOBRA_WERROR=ON -DMANOBRA_BUILD_TESTS=ON -DMANOBRA_BUILD_BENCH=ON
ctest --test-dir "${BUILD_DIR:-build}" --no-tests=error --output-on-failure --parallel "$(nproc)" --timeout 600
