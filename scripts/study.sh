#!/usr/bin/env bash
# A refinement study in one command: build the Release program, run a
# parameter file with a 'Refinement study' section (default:
# parameters/refinement_study.prm) and plot its error against wall time and
# DoFs.  Results: <Directory>/<Run name>/refinement_study.{txt,csv} and
# error_vs_cost.png, as set in the file.
#   bash scripts/study.sh [file.prm]
set -eu
top="$(cd "$(dirname "$0")/.." && pwd)"
source "$top/scripts/dependencies.sh"
suture_ensure_dependencies
suture_build Release "$top/build/release" --target suture
prm="${1:-$top/parameters/refinement_study.prm}"
cd "$top"
folder="$("$top/build/release/suture" --run-directory "$prm")"
status=0
"$top/build/release/suture" "$prm" || status=$?
if [ -f "$folder/refinement_study.csv" ]; then
  /usr/bin/python3 "$top/scripts/plot_study.py" "$folder"
fi
exit $status
