#!/usr/bin/python3
"""Force against fibre angle from wound-orientation studies.

  plot_orientation_study.py <figure.png> <label>=<orientation_study.csv> ...

Each study is a run of a .prm with an 'Orientation study' section (e.g.
parameters/orientation_study_v.prm); its orientation_study.csv holds per
angle of the fibres to the wound's long axis the final stitch-force sum,
the largest peak tension, the strain energy and (with a loading phase) the
wound's mean gape under pre-tension.  The figure draws the final sum and
the largest peak against the angle for every study, each relative to its
value at 0 degrees (fibres along the wound), and the gape where a study
has one.
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import run_manifest  # noqa: E402


def main():
    if len(sys.argv) < 3 or any("=" not in a for a in sys.argv[2:]):
        sys.exit(__doc__)
    studies = []
    for arg in sys.argv[2:]:
        label, path = arg.split("=", 1)
        rows = sorted(csv.DictReader(open(path)),
                      key=lambda r: float(r["angle"]))
        studies.append((label, rows))
    gapes = [s for s in studies if "gape_mean" in s[1][0]]
    fig, axes = plt.subplots(1, 2 if gapes else 1,
                             figsize=(10 if gapes else 5.5, 4),
                             squeeze=False)
    ax = axes[0][0]
    for label, rows in studies:
        angle = [float(r["angle"]) for r in rows]
        for key, style, what in (("tension_sum", "o-", "final sum"),
                                 ("peak_max", "s--", "largest peak")):
            v = [abs(float(r[key])) for r in rows]
            ax.plot(angle, [x / v[0] for x in v], style,
                    label="%s, %s" % (label, what))
    ax.set_xlabel("fibres to the wound's long axis [degrees]")
    ax.set_ylabel("stitch force / its value at 0 degrees")
    ax.set_xticks(range(0, 91, 15))
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    if gapes:
        ax = axes[0][1]
        for label, rows in gapes:
            angle = [float(r["angle"]) for r in rows]
            ax.plot(angle, [float(r["gape_mean"]) for r in rows], "o-",
                    label=label)
        ax.set_xlabel("fibres to the wound's long axis [degrees]")
        ax.set_ylabel("mean gape under pre-tension alone [mm]")
        ax.set_xticks(range(0, 91, 15))
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    fig.tight_layout()
    run_manifest.record(sys.argv[1])
    fig.savefig(sys.argv[1], dpi=120)
    print("written", sys.argv[1])


if __name__ == "__main__":
    main()
