#!/usr/bin/env bash
# Quick start, command 1: install what is missing, build the Release program
# incrementally and run a parameter file (default: parameters/v_wound.prm).
# Results go to output/<Run name>/ as set in the file.
#   bash scripts/run.sh [file.prm] [-- extra arguments for suture]
set -eu
top="$(cd "$(dirname "$0")/.." && pwd)"
source "$top/scripts/dependencies.sh"
suture_ensure_dependencies
suture_build Release "$top/build/release" --target suture
prm="${1:-$top/parameters/v_wound.prm}"
cd "$top"
exec "$top/build/release/suture" "$prm"
