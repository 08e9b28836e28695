#!/usr/bin/env bash
# The speed and scale benchmark (not a test): install what is missing, build
# the Release program and run benchmarks/scale.py (arguments passed on, see
# its --help).  Results: output/benchmarks/scale/results.md.
#   bash scripts/benchmark.sh [--levels 3,4,5,6] [--levels-3d 1,2] ...
set -eu
top="$(cd "$(dirname "$0")/.." && pwd)"
source "$top/scripts/dependencies.sh"
suture_ensure_dependencies
suture_build Release "$top/build/release" --target suture
exec /usr/bin/python3 "$top/benchmarks/scale.py" --exe "$top/build/release/suture" "$@"
