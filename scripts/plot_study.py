#!/usr/bin/python3
"""Speed-versus-error plot of a refinement study.

  python3 scripts/plot_study.py <study folder> [--quantity tension_sum]
                                [--out FILE]

Reads <study folder>/refinement_study.csv (written by a run of a .prm with
a 'Refinement study' section) and writes <study folder>/error_vs_cost.png
(or FILE): the relative error of the quantity against the study's
reference, log-log, against the wall time so far (left) and against the
DoFs (right), one curve per discretisation, with the tolerances of the
study's report as horizontal lines and, shaded, the band below the
reference's own relative uncertainty (errors there are not resolved).  Runs whose error is 0 (the reference
itself, when it could not be extrapolated) are left out of the log axes.
Needs Debian's python3-matplotlib (system python3).
"""
import argparse
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

SIZE = (11, 4.5)
DPI = 150
TOLERANCES = (0.01, 0.001)


def read_study(folder):
    with open(os.path.join(folder, "refinement_study.csv")) as f:
        return list(csv.DictReader(f))


def reference_uncertainty(folder, quantity):
    """relative uncertainty of the reference value, 0 if unknown"""
    path = os.path.join(folder, "reference.csv")
    if not os.path.exists(path):
        return 0.0
    for r in csv.DictReader(open(path)):
        if r["quantity"] == quantity and float(r["value"]) != 0:
            return float(r["uncertainty"]) / abs(float(r["value"]))
    return 0.0


def curves(rows, quantity):
    """{discretisation: [(wall, dofs, error)]} in the order of the rows."""
    out = {}
    key = "error_" + quantity
    for r in rows:
        if key not in r:
            sys.exit(f"plot_study.py: no column '{key}' in the table")
        out.setdefault(r["discretisation"], []).append(
            (float(r["wall_time"]), int(r["dofs"]), float(r[key])))
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("folder")
    ap.add_argument("--quantity", default="tension_sum")
    ap.add_argument("--out")
    a = ap.parse_args()
    data = curves(read_study(a.folder), a.quantity)
    fig, axes = plt.subplots(1, 2, figsize=SIZE)
    for label, points in data.items():
        pts = [p for p in points if p[2] > 0]
        if not pts:
            continue
        style = "-o" if "uniform" in label else "--s"
        axes[0].loglog([p[0] for p in pts], [p[2] for p in pts], style,
                       label=label)
        axes[1].loglog([p[1] for p in pts], [p[2] for p in pts], style,
                       label=label)
    band = reference_uncertainty(a.folder, a.quantity)
    for ax, xlabel in zip(axes, ("wall time so far [s]", "DoFs")):
        for t in TOLERANCES:
            ax.axhline(t, color="grey", lw=0.8, ls=":")
        if band > 0:
            ax.axhspan(ax.get_ylim()[0], band, color="grey", alpha=0.15,
                       label=f"reference uncertainty {100 * band:.2g}%")
        ax.set_xlabel(xlabel)
        ax.set_ylabel(f"relative error of {a.quantity}")
        ax.grid(True, which="both", lw=0.3)
        ax.legend()
    fig.suptitle(f"Refinement study {os.path.basename(os.path.normpath(a.folder))}:"
                 f" error of {a.quantity} against cost")
    fig.tight_layout()
    out = a.out or os.path.join(a.folder, "error_vs_cost.png")
    fig.savefig(out, dpi=DPI)
    print(f"Written {out}")


if __name__ == "__main__":
    main()
