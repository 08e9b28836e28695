#!/usr/bin/python3
"""Compare the final rows of two runs' tables, column by column.

  compare_runs.py <run dir a> <run dir b> <relative tolerance> <column>...

A column c passes when |a_c - b_c| <= tol * max(|a_c|, |b_c|, scale), the
scale being the largest |value| of the columns compared (so that values
near zero are judged against the others).
"""
import os
import sys

sys.path.insert(0, os.path.dirname(__file__))
from check_run import read_table  # noqa: E402


def main():
    a_dir, b_dir, tol, columns = sys.argv[1], sys.argv[2], float(sys.argv[3]), sys.argv[4:]
    a, _ = read_table(os.path.join(a_dir, "increments.txt"))
    b, _ = read_table(os.path.join(b_dir, "increments.txt"))
    scale = max(max(abs(a[c][-1]), abs(b[c][-1])) for c in columns)
    failed = 0
    for c in columns:
        x, y = a[c][-1], b[c][-1]
        ok = abs(x - y) <= tol * max(abs(x), abs(y), scale)
        print(f"{'PASS' if ok else 'FAIL'} {c}: {x:.10g} vs {y:.10g}")
        failed += not ok
    if failed:
        sys.exit(f"{failed} of {len(columns)} columns differ by more than {tol}")


if __name__ == "__main__":
    main()
