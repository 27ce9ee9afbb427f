#!/usr/bin/env bash
# Checks the naming rules of docs/style.md (.clang-tidy: readability-identifier-naming) with
# clang-tidy-14 over the project's own .cpp files, using the build's compile_commands.json.
# Exits non-zero on any finding.
#
#   scripts/tidy.sh            the files changed since `git merge-base HEAD origin/main` (or, when
#                              there is no origin/main or it is HEAD, the files of the last commit)
#   scripts/tidy.sh --all      every .cpp file of the project
#   scripts/tidy.sh FILE...    the given files
#
# Why changed files by default: the whole tree took 17 minutes on a shared 2-core machine (each
# file parses OMPL, FCL, OctoMap or Eigen headers), too long for every test run; headers are
# checked through the .cpp files that include them. BUILD_DIR names the build (default build/);
# JOBS the parallel clang-tidy processes (default nproc).
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${BUILD_DIR:-build}
jobs=${JOBS:-$(nproc)}
tidy=${CLANG_TIDY:-clang-tidy-14}
db="$build_dir/compile_commands.json"
[ -f "$db" ] || { echo "tidy.sh: $db not found (configure the build first)" >&2; exit 2; }

if [ $# -gt 0 ] && [ "$1" = --all ]; then
  mapfile -t files < <(git ls-files '*.cpp')
elif [ $# -gt 0 ]; then
  files=("$@")
else
  # On a clone of main itself (CI) the merge base is HEAD: then the last commit's files.
  if base=$(git merge-base HEAD origin/main 2>/dev/null) && [ "$base" != "$(git rev-parse HEAD)" ]; then
    range="$base"
  else
    range="HEAD~1"
  fi
  mapfile -t files < <(git diff --name-only --diff-filter=d "$range" -- '*.cpp' '*.h')
fi

# Headers are checked through the sources that include them: a changed header pulls in every
# .cpp of its module's directory tree that names it.
sources=()
for f in "${files[@]}"; do
  case $f in
  *.cpp) sources+=("$f") ;;
  *.h) mapfile -t -O "${#sources[@]}" sources < <(git grep -l -F "$(basename "$f")" -- '*.cpp') ;;
  esac
done
# Only what the build compiles (the database knows it), each once.
mapfile -t sources < <(printf '%s\n' "${sources[@]}" | sort -u | while read -r f; do
  [ -n "$f" ] && [ -f "$f" ] && grep -q "\"file\": \"[^\"]*/$f\"" "$db" && echo "$f"
done)
if [ ${#sources[@]} -eq 0 ]; then
  echo "tidy.sh: no source to check"
  exit 0
fi
echo "tidy.sh: checking ${#sources[@]} file(s) with $tidy ($jobs jobs)"

out=$(mktemp)
tmp_db=$(mktemp -d)
trap 'rm -rf "$out" "$tmp_db"' EXIT
# The test targets use GCC precompiled headers, which clang cannot read: check them without
# (every test source includes what it uses).
sed -e 's| -Winvalid-pch||g' -e 's| -include [^ ]*/cmake_pch\.hxx||g' "$db" >"$tmp_db/compile_commands.json"
# Findings in the project's own headers only (never in OMPL's, FCL's, Eigen's, ...).
header_filter="^$PWD/(mission|world|planning|batch|cli|tests|bench|examples)/"
printf '%s\n' "${sources[@]}" | xargs -P "$jobs" -n 4 "$tidy" -p "$tmp_db" --quiet \
  "--header-filter=$header_filter" --extra-arg=-Wno-unknown-warning-option >"$out" 2>/dev/null ||
  true
if grep -q 'readability-identifier-naming' "$out"; then
  # a header's finding shows once per file that includes it: each once
  grep 'readability-identifier-naming' "$out" | sort -u >&2
  echo "tidy.sh: $(grep 'readability-identifier-naming' "$out" | sort -u | wc -l) naming finding(s)" >&2
  exit 1
fi
if grep -q 'error:' "$out"; then
  grep 'error:' "$out" | head -20 >&2
  echo "tidy.sh: clang-tidy could not check some files" >&2
  exit 1
fi
echo "tidy.sh: clean"
