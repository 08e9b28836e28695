#!/usr/bin/env bash
# The resolved parameter file a run writes is exactly what it ran with:
# run <suture> on <run dir>/parameters.prm in an empty <work> folder and
# require the new table to equal the old one row by row (compare_runs.py
# --every-row to <tol>, the columns given).
#   rerun_resolved.sh <suture> <python> <compare_runs.py> <run dir> <work>
#                     <tol> <column>...
set -eu
exe="$1"; python="$2"; compare="$3"; run="$4"; work="$5"; tol="$6"; shift 6
rm -rf "$work"; mkdir -p "$work"; cd "$work"
"$exe" "$run/parameters.prm" > stdout
dir=$(sed -n "s/^ *set Directory *= *\([^ #]*\).*/\1/p" "$run/parameters.prm" | head -1)
name=$(sed -n "s/^ *set Run name *= *\([^ #]*\).*/\1/p" "$run/parameters.prm" | head -1)
"$python" "$compare" --every-row "$run" "$work/$dir/$name" "$tol" "$@"
