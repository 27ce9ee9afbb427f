#!/usr/bin/env bash
# Installs everything manobra needs to build, test and benchmark on Debian 12.
# Idempotent: packages already present are left as they are. Run as root.
set -euo pipefail

packages=(
  # toolchain
  build-essential cmake ninja-build pkg-config git
  # clang for the sanitizer builds and libFuzzer (runtimes, llvm-symbolizer for readable reports)
  clang libclang-rt-14-dev llvm
  # naming check (scripts/tidy.sh, docs/style.md)
  clang-tidy
  # planning: OMPL, plus the Boost libraries Debian's libompl-dev links but does not pull in
  libompl-dev libboost-serialization-dev libboost-filesystem-dev libboost-system-dev
  libboost-program-options-dev
  # world: OctoMap, FCL, Eigen
  liboctomap-dev libfcl-dev libeigen3-dev libccd-dev
  # libraries: CLI, JSON, formatting, YAML specs, SQLite (bench database)
  libcli11-dev nlohmann-json3-dev libfmt-dev libyaml-cpp-dev libsqlite3-dev libexpected-dev
  # tests and benchmarks
  libgtest-dev libgmock-dev libbenchmark-dev
  # batch: a local Slurm cluster for the Slurm test (slurmctld, slurmd, munge)
  slurm-wlm munge
  # pictures: SVG rendering of mission graphs; cairo draws run pictures and bench plots (PNG, SVG);
  # libpng writes the run pictures' PNG
  graphviz libcairo2-dev libpng-dev
  # bench: OMPL's ompl_benchmark_statistics, the reference for the Planner Arena database schema
  ompl-demos
  # service: Boost.Beast (header-only in Boost); the monitor's browser tests drive Debian's
  # Chromium headless (tests/web)
  libboost-dev chromium
)
# The monitor's libraries come from npm. A machine that has Node.js with its own npm (such as
# NodeSource's nodejs, which bundles npm and conflicts with Debian's npm package) keeps it;
# Debian's nodejs and npm are installed only where there is no npm at all.
if ! command -v npm >/dev/null 2>&1; then
  packages+=(nodejs npm)
fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if ((${#missing[@]})); then
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y --no-install-recommends "${missing[@]}"
fi

# The monitor's JavaScript libraries (three.js, Graphviz in WASM) and, for its tests,
# playwright-core: the versions pinned in service/web/package-lock.json, served by manobra itself.
web="$(cd "$(dirname "$0")/.." && pwd)/service/web"
if [[ ! -d $web/node_modules || $web/package-lock.json -nt $web/node_modules ]]; then
  (cd "$web" && npm ci --no-audit --no-fund)
fi
