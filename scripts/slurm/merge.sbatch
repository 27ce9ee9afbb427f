#!/usr/bin/env bash
# Merges the shards of a manobra batch into one JUnit and one JSON file (after the array).
# Environment: OUT (results directory), MANOBRA (the binary).
#SBATCH --job-name=manobra-merge
#SBATCH --output=manobra-merge-%j.out
set -euo pipefail
: "${OUT:?OUT is the results directory}"
MANOBRA=${MANOBRA:-manobra}
# Exit 0 when every job of every shard passed, 1 otherwise, 2 when a shard is missing.
exec "$MANOBRA" batch merge "$OUT"/shard-*.json --junit "$OUT/junit.xml" --json "$OUT/results.json"
