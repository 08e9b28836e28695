#!/usr/bin/env bash
# Quick start, command 2: install what is missing, build the Debug program
# (deal.II assertions on) incrementally and run the whole test suite.
#   bash scripts/test.sh [extra ctest arguments, e.g. -R geometry]
set -eu
top="$(cd "$(dirname "$0")/.." && pwd)"
source "$top/scripts/dependencies.sh"
suture_ensure_dependencies
bash "$top/scripts/check_format.sh"
suture_build Debug "$top/build/debug"
cd "$top/build/debug"
ctest -j "$(nproc)" --output-on-failure "$@"
