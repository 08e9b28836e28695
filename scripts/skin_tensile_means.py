#!/usr/bin/python3
"""The skin laws against the tensile means of human back skin.

  skin_tensile_means.py <suture executable> <work folder> [figure.png]

Which unit has the published k1 of the skin GOH fit, and what does the
Demiray law calibrated to the same means give?  The program's answers.

Ni Annaidh et al. 2012 (Ann. Biomed. Eng. 40:1666-1678) give mu = 0.2014
MPa, k1 = 243.6, k2 = 0.1327, kappa_f = 0.1404 for human back skin; the
abstract does not state k1's unit.  This script runs the program's dermis
strip (tests/scenes/skin_strip_goh.prm: free uniaxial tension to 60%
strain, two fibre families at +-gamma to the pull) with k1 read in kPa and
in MPa, at several gamma, and sets the nominal stress-strain curves beside
the tensile means of the companion paper (Ni Annaidh et al. 2012, J. Mech.
Behav. Biomed. Mater. 5:139-148: initial slope 1.18 +- 0.88 MPa,
linear-region modulus 83.3 +- 34.9 MPa, strength 21.6 +- 8.4 MPa at a
failure strain of 54 +- 17%).  It also runs the strip with the Demiray
law calibrated to those means (tests/scenes/skin_strip_demiray.prm: mu =
1.18 MPa / 3, b = 5.81).  It prints, per run, the nominal stress at 54%
strain, the slope between 40% and 50% and the initial slope, and draws
the figure.
"""
import os
import re
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
SCENES = os.path.join(HERE, "..", "tests", "scenes")
sys.path.insert(0, SCENES)
from check_run import read_table  # noqa: E402

AREA = 0.005 * 0.002  # the strip's cross-section [m^2]
RUNS = [("kPa", 243.6e3, 0), ("kPa", 243.6e3, 41),
        ("MPa", 243.6e6, 57), ("MPa", 243.6e6, 59), ("MPa", 243.6e6, 61),
        ("demiray", None, None)]


def run(suture, work, unit, k1, gamma):
    if unit == "demiray":
        name = "strip_demiray"
        text = open(os.path.join(SCENES, "skin_strip_demiray.prm")).read()
    else:
        name = f"strip_k1_{unit}_{gamma}"
        text = open(os.path.join(SCENES, "skin_strip_goh.prm")).read()
        text = re.sub(r"set Fibre k1 *= .*", f"set Fibre k1 = {k1}", text)
        text = re.sub(r"set Fibre angles *= .*",
                      f"set Fibre angles = {gamma}, {-gamma}", text)
    text = re.sub(r"set Mesh file *= .*", "set Mesh file = "
                  + os.path.join(os.path.abspath(SCENES), "skin_strip.geo"),
                  text)
    text = re.sub(r"set Run name *= .*", f"set Run name = {name}", text)
    text = re.sub(r"set Test mode *= .*", "set Test mode = false", text)
    prm = os.path.join(work, name + ".prm")
    open(prm, "w").write(text)
    subprocess.run([suture, prm], cwd=work, check=True,
                   stdout=subprocess.DEVNULL)
    table, n = read_table(os.path.join(work, "runs", name, "increments.txt"))
    strain = [0.6 * f for f in table["load_factor"]]
    stress = [r / AREA / 1e6 for r in table["reaction_x1_x"]]
    return strain, stress


def at(strain, stress, e):
    for (e0, s0), (e1, s1) in zip(zip(strain, stress),
                                  zip(strain[1:], stress[1:])):
        if e0 <= e <= e1:
            return s0 + (s1 - s0) * (e - e0) / (e1 - e0)
    raise ValueError(e)


def main():
    suture, work = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
    figure = sys.argv[3] if len(sys.argv) > 3 else None
    os.makedirs(work, exist_ok=True)
    curves = []
    print("law, k1 unit  gamma  stress at 54% [MPa]  slope 40-50% [MPa]  "
          "initial slope [MPa]")
    for unit, k1, gamma in RUNS:
        strain, stress = run(suture, work, unit, k1, gamma)
        s54 = at(strain, stress, 0.54)
        slope = (at(strain, stress, 0.5) - at(strain, stress, 0.4)) / 0.1
        initial = stress[1] / strain[1]
        label = "demiray" if unit == "demiray" else f"GOH, {unit}"
        print(f"{label:12s} {gamma if gamma is not None else '':>6}  "
              f"{s54:19.3f}  {slope:18.2f}  {initial:19.3f}")
        curves.append((unit, gamma, strain, stress))
    print("tensile means (JMBBM 5:139): 21.6 +- 8.4 MPa at 54 +- 17%, "
          "linear-region modulus 83.3 +- 34.9 MPa, initial slope 1.18 +- "
          "0.88 MPa")
    if figure:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(6.4, 4.4))
        for unit, gamma, strain, stress in curves:
            if unit == "demiray":
                label, style = "Demiray, calibrated (mu 0.393 MPa, b 5.81)", "k-."
            else:
                label = f"GOH, k1 = 243.6 {unit}, fibres " + (
                    f"at +-{gamma} deg" if gamma else "along the pull")
                style = "--" if unit == "kPa" else "-"
            ax.plot([100 * e for e in strain], stress, style, label=label)
        ax.errorbar([54], [21.6], xerr=[17], yerr=[8.4], fmt="ko",
                    capsize=4, label="strength at failure strain (mean, SD)")
        ax.plot([30, 54], [21.6 - 83.3 * 0.24, 21.6], "k:",
                label="linear-region modulus 83.3 MPa")
        ax.set_xlabel("nominal strain [%]")
        ax.set_ylabel("nominal stress [MPa]")
        ax.set_xlim(0, 75)
        ax.set_ylim(0, 40)
        ax.legend(fontsize=7, loc="upper left")
        ax.set_title("Human back skin in uniaxial tension: the laws and the "
                     "tensile means", fontsize=9)
        fig.tight_layout()
        fig.savefig(figure, dpi=120)
        print("figure:", figure)


if __name__ == "__main__":
    main()
