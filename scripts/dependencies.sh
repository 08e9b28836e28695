#!/usr/bin/env bash
# Make sure the Debian 12 packages this project needs are installed.
# Sourced by scripts/run.sh and scripts/test.sh.  Installs what is missing when
# run as root; otherwise prints the exact apt-get line and stops.
# libopenblas0-pthread: an optimised BLAS for the direct solvers (CHOLMOD,
# UMFPACK); the program runs it on one thread (see single_threaded_blas())
SUTURE_PACKAGES=(libdeal.ii-dev libopenblas0-pthread openmpi-bin libeigen3-dev gmsh numdiff cmake g++ ccache
                 python3-meshio python3-matplotlib)
# only the format check of the test suite needs it (scripts/test.sh)
SUTURE_DEVELOPER_PACKAGES=(clang-format)

# suture_ensure_dependencies [extra packages...]
suture_ensure_dependencies()
{
  local missing=()
  for p in "${SUTURE_PACKAGES[@]}" "$@"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" \
      || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0

  local line="apt-get update && apt-get install -y ${missing[*]}"
  if [ "$(id -u)" -ne 0 ]; then
    echo "Missing Debian packages: ${missing[*]}" >&2
    echo "Install them as root with:" >&2
    echo "  $line" >&2
    exit 1
  fi
  echo "Installing missing Debian packages: ${missing[*]}"
  apt-get update -q && DEBIAN_FRONTEND=noninteractive apt-get install -y -q "${missing[@]}" \
    || { echo "apt-get failed; run: $line" >&2; exit 1; }
}

# Configure (once) and build one build type incrementally.
#   suture_build <Debug|Release> <build dir> [targets...]
suture_build()
{
  local type="$1" dir="$2"; shift 2
  local top; top="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
  cmake -S "$top" -B "$dir" -DCMAKE_BUILD_TYPE="$type" >/dev/null \
    || { echo "cmake configure failed in $dir" >&2; exit 1; }
  cmake --build "$dir" -j "$(nproc)" "$@" || { echo "build failed in $dir" >&2; exit 1; }
}
