#!/usr/bin/env bash
# rodyn quick start, step 1 of 2: install the Debian 12 packages rodyn needs, configure, build,
# and run the main job on the bundled model. Usage: bash scripts/setup.sh [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}

packages=(build-essential cmake pkg-config libeigen3-dev liburdfdom-dev nlohmann-json3-dev
          libcli11-dev libyaml-cpp-dev libgtest-dev libgmock-dev libbenchmark-dev
          liborocos-kdl-dev libkdl-parser-dev libmujoco-dev gnuplot-nox python3)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  if [ "$(id -u)" -eq 0 ]; then
    echo "== installing: ${missing[*]}"
    apt-get update -qq
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${missing[@]}"
  else
    echo "rodyn needs these Debian packages. Run:"
    echo "  sudo apt-get install -y ${missing[*]}"
    echo "then run this script again."
    exit 1
  fi
fi

echo "== configuring ($build, Release)"
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release > "$build.configure.log" 2>&1 || { cat "$build.configure.log"; exit 1; }
echo "== building (2 jobs)"
cmake --build "$build" -j2 > "$build.build.log" 2>&1 || { tail -50 "$build.build.log"; exit 1; }

echo "== rodyn info + rodyn eval on the bundled planar 3R arm"
"$build/bin/rodyn" info examples/models/planar_3r.urdf
"$build/bin/rodyn" eval examples/models/planar_3r.urdf --samples examples/models/planar_3r_samples.json \
  --frame tool --out "$build/planar_3r_eval.json" --summary

echo "== main job: rodyn demo (controllers on the shared robot models, simulated)"
"$build/bin/rodyn" demo --out "$build/demo"
