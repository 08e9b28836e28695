#!/usr/bin/python3
"""Check a run's table (increments.txt) against conditions on its columns.

  check_run.py <run dir> <condition>...
  check_run.py <run dir>/path.txt <condition>...   (another table)

Each condition is a Python expression over the table's columns as numpy
arrays (e.g. "max(max_closed_gap) <= 1e-11"); `rows` is the number of rows,
`final(name)` the last value of a column and `column(name)` all of them.  Every condition is printed
with its values; the check fails if any is false.
"""
import os
import subprocess
import sys

import numpy as np


def run_scene(exe, work, name, text):
    """Write parameter file <work>/<name>.prm, run it there, return its table.

    The scene's Output section must write to runs/<name>.
    """
    prm = os.path.join(work, name + ".prm")
    with open(prm, "w") as f:
        f.write(text)
    subprocess.run([exe, prm], cwd=work, check=True, stdout=subprocess.DEVNULL)
    table, _ = read_table(os.path.join(work, "runs", name, "increments.txt"))
    return table


def read_table(path):
    names, rows = [], []
    for line in open(path):
        if line.startswith("#"):
            names.append(line.split(":", 1)[1].strip())
        elif line.strip():
            rows.append([float(v) for v in line.split()])
    data = np.array(rows, ndmin=2)
    return {n: data[:, i] for i, n in enumerate(names)}, len(rows)


def main():
    directory, conditions = sys.argv[1], sys.argv[2:]
    file = directory if directory.endswith(".txt") else \
        os.path.join(directory, "increments.txt")
    table, n = read_table(file)
    scope = dict(table)
    scope.update(rows=n, np=np, final=lambda c: table[c][-1],
                 column=lambda c: table[c],
                 max=np.max, min=np.min, all=np.all, abs=np.abs)
    failed = 0
    for c in conditions:
        ok = bool(eval(c, scope))
        print(("PASS " if ok else "FAIL ") + c)
        failed += not ok
    if failed:
        sys.exit(f"{failed} of {len(conditions)} conditions failed")


if __name__ == "__main__":
    main()
