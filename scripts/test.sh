#!/usr/bin/env bash
# Installs what is missing, then builds and runs the whole test suite three ways:
#   1. GCC, warnings as errors (-Wall -Wextra -Wpedantic -Werror), tests and benchmarks built,
#      then scripts/tidy.sh (naming, docs/style.md) over the changed files;
#   2. clang with AddressSanitizer + UndefinedBehaviorSanitizer, the whole suite under them;
#   3. clang with ThreadSanitizer, the engine's and the world's concurrent parts.
# STAGES picks some of them (default "gcc asan tsan"); BUILD_DIR names the first build's directory.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh

stages=${STAGES:-gcc asan tsan}
jobs=$(nproc)
ctest_args=(--no-tests=error --output-on-failure --parallel "$jobs" --timeout 600)
# Sanitizer builds: optimised enough to run the suite quickly, line tables for readable reports.
san_flags=(-DCMAKE_BUILD_TYPE=Release "-DCMAKE_CXX_FLAGS_RELEASE=-O1 -gline-tables-only"
           -DMANOBRA_WERROR=ON -DMANOBRA_BUILD_TESTS=ON -DMANOBRA_BUILD_BENCH=OFF)
stage() { printf '\n== %s (%s)\n' "$1" "$(date -u +%H:%M:%S)"; }
# Each stage's wall time, printed at its end and again, all together, at the end of the run.
times=()
stage_start=0
begin() { stage "$1"; stage_start=$SECONDS; }
end() {
  local took=$((SECONDS - stage_start))
  printf '== %s: %d min %02d s\n' "$1" $((took / 60)) $((took % 60))
  times+=("$(printf '%-5s %3d min %02d s' "$1" $((took / 60)) $((took % 60)))")
}

for s in $stages; do
  case $s in
  gcc)
    begin "GCC, warnings as errors"
    BUILD_DIR=${BUILD_DIR:-build} bash scripts/build.sh -DMANOBRA_WERROR=ON \
      -DMANOBRA_BUILD_TESTS=ON -DMANOBRA_BUILD_BENCH=ON
    # Naming (docs/style.md) on the files changed since origin/main, with the build's database.
    tidy_start=$SECONDS
    BUILD_DIR=${BUILD_DIR:-build} bash scripts/tidy.sh
    echo "tidy: $((SECONDS - tidy_start)) s wall"
    ctest --test-dir "${BUILD_DIR:-build}" "${ctest_args[@]}"
    end gcc
    ;;
  asan)
    begin "clang, AddressSanitizer + UndefinedBehaviorSanitizer"
    CC=clang CXX=clang++ cmake -S . -B build-asan -G Ninja "${san_flags[@]}" \
      -DMANOBRA_SANITIZE=address,undefined >/dev/null
    cmake --build build-asan --parallel "$jobs"
    ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:strict_string_checks=1} \
      LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$PWD/scripts/sanitizers/lsan.supp} \
      UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1} \
      ctest --test-dir build-asan "${ctest_args[@]}"
    end asan
    ;;
  tsan)
    begin "clang, ThreadSanitizer: the engine (workers, real time, guarded calls) and the world"
    CC=clang CXX=clang++ cmake -S . -B build-tsan -G Ninja "${san_flags[@]}" \
      -DMANOBRA_SANITIZE=thread >/dev/null
    cmake --build build-tsan --parallel "$jobs" --target manobra_mission_engine_thread_tests manobra_world_tests
    TSAN_OPTIONS=${TSAN_OPTIONS:-halt_on_error=1:second_deadlock_stack=1} \
      ctest --test-dir build-tsan "${ctest_args[@]}" -R '^(threads\.|Dynamic\.|Collision\.)'
    end tsan
    ;;
  *)
    echo "unknown stage '$s' (gcc, asan, tsan)" >&2
    exit 2
    ;;
  esac
done

printf '\n== wall time per stage\n'
printf '%s\n' "${times[@]}"
printf 'total %3d min %02d s\n' $((SECONDS / 60)) $((SECONDS % 60))
