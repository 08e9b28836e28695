#!/usr/bin/python3
"""Compare two runs' tables, column by column.

  compare_runs.py [--every-row] <run dir a> <run dir b> <relative tolerance>
                  <column>...

By default the final rows are compared: a column c passes when
|a_c - b_c| <= tol * max(|a_c|, |b_c|, scale), the scale being the largest
|value| of the columns compared (so that values near zero are judged
against the others).  With --every-row the two tables must have the same
increments and every row is compared (the same run on another number of
MPI ranks); the scale of a column is then its own largest |value| over the
rows (a displacement is not judged against a force).  A column given as 'tension_*' stands for
every column of that prefix the tables have; 'cells' and 'dofs' must agree
exactly.  A study's folder (one run per subfolder) is compared subfolder by
subfolder.
"""
import os
import sys

sys.path.insert(0, os.path.dirname(__file__))
from check_run import read_table  # noqa: E402

EXACT = ("cells", "dofs", "increment")


def expand(patterns, table):
    columns = []
    for p in patterns:
        if p.endswith("*"):
            columns += [c for c in table if c.startswith(p[:-1])]
        elif p in table:
            columns.append(p)
        else:
            sys.exit(f"compare_runs.py: no column '{p}' in the tables")
    return columns


def runs_of(a_dir, b_dir):
    """The run folders to compare: the two given, or, for a study (whose
    folder holds one run per subfolder), each subfolder of a with its
    namesake in b."""
    if os.path.isfile(os.path.join(a_dir, "increments.txt")):
        return [(a_dir, b_dir)]
    subs = sorted(d for d in os.listdir(a_dir)
                  if os.path.isfile(os.path.join(a_dir, d, "increments.txt")))
    if not subs:
        sys.exit(f"no increments.txt in {a_dir} nor in its subfolders")
    return [(os.path.join(a_dir, d), os.path.join(b_dir, d)) for d in subs]


def main():
    args = sys.argv[1:]
    every_row = args and args[0] == "--every-row"
    if every_row:
        args = args[1:]
    a_dir, b_dir, tol, patterns = args[0], args[1], float(args[2]), args[3:]
    failed = 0
    for a_run, b_run in runs_of(a_dir, b_dir):
        if (a_run, b_run) != (a_dir, b_dir):
            print(f"-- {os.path.basename(a_run)}")
        failed += compare(a_run, b_run, tol, patterns, every_row)
    if failed:
        sys.exit(f"{failed} values differ by more than {tol}")


def compare(a_dir, b_dir, tol, patterns, every_row):
    a, rows_a = read_table(os.path.join(a_dir, "increments.txt"))
    b, rows_b = read_table(os.path.join(b_dir, "increments.txt"))
    columns = expand(patterns, a)
    if every_row:
        if rows_a != rows_b or list(a["increment"]) != list(b["increment"]):
            sys.exit(f"the tables have other increments ({rows_a} and "
                     f"{rows_b} rows)")
        rows = range(rows_a)
    else:
        rows = [-1]
    failed = 0
    measured = [c for c in columns if c not in EXACT]
    if every_row:
        scales = {c: max(abs(a[c]).max(), abs(b[c]).max()) for c in measured}
    for r in rows:
        if not every_row:
            scale = max(max(abs(a[c][r]), abs(b[c][r])) for c in measured)
            scales = dict.fromkeys(measured, scale)
        for c in columns:
            x, y = a[c][r], b[c][r]
            limit = (0 if c in EXACT else
                     tol * max(abs(x), abs(y), scales[c]))
            ok = abs(x - y) <= limit
            if every_row and ok:
                continue
            where = f"row {r}: " if every_row else ""
            print(f"{'PASS' if ok else 'FAIL'} {where}{c}: {x:.10g} vs "
                  f"{y:.10g}")
            failed += not ok
    if every_row and not failed:
        print(f"PASS {len(columns)} columns agree in all {len(rows)} rows "
              f"to {tol:g}: {' '.join(columns)}")
    return failed


if __name__ == "__main__":
    main()
