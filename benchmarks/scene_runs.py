"""Run the program on a scene derived from a base .prm and read its summary,
in a work folder that only ever removes its own files: what the benchmarks
(bite.py, contact.py, cook_membrane.py, scale.py) share.  Release build."""
import math
import os
import re
import subprocess
import sys
import time

MANIFEST = ".benchmark-manifest"


class WorkFolder:
    """A benchmark's folder, kept as the program keeps a run folder: every
    file the benchmark writes there is listed in MANIFEST before it is
    written.  A new benchmark run removes exactly the files of that list
    (the last run's) and keeps every other entry, such as the program's own
    run folders (which clean themselves) or a user's notes; a folder that
    holds entries but no list was not made by a benchmark and is refused,
    naming the option (exit 2), so that --work never points a benchmark at
    files it would overwrite."""

    def __init__(self, path, option="--work"):
        self.path = os.path.abspath(path)
        manifest = os.path.join(self.path, MANIFEST)
        if os.path.isdir(self.path) and os.listdir(self.path) and \
                not os.path.isfile(manifest):
            sys.exit(f"{option} = {path}: the folder holds files but no "
                     f"{MANIFEST}, so no benchmark made it; give an empty "
                     "or new folder, or an earlier benchmark's")
        os.makedirs(self.path, exist_ok=True)
        self.files = []
        if os.path.isfile(manifest):
            for name in open(manifest).read().split("\n"):
                f = os.path.join(self.path, name)
                if name and os.path.dirname(name) == "" and os.path.isfile(f):
                    os.remove(f)
        open(manifest, "w").close()

    def file(self, name):
        """The path of the benchmark's file name, listed before it is
        written."""
        if name not in self.files:
            self.files.append(name)
            with open(os.path.join(self.path, MANIFEST), "a") as f:
                f.write(name + "\n")
        return os.path.join(self.path, name)

    def write(self, name, text):
        """Write the benchmark's file name; its path."""
        path = self.file(name)
        with open(path, "w") as f:
            f.write(text)
        return path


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
    """Run the scene in the WorkFolder work; its DoFs, wall time, linear
    solves, CG iterations per solve, tangents not positive definite (and
    those made positive definite by the contact's convex tangent),
    stitch-force sum and its error against reference (or why it failed)."""
    prm = work.file(name + ".prm")
    write_prm(prm, base, sections, work.path, name)
    t0 = time.time()
    p = subprocess.run([*launcher, exe, prm], capture_output=True, text=True)
    wall = time.time() - t0
    out = p.stdout + p.stderr
    work.write(name + ".log", out)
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
    cost = re.search(r"(\d+) assemblies; assembly (\S+) s, linear solves "
                     r"(\S+) s", out)
    contact = re.search(r"Contact: search and penalty (\S+) s", out)
    total = sum(tensions)
    return dict(name=name, dofs=dofs[-1], wall=wall, solves=int(m.group(1)),
                cg=float(cg.group(1)) if cg else 0.0,
                indefinite=int(indefinite.group(1)) if indefinite else 0,
                convexified=int(convexified.group(1)) if convexified else 0,
                assemblies=int(cost.group(1)) if cost else 0,
                assembly_time=float(cost.group(2)) if cost else 0.0,
                solve_time=float(cost.group(3)) if cost else 0.0,
                contact_time=float(contact.group(1)) if contact else 0.0,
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
