"""Run the program on a scene derived from a base .prm and read its summary:
what the benchmarks (bite.py, contact.py) share.  Release build."""
import math
import os
import re
import subprocess
import time


def write_prm(path, base, sections, work, name):
    """A .prm that includes base, sets sections {section: {entry: value}}
    and writes its run to work/name without VTU."""
    with open(path, "w") as f:
        f.write(f"include {base}\n")
        for section, entries in sections.items():
            f.write(f"subsection {section}\n")
            for k, v in entries.items():
                f.write(f"  set {k} = {v}\n")
            f.write("end\n")
        f.write("subsection Output\n"
                f"  set Directory = {work}\n  set Run name = {name}\n"
                "  set Write VTU = false\nend\n")


def run(exe, base, work, name, sections, reference, launcher=()):
    """Run the scene; its DoFs, wall time, linear solves, CG iterations per
    solve, tangents not positive definite (and those made positive definite
    by the contact's convex tangent), stitch-force sum and its error
    against reference (or why it failed)."""
    prm = os.path.join(work, name + ".prm")
    write_prm(prm, base, sections, work, name)
    t0 = time.time()
    p = subprocess.run([*launcher, exe, prm], capture_output=True, text=True)
    wall = time.time() - t0
    out = p.stdout + p.stderr
    with open(os.path.join(work, name + ".log"), "w") as f:
        f.write(out)
    if p.returncode != 0:
        why = re.search(r"(Solve failed: .{0,200}?)(\. [A-Z]|$)", out, re.M)
        return dict(name=name, failed=f"exit {p.returncode}" +
                    (f": {why.group(1)}" if why else ""), wall=wall)
    tensions = [float(x) for x in
                re.findall(r"stitch\s+\d+\s+tension\s+(\S+) N/m", out)]
    dofs = [int(x) for x in re.findall(r"\], (\d+) DoFs,", out)]
    m = re.search(r"Newton: (\d+) linear solves", out)
    cg = re.search(r"; ([0-9.]+) CG iterations per solve", out)
    indefinite = re.search(r"; (\d+) tangents not positive definite", out)
    convexified = re.search(r"; (\d+) tangents positive definite once", out)
    total = sum(tensions)
    return dict(name=name, dofs=dofs[-1], wall=wall, solves=int(m.group(1)),
                cg=float(cg.group(1)) if cg else 0.0,
                indefinite=int(indefinite.group(1)) if indefinite else 0,
                convexified=int(convexified.group(1)) if convexified else 0,
                sum=total, error=abs(total - reference) / reference)


def time_at(rows, e):
    """Wall time at error e, log-log between the two levels around it."""
    for lo, hi in zip(rows, rows[1:]):
        if lo["error"] >= e >= hi["error"] > 0:
            w = math.log(e / lo["error"]) / math.log(hi["error"] / lo["error"])
            return math.exp(math.log(lo["wall"]) +
                            w * (math.log(hi["wall"]) - math.log(lo["wall"])))
    return None


def richardson(sums):
    """The limit and order (in h, halved per level) of the last three
    values, or None where they do not converge monotonically."""
    q0, q1, q2 = sums[-3:]
    if (q0 - q1) * (q1 - q2) <= 0:
        return None
    order = math.log((q0 - q1) / (q1 - q2)) / math.log(2)
    return q2 - (q1 - q2) / (2 ** order - 1), order
