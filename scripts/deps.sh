#!/usr/bin/env bash
# cohbench — install the Debian 12 packages the build needs (sourced by ./cohbench and ./run-tests).
# As root: installs what is missing (apt-get). Not root: prints the exact apt-get line and fails.
#
# Why each package: cmake/ninja-build/g++/git build; libeigen3-dev (least squares, linear algebra),
# libgsl-dev (roots, quadrature, Bessel functions), libboost-dev (odeint) and
# libboost-program-options-dev (GNU long options), libgtest-dev (unit tests), libbenchmark-dev
# (benchmarks), gnuplot-nox (figures), libtoml11-dev (scene files: a maintained, header-only TOML
# parser with line numbers in its errors), nlohmann-json3-dev (JSON output: the standard C++ JSON
# library), libfftw3-dev (the gas pressure solve's FFT preconditioner: real-to-complex 3-D
# transforms of any size, 8x faster than Eigen's bundled kissfft on the riser grid), clang +
# libclang-rt-14-dev (libFuzzer and its sanitizer runtimes).
COHBENCH_PACKAGES=(cmake ninja-build g++ git pkg-config libeigen3-dev libgsl-dev libboost-dev
  libboost-program-options-dev libgtest-dev libbenchmark-dev gnuplot-nox libtoml11-dev
  nlohmann-json3-dev libfftw3-dev clang libclang-rt-14-dev)

cohbench_ensure_deps() {
  local missing=()
  local p
  for p in "${COHBENCH_PACKAGES[@]}"; do
    if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
      missing+=("$p")
    fi
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  if [ "$(id -u)" -ne 0 ]; then
    echo "cohbench: missing Debian packages. Install them with:" >&2
    echo "  sudo apt-get install -y ${missing[*]}" >&2
    return 2
  fi
  echo "cohbench: installing ${missing[*]}" >&2
  export DEBIAN_FRONTEND=noninteractive
  if ! { apt-get update -qq && apt-get install -y -qq --no-install-recommends "${missing[@]}"; } >&2; then
    echo "cohbench: apt-get install failed" >&2
    return 2
  fi
}

# cohbench_build PRESET [targets...]: configure if needed, build what is stale; log to build/PRESET.log.
cohbench_build() {
  local preset=$1
  shift
  local root
  root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
  local dir="$root/build/$preset"
  local log="$root/build/$preset.log"
  mkdir -p "$root/build"
  if [ ! -f "$dir/CMakeCache.txt" ]; then
    if ! (cd "$root" && cmake --preset "$preset") >"$log" 2>&1; then
      echo "cohbench: configure ($preset) failed; last lines of $log:" >&2
      tail -n 30 "$log" >&2
      return 3
    fi
  fi
  local jobs
  jobs=$(nproc 2>/dev/null || echo 2)
  local targets=()
  local t
  for t in "$@"; do targets+=(--target "$t"); done
  if ! cmake --build "$dir" -j "$jobs" "${targets[@]}" >"$log" 2>&1; then
    echo "cohbench: build ($preset) failed; last lines of $log:" >&2
    grep -E "error|FAILED" "$log" | head -n 20 >&2
    tail -n 20 "$log" >&2
    return 3
  fi
}
