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
Where the study ran with 'Error estimate/Stitch forces = true' (a column
estimated_error_<quantity>), each discretisation gets a second, dotted curve
in its colour: the relative error the program estimated for itself,
|estimated error| / |quantity|, which needs no reference.  The script prints
one line per curve drawn (label, points, last wall time and error).
Needs Debian's python3-matplotlib (system python3).
"""
import argparse
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import run_manifest  # noqa: E402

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
    """{discretisation: [(wall, dofs, error, estimated)]} in the order of
    the rows; estimated is the relative estimated error, None without one."""
    out = {}
    key = "error_" + quantity
    for r in rows:
        if key not in r:
            sys.exit(f"plot_study.py: no column '{key}' in the table")
        estimated = r.get("estimated_error_" + quantity)
        value = float(r[quantity])
        relative = None
        if estimated not in (None, "") and value != 0:
            relative = abs(float(estimated)) / abs(value)
        out.setdefault(r["discretisation"], []).append(
            (float(r["wall_time"]), int(r["dofs"]), float(r[key]), relative))
    return out


def finite_positive(x):
    return x is not None and math.isfinite(x) and x > 0


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("folder")
    ap.add_argument("--quantity", default="tension_sum")
    ap.add_argument("--out")
    a = ap.parse_args()
    data = curves(read_study(a.folder), a.quantity)
    fig, axes = plt.subplots(1, 2, figsize=SIZE)
    for label, points in data.items():
        uniform = "uniform" in label
        colour = None
        pts = [p for p in points if p[2] > 0]
        if pts:
            style = "-o" if uniform else "--s"
            line, = axes[0].loglog([p[0] for p in pts], [p[2] for p in pts],
                                   style, label=label)
            axes[1].loglog([p[1] for p in pts], [p[2] for p in pts], style,
                           color=line.get_color(), label=label)
            colour = line.get_color()
            print(f"curve {label}: {len(pts)} points, last at "
                  f"{pts[-1][0]:.3g} s, error {pts[-1][2]:.3g}")
        est = [p for p in points if finite_positive(p[3])]
        if est:
            marker = "o" if uniform else "s"
            kw = dict(ls=":", marker=marker, mfc="none", label=f"{label}, estimated")
            if colour is not None:
                kw["color"] = colour
            line, = axes[0].loglog([p[0] for p in est], [p[3] for p in est], **kw)
            kw["color"] = line.get_color()
            axes[1].loglog([p[1] for p in est], [p[3] for p in est], **kw)
            print(f"curve {label}, estimated: {len(est)} points, last at "
                  f"{est[-1][0]:.3g} s, error {est[-1][3]:.3g}")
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
    run_manifest.record(out)
    fig.savefig(out, dpi=DPI)
    print(f"Written {out}")


if __name__ == "__main__":
    main()
