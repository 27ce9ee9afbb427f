#!/usr/bin/env bash
# Builds the libFuzzer targets (tests/fuzz) with clang into build-fuzz/ and runs each for SECONDS
# (default 600) on its corpus. A crash, leak, timeout or out-of-memory input is minimised and kept
# in tests/fuzz/regressions/<target>/, which the normal build's fuzz_replay_<target> tests replay.
#   scripts/fuzz.sh [SECONDS] [TARGET...]      (targets: mission value octomap vehicle batch bench
#                                                scenario points; default all)
# Environment: FUZZ_JOBS targets at once (default: nproc), FUZZ_NICE niceness (default 10),
# BUILD_DIR (default build-fuzz), FUZZ_BUILD=0 to skip the build.
# Per target it prints the executions, the coverage (cov/ft) and the crashes found.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
seconds=${1:-600}
shift || true
all=(mission value octomap vehicle batch bench scenario points)
targets=("$@")
[[ ${#targets[@]} -eq 0 ]] && targets=("${all[@]}")
build=${BUILD_DIR:-build-fuzz}
jobs=${FUZZ_JOBS:-$(nproc)}
niceness=${FUZZ_NICE:-10}

declare -A dict=([mission]=mission.dict [vehicle]=spec.dict [batch]=spec.dict [bench]=spec.dict
                 [scenario]=spec.dict [points]=spec.dict)

if [[ ${FUZZ_BUILD:-1} != 0 ]]; then
  CC=clang CXX=clang++ cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DMANOBRA_BUILD_FUZZ=ON -DMANOBRA_BUILD_BENCH=OFF >/dev/null
  nice -n "$niceness" ninja -C "$build" -j"$(nproc)" "${targets[@]/#/fuzz_}"
fi

run_one() {
  local t=$1 exe="$build/tests/fuzz/fuzz_$1"
  local corpus="$build/corpus/$t" art="$build/artifacts/$t/" log="$build/logs/$t.log"
  mkdir -p "$corpus" "$art" "$build/tmp/$t"
  cp -n tests/fuzz/corpus/"$t"/* "$corpus"/ 2>/dev/null || true
  local extra=()
  [[ -n ${dict[$t]:-} ]] && extra+=("-dict=tests/fuzz/${dict[$t]}")
  [[ -d tests/fuzz/regressions/$t ]] && extra+=("tests/fuzz/regressions/$t")
  # -timeout: an input slower than 10 s is a hang; -rss_limit_mb: more than 2 GiB is unbounded.
  # -fork=1 with -ignore_*: a crash is kept as an artifact and fuzzing goes on for the full time.
  # New inputs go to the working corpus only (the first directory); the repository is read only.
  TMPDIR="$build/tmp/$t" nice -n "$niceness" "$exe" "$corpus" tests/fuzz/corpus/"$t" \
    -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
    -fork=1 -ignore_crashes=1 -ignore_timeouts=1 -ignore_ooms=1 -artifact_prefix="$art" \
    "${extra[@]}" >"$log" 2>&1 || true
}

# What a crash is, for keeping one input per distinct failure: the sanitizer's summary line, the
# failed property, or the first frame of the stack.
signature() {
  local out
  out=$("$build/tests/fuzz/fuzz_$1" -timeout=10 -rss_limit_mb=2048 -artifact_prefix="$build/tmp/" "$2" 2>&1 || true)
  grep -m1 -o 'SUMMARY: .*\|property failed: .*\|ERROR: libFuzzer: [a-z-]*' <<<"$out" ||
    grep -m1 -o ' in [^ ]*' <<<"$out" || echo unknown
}

mkdir -p "$build/logs"
running=0
for t in "${targets[@]}"; do
  run_one "$t" &
  running=$((running + 1))
  if ((running >= jobs)); then
    wait -n || true
    running=$((running - 1))
  fi
done
wait

status=0
printf '%-9s %8s %12s %8s %8s %s\n' target seconds executions cov ft 'crashes (distinct)'
for t in "${targets[@]}"; do
  log="$build/logs/$t.log"
  last=$(grep -E '^#[0-9]+: cov:' "$log" | tail -1 || true)
  execs=$(sed -E 's/^#([0-9]+):.*/\1/' <<<"$last")
  cov=$(grep -oE 'cov: [0-9]+' <<<"$last" | awk '{print $2}')
  ft=$(grep -oE 'ft: [0-9]+' <<<"$last" | awk '{print $2}')
  secs=$(grep -oE 'time: [0-9]+s' <<<"$last" | grep -oE '[0-9]+')
  found=0 distinct=0
  declare -A seen=()
  for a in "$build/artifacts/$t"/*; do
    [[ -f $a ]] || continue
    found=$((found + 1))
    kind=$(basename "$a" | cut -d- -f1)
    sig=$(signature "$t" "$a")
    if [[ -z ${seen[$sig]:-} ]]; then
      seen[$sig]=1
      distinct=$((distinct + 1))
      out="$build/artifacts/$t.min-$(basename "$a")"
      if [[ $kind == crash || $kind == leak ]]; then
        "$build/tests/fuzz/fuzz_$t" -minimize_crash=1 -max_total_time=60 -timeout=10 \
          -rss_limit_mb=2048 -artifact_prefix="$build/tmp/" -exact_artifact_path="$out" "$a" >"$build/logs/$t.minimize.log" 2>&1 ||
          true
      fi
      [[ -f $out ]] || out=$a
      mkdir -p tests/fuzz/regressions/"$t"
      cp "$out" tests/fuzz/regressions/"$t/$kind-$(sha1sum "$out" | cut -c1-16)"
      echo "$t: $sig -> tests/fuzz/regressions/$t/$kind-$(sha1sum "$out" | cut -c1-16)"
    fi
    mkdir -p "$build/artifacts/kept"
    mv "$a" "$build/artifacts/kept/$t-$(basename "$a")"
  done
  unset seen
  ((found > 0)) && status=1
  printf '%-9s %8s %12s %8s %8s %s\n' "$t" "${secs:-?}" "${execs:-?}" "${cov:-?}" "${ft:-?}" \
    "$found ($distinct)"
done
((status == 0)) || echo "crashes were kept in tests/fuzz/regressions/ (logs in $build/logs/)"
exit $status
