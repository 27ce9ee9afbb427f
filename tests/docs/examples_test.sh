#!/usr/bin/env bash
# Every marked example in README.md and docs/*.md runs as written. A marker is an HTML comment
# on the line just before a fenced block:
#   <!-- example -->             a shell block: each `manobra …` command (with its `\` lines)
#                                runs and must exit 0
#   <!-- example: exit N -->     the same, each command must exit N
#   <!-- example: mission -->    a mission text: `manobra check` must find it clean
#   <!-- example: batch -->      a batch spec: `manobra batch` must run it and every case pass
# Commands run from a scratch copy of missions/ and maps/ (outputs never land in the sources),
# with `manobra` the built binary. At least MIN_EXAMPLES must be found: no silent pass.
#   examples_test.sh MANOBRA SOURCE_DIR WORK MIN_EXAMPLES
set -uo pipefail
manobra=$1 src=$2 work=$3 min=$4
rm -rf "$work" && mkdir -p "$work/bin" || exit 1
cp -r "$src/missions" "$src/maps" "$work/" || exit 1
ln -s "$(realpath "$manobra")" "$work/bin/manobra"
export PATH="$work/bin:$PATH"
mkdir -p "$work/out"
failures=0 count=0

# Prints "FILE<TAB>LINE<TAB>KIND" for each marker, then the block's lines, then a lone \x1e.
extract() {
  awk -v file="$1" '
    /^<!-- example(: [a-z0-9 ]+)? -->$/ {
      kind = $0; sub(/ -->$/, "", kind); sub(/^<!-- example:? ?/, "", kind)
      if (kind == "") kind = "run"
      want = NR + 1; next
    }
    NR == want && /^```/ { inblock = 1; printf "%s\t%d\t%s\n", file, NR, kind; next }
    inblock && /^```/ { inblock = 0; printf "\x1e\n"; next }
    inblock { print }
  ' "$1"
}

run_block() {  # FILE LINE KIND BLOCKFILE
  local file=$1 line=$2 kind=$3 block=$4 expect=0
  case $kind in
    "exit "*) expect=${kind#exit } ;;
  esac
  case $kind in
    mission)
      cp "$block" "$work/example.mis"
      if ! (cd "$work" && manobra check example.mis >"$work/example.out" 2>&1); then
        echo "FAILED: $file:$line: the mission example does not check clean:"
        sed 's/^/  /' "$work/example.out"
        return 1
      fi ;;
    batch)
      cp "$block" "$work/missions/example_spec.yaml"
      if ! (cd "$work/missions" && manobra batch example_spec.yaml -j 2 >"$work/example.out" 2>&1); then
        echo "FAILED: $file:$line: the batch example does not pass:"
        sed 's/^/  /' "$work/example.out" | tail -20
        return 1
      fi ;;
    *)
      # Join continuation lines, drop comments, keep the manobra commands.
      local cmd n=0
      while IFS= read -r cmd; do
        [ -z "$cmd" ] && continue
        n=$((n + 1))
        (cd "$work" && eval "$cmd") >"$work/example.out" 2>&1
        local got=$?
        if [ "$got" != "$expect" ]; then
          echo "FAILED: $file:$line: \`$cmd\` exited $got (expected $expect):"
          sed 's/^/  /' "$work/example.out" | tail -20
          return 1
        fi
      done < <(sed -e ':a' -e '/\\$/N; s/\\\n//; ta' "$block" | sed 's/[[:space:]]#.*$//' |
               grep -E '^[[:space:]]*manobra ')
      if [ "$n" = 0 ]; then
        echo "FAILED: $file:$line: the example has no manobra command"
        return 1
      fi ;;
  esac
  return 0
}

for doc in "$src/README.md" "$src"/docs/*.md; do
  rel=${doc#"$src/"}
  block="$work/block.txt" header=""
  while IFS= read -r l; do
    if [ -z "$header" ]; then
      header=$l
      : >"$block"
    elif [ "$l" = $'\x1e' ]; then
      IFS=$'\t' read -r f n k <<<"$header"
      count=$((count + 1))
      if run_block "$rel" "$n" "$k" "$block"; then
        echo "ok: $rel:$n ($k)"
      else
        failures=$((failures + 1))
      fi
      header=""
    else
      printf '%s\n' "$l" >>"$block"
    fi
  done < <(extract "$doc")
done

echo "$count examples, $failures failed"
if [ "$count" -lt "$min" ]; then
  echo "FAILED: only $count marked examples found (at least $min expected)"
  exit 1
fi
[ "$failures" = 0 ]
