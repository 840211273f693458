#!/usr/bin/env bash
# rodyn quick start, step 1 of 2: install the Debian 12 packages rodyn needs, configure, build,
# and run the main job on the bundled model. Usage: bash scripts/setup.sh [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}

packages=(build-essential cmake pkg-config libeigen3-dev liburdfdom-dev nlohmann-json3-dev
          libcli11-dev libyaml-cpp-dev libgtest-dev libgmock-dev libbenchmark-dev
          liborocos-kdl-dev libkdl-parser-dev libmujoco-dev gnuplot-nox python3 clang-format
          pybind11-dev python3-dev python3-numpy python3-pytest python3-yaml python3-distributed valgrind)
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

# Compact progress from the output of `cmake --build` (make's "[ NN%] Building CXX object
# <dir>/CMakeFiles/<target>.dir/<file>.o", ninja's "[N/M] ..."): "[ NN%] <target>: <file>" and
# "[ NN%] linking <file>", as one updating line on a terminal, else one line per step (CI logs).
# Compiler messages are not shown here: they are in the log, and its tail is printed on failure.
build_progress() {
  local line step pct=0 width=0 shown=0 esc=$'\e'
  local re_esc="^(.*)$esc\\[[0-9;]*[A-Za-z](.*)\$"
  local re_make='^\[ *([0-9]+)%\] (.*)$' re_ninja='^\[([0-9]+)/([0-9]+)\] (.*)$'
  local re_obj='^Building [A-Z]+ object (.*/)?CMakeFiles/([^/]+)\.dir/(.*)\.o(bj)?$'
  if [ -t 1 ]; then
    width=$(stty size </dev/tty 2>/dev/null) || width=
    width=${width##* }
    [[ $width =~ ^[0-9]+$ ]] && [ "$width" -gt 20 ] || width=80
  fi
  while IFS= read -r line || [ -n "$line" ]; do
    while [[ $line =~ $re_esc ]]; do line=${BASH_REMATCH[1]}${BASH_REMATCH[2]}; done
    if [[ $line =~ $re_make ]]; then
      pct=${BASH_REMATCH[1]} step=${BASH_REMATCH[2]}
    elif [[ $line =~ $re_ninja ]] && [ "${BASH_REMATCH[2]}" -gt 0 ]; then
      pct=$(( 100 * BASH_REMATCH[1] / BASH_REMATCH[2] )) step=${BASH_REMATCH[3]}
    else
      continue
    fi
    case $step in
      "Built target "* | "Scanning dependencies"* | "Consolidate compiler"*) continue ;;
      Linking*) step="linking ${step##* }" ;;
      *) if [[ $step =~ $re_obj ]]; then step="${BASH_REMATCH[2]}: ${BASH_REMATCH[3]}"; fi ;;
    esac
    printf -v line '[%3d%%] %s' "$pct" "$step"
    if [ "$width" -gt 0 ]; then
      printf '\r\033[K%s' "${line:0:width-1}"
      shown=1
    else
      printf '%s\n' "$line"
    fi
  done
  if [ "$shown" -eq 1 ]; then printf '\n'; fi
}

echo "== configuring ($build, Release)"
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DRODYN_PYTHON=ON > "$build.configure.log" 2>&1 || { cat "$build.configure.log"; exit 1; }
echo "== building (2 jobs; full log: $build.build.log)"
start=$SECONDS
codes=(0 0 0)
cmake --build "$build" -j2 2>&1 | tee "$build.build.log" | build_progress || codes=("${PIPESTATUS[@]}")
if [ "${codes[0]}" -ne 0 ]; then
  echo "== build failed (exit ${codes[0]}); last 50 lines of $build.build.log:"
  tail -50 "$build.build.log"
  exit 1
fi
if [ "${codes[1]}" -ne 0 ] || [ "${codes[2]}" -ne 0 ]; then
  echo "== could not write $build.build.log or show the build progress (exit codes ${codes[*]})"
  exit 1
fi
echo "== built in $(( (SECONDS - start) / 60 ))m$(( (SECONDS - start) % 60 ))s"

echo "== rodyn info + rodyn eval on the bundled planar 3R arm"
"$build/bin/rodyn" info examples/models/planar_3r.urdf
"$build/bin/rodyn" eval examples/models/planar_3r.urdf --samples examples/models/planar_3r_samples.json \
  --frame tool --out "$build/planar_3r_eval.json" --summary

echo "== main job: rodyn demo (controllers on the shared robot models, simulated)"
"$build/bin/rodyn" demo --out "$build/demo"
