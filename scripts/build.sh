#!/usr/bin/env bash
# Configures and builds manobra into build/ (or $BUILD_DIR). Extra arguments go to cmake.
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${BUILD_DIR:-build}
# Optimised without debug information by default (-g makes the build a good deal slower);
# BUILD_TYPE=RelWithDebInfo or Debug for a debugger.
cmake -S . -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=${BUILD_TYPE:-Release} \
  "-DCMAKE_CXX_FLAGS_RELEASE=-O2 -DNDEBUG" "$@" >/dev/null
cmake --build "$build_dir" --parallel "$(nproc)"
