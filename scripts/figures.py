#!/usr/bin/python3
"""Figures of a run without ParaView: the seed paper's Figures 2-5 and more.

  python3 scripts/figures.py <run folder> [--increment N] [--out DIR]
                                          [--format png|pdf|svg]

Reads the run's VTU series (solution.pvd, serial .vtu or MPI .pvtu with
its pieces; 2D, or the front face z = 0 of a 3D run) with meshio and its
table (increments.txt), and writes figures into <run folder>/figures/ (or
DIR), PNG by default:

  von_mises.png
      the von Mises stress [kPa] on the deformed section with its outline
      (the wound faces drawn as lines)
  displacement_x.png, displacement_y.png, displacement_magnitude.png
      contours of u_x, u_y and |u| [mm] on the deformed section with its
      outline (Figs. 2-4)
  principal_stress.png
      first principal Cauchy stress vectors near the suturing site (Fig. 5):
      arrows along sigma_1 at the cell centres, coloured and scaled by the
      cell average of sigma_1 [kPa], with a scale key; the peak point value
      is in the title
  stitch_forces.png
      the tension of every stitch [N/m] over the load (stitches closed)
  top_surface.png
      the deformed skin surface profile (vertical displacement u_y of the
      top surface [mm] against x [mm]) after each stitch
  summary.json
      the values the figures show, read back from the VTU of the increment
      (default: the last one)

Every plotted value is read from the files; nothing is recomputed.  Needs
Debian's python3-matplotlib and python3-meshio (system python3).
"""
import argparse
import json
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import matplotlib.tri as mtri  # noqa: E402
from matplotlib.collections import LineCollection  # noqa: E402
import meshio  # noqa: E402

import run_manifest  # noqa: E402
import numpy as np  # noqa: E402

DPI = 150
# (width, height) in inches of each figure; pixels = inches x DPI
SIZES = {
    "von_mises.png": (10, 3.2),
    "displacement_x.png": (10, 3.2),
    "displacement_y.png": (10, 3.2),
    "displacement_magnitude.png": (10, 3.2),
    "principal_stress.png": (8, 5),
    "stitch_forces.png": (7, 4.5),
    "top_surface.png": (8, 4.5),
}


def read_parameters(run):
    """The geometry entries of the run's resolved parameters.prm."""
    text = open(os.path.join(run, "parameters.prm")).read()
    values = {}
    for key in ("Length", "Height", "Notch depth", "Wound centre", "Number of sites"):
        m = re.search(r"set " + re.escape(key) + r"\s*=\s*([-+0-9.eE]+)", text)
        values[key] = float(m.group(1))
    return values


def read_series(run):
    text = open(os.path.join(run, "solution.pvd")).read()
    return [(float(t), f) for t, f in
            re.findall(r'<DataSet timestep="([^"]+)"[^>]*file="([^"]+)"', text)]


def read_table(run):
    names, rows = [], []
    for line in open(os.path.join(run, "increments.txt")):
        if line.startswith("#"):
            names.append(line.split(":", 1)[1].strip())
        elif line.strip():
            rows.append([float(v) for v in line.split()])
    data = np.array(rows, ndmin=2)
    return {n: data[:, i] for i, n in enumerate(names)}


def read_pieces(run, name):
    """meshio meshes of a .vtu, or of every piece a .pvtu names."""
    path = os.path.join(run, name)
    if not name.endswith(".pvtu"):
        return [meshio.read(path)]
    text = open(path).read()
    pieces = re.findall(r'<Piece\s+Source="([^"]+)"', text)
    if not pieces:
        sys.exit(f"{path}: a .pvtu that names no piece")
    return [meshio.read(os.path.join(os.path.dirname(path), p)) for p in pieces]


class Frame:
    """One increment's output: points X (reference, 2D), quads (the cells of
    2D, the front-face quads z = z_min of 3D) and point fields by name."""

    def __init__(self, run, name):
        points, quads, fields, offset = [], [], {}, 0
        for m in read_pieces(run, name):
            P = m.points
            q = [c.data for c in m.cells if c.type == "quad"]
            if q:
                q = np.vstack(q)
            else:
                hexes = np.vstack([c.data for c in m.cells if c.type == "hexahedron"])
                # VTK hexahedron: vertices 0-3 are the face z = min of the
                # cell; keep the cells on the section's front face
                z0 = P[:, 2].min() if P.shape[1] > 2 else 0.0
                face = hexes[:, :4]
                front = np.all(np.abs(P[face, 2] - z0) < 1e-9 * max(1.0, np.ptp(P)), axis=1)
                q = face[front]
            points.append(P[:, :2])
            quads.append(q + offset)
            for k, v in m.point_data.items():
                fields.setdefault(k, []).append(np.asarray(v))
            offset += len(P)
        self.X = np.vstack(points)
        self.quads = np.vstack(quads)
        self.fields = {k: np.concatenate(v) for k, v in fields.items()}
        self.u = self.fields["displacement"][:, :2]

    def field(self, name):
        return self.fields[name]


def load_vtu(run, name):
    f = Frame(run, name)
    return f, f.X, f.u, f.quads


def triangulation(x, quads):
    tris = np.vstack([quads[:, [0, 1, 2]], quads[:, [0, 2, 3]]])
    return mtri.Triangulation(x[:, 0] * 1e3, x[:, 1] * 1e3, tris)


def outline(X, quads):
    """The boundary edges of the mesh, as pairs of point indices: the edges
    of one quad only, with coincident points (each cell has its own) merged
    by their reference position."""
    scale = 1e-7 * np.ptp(X)
    key = np.round(X / scale).astype(np.int64)
    _, ids = np.unique(key, axis=0, return_inverse=True)
    ids = ids.ravel()
    edges = {}
    for q in quads:
        for a, b in ((0, 1), (1, 2), (2, 3), (3, 0)):
            e = tuple(sorted((ids[q[a]], ids[q[b]])))
            edges.setdefault(e, []).append((q[a], q[b]))
    return np.array([v[0] for v in edges.values() if len(v) == 1])


def new_figure(name):
    return plt.figure(figsize=SIZES[name], dpi=DPI)


FORMAT = "png"


def save(fig, out, name):
    path = os.path.join(out, os.path.splitext(name)[0] + "." + FORMAT)
    run_manifest.record(path)
    fig.savefig(path, dpi=DPI)
    plt.close(fig)
    return path


def contour(out, name, x, quads, values, label, title, edges=None, cmap="viridis",
            clip=None):
    """Filled contours on the deformed mesh; with @p clip the levels end at
    that percentile of the values (the stress singularities at the apex and
    the stitches would leave one colour for the rest), the rest shown as
    'extend max'."""
    fig = new_figure(name)
    ax = fig.add_axes([0.07, 0.16, 0.78, 0.72])
    cax = fig.add_axes([0.88, 0.16, 0.02, 0.72])
    levels, extend = 20, "neither"
    if clip is not None:
        top = np.percentile(values, clip)
        if top > values.min():
            levels, extend = np.linspace(values.min(), top, 21), "max"
            title += f"\n(colours to the {clip:g}th percentile, {top:.4g}; max {values.max():.4g})"
    tc = ax.tricontourf(triangulation(x, quads), values, levels=levels, cmap=cmap,
                        extend=extend)
    if edges is not None and len(edges):
        # the deformed outline: the section and the wound faces as lines
        ax.add_collection(LineCollection(x[edges] * 1e3, colors="k", linewidths=0.6))
    fig.colorbar(tc, cax=cax, label=label)
    ax.set_aspect("equal")
    ax.set_xlabel("x [mm] (deformed)")
    ax.set_ylabel("y [mm]")
    ax.set_title(title)
    return save(fig, out, name)


def antisymmetry(X, u, xc, L):
    """max |u_x(p) + u_x(p')| and |u_y(p) - u_y(p')| [mm] over points p whose
    mirror image p' about x = xc is a point of the VTU; None if none is."""
    key = {tuple(np.round(p / (1e-7 * L)).astype(np.int64)): i for i, p in enumerate(X)}
    dx = dy = 0.0
    found = False
    for i, p in enumerate(X):
        j = key.get(tuple(np.round(np.array([2 * xc - p[0], p[1]]) / (1e-7 * L)).astype(np.int64)))
        if j is None:
            continue
        found = True
        dx = max(dx, abs(u[i, 0] + u[j, 0]))
        dy = max(dy, abs(u[i, 1] - u[j, 1]))
    return [float(dx * 1e3), float(dy * 1e3)] if found else None


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("run")
    ap.add_argument("--increment", type=int, default=-1)
    ap.add_argument("--out", default=None)
    ap.add_argument("--format", default="png", choices=["png", "pdf", "svg"])
    args = ap.parse_args()
    global FORMAT
    FORMAT = args.format
    run = args.run
    out = args.out or os.path.join(run, "figures")
    os.makedirs(out, exist_ok=True)
    run_manifest.record(out)

    geo = read_parameters(run)
    L, H, d, xc = geo["Length"], geo["Height"], geo["Notch depth"], geo["Wound centre"]
    series = read_series(run)
    if not series:
        sys.exit(f"{run}: solution.pvd lists no increments (was 'Write VTU' false?)")
    increment = args.increment if args.increment >= 0 else len(series) - 1
    time, name = series[increment]
    m, X, u, quads = load_vtu(run, name)
    x = X + u
    title = f"increment {increment}, {time:g} stitches closed"

    edges = outline(X, quads)
    written = []
    vm = m.field("von_mises_stress").ravel()
    written.append(contour(out, "von_mises.png", x, quads, vm / 1e3, "von Mises stress [kPa]",
                           "von Mises stress, " + title, edges, cmap="inferno", clip=99))
    written.append(contour(out, "displacement_x.png", x, quads, u[:, 0] * 1e3,
                           "u_x [mm]", "horizontal displacement u_x, " + title, edges))
    written.append(contour(out, "displacement_y.png", x, quads, u[:, 1] * 1e3,
                           "u_y [mm]", "vertical displacement u_y, " + title, edges))
    umag = m.field("displacement_magnitude").ravel()
    written.append(contour(out, "displacement_magnitude.png", x, quads, umag * 1e3,
                           "|u| [mm]", "displacement magnitude |u|, " + title, edges))

    # Figure 5: principal stress vectors at cell centres near the wound,
    # along sigma_1, coloured and scaled by the cell average of sigma_1
    vec = m.field("first_principal_stress_vector")[:, :2]
    s1 = m.field("first_principal_stress").ravel()
    centres, values = x[quads].mean(axis=1), s1[quads].mean(axis=1)
    vectors = vec[quads].mean(axis=1)
    norm = np.linalg.norm(vectors, axis=1)
    directions = vectors / np.where(norm > 0, norm, 1)[:, None]
    ref = X[quads].mean(axis=1)
    near = (np.abs(ref[:, 0] - xc) < 0.75 * d) & (ref[:, 1] > H - 1.3 * d)
    # arrow length ~ |sigma_1|, the 90th percentile one a cell long, clipped
    # at 1.5 cells so that the peaks at the stitches do not overlap
    cell = np.sqrt(np.median(np.abs(np.cross(x[quads[near, 2]] - x[quads[near, 0]],
                                              x[quads[near, 3]] - x[quads[near, 1]])) / 2))
    magnitude = np.abs(values[near])
    reference = max(np.percentile(magnitude, 90), 1e-30)
    length = np.minimum(magnitude / reference, 1.5) * cell * 1e3
    name5 = "principal_stress.png"
    fig = new_figure(name5)
    ax = fig.add_axes([0.09, 0.11, 0.74, 0.8])
    cax = fig.add_axes([0.86, 0.11, 0.025, 0.8])
    q = ax.quiver(centres[near, 0] * 1e3, centres[near, 1] * 1e3,
                  directions[near, 0] * length, directions[near, 1] * length,
                  values[near] / 1e3, cmap="plasma", pivot="mid", angles="xy",
                  scale_units="xy", scale=1, width=0.004)
    ax.quiverkey(q, 0.86, 0.04, cell * 1e3, f"{reference / 1e3:.3g} kPa",
                 labelpos="E", coordinates="figure")
    fig.colorbar(q, cax=cax, label="first principal Cauchy stress, cell average [kPa]")
    ax.set_aspect("equal")
    ax.set_xlabel("x [mm] (deformed)")
    ax.set_ylabel("y [mm]")
    peak = int(np.argmax(s1))
    ax.set_title("first principal stress near the wound, " + title +
                 f"\n(arrows clipped at 1.5 x the key; peak point value {s1[peak] / 1e3:.4g} kPa "
                 f"at ({X[peak, 0] * 1e3:.3g}, {X[peak, 1] * 1e3:.3g}) mm)", fontsize=8)
    written.append(save(fig, out, name5))

    # stitch forces over the load
    table = read_table(run)
    name6 = "stitch_forces.png"
    fig = new_figure(name6)
    ax = fig.add_axes([0.12, 0.12, 0.62, 0.8])
    tension_columns = sorted((c for c in table if c.startswith("tension_")),
                             key=lambda c: int(c.split("_")[1]))
    for c in tension_columns:
        ax.plot(table["load"], table[c], marker=".", label="stitch " + c.split("_")[1])
    ax.axhline(0, color="k", lw=0.5)
    ax.set_xlabel("load (stitches closed)")
    ax.set_ylabel("tension [N/m]  (< 0: the stitch pushes)")
    ax.legend(loc="center left", bbox_to_anchor=(1.01, 0.5), fontsize=8)
    ax.set_title("stitch tension over the sequence")
    written.append(save(fig, out, name6))

    # top surface after each stitch (increments at whole loads)
    name7 = "top_surface.png"
    fig = new_figure(name7)
    ax = fig.add_axes([0.11, 0.12, 0.66, 0.8])
    top_rise = {}
    for i, (t, f) in enumerate(series):
        if abs(t - round(t)) > 1e-9:
            continue
        _, Xi, ui, _ = load_vtu(run, f)
        top = np.abs(Xi[:, 1] - H) < 1e-6 * L
        for side in (Xi[:, 0] < xc, Xi[:, 0] > xc):
            sel = top & side
            order = np.argsort(Xi[sel, 0])
            xs = (Xi[sel, 0] + ui[sel, 0])[order]
            ys = ui[sel, 1][order]
            ax.plot(xs * 1e3, ys * 1e3, color=plt.cm.viridis(t / max(1, series[-1][0])),
                    label=f"{t:g} stitches" if Xi[sel, 0].min() < xc else None)
        rise = ui[top, 1]
        k, j = int(np.argmax(rise)), int(np.argmin(rise))
        top_rise[f"{t:g}"] = {"max_rise_mm": float(rise[k] * 1e3),
                              "at_x_mm": float((Xi[top, 0][k] + ui[top, 0][k]) * 1e3),
                              "max_sink_mm": float(-rise[j] * 1e3),
                              "sink_at_x_mm": float((Xi[top, 0][j] + ui[top, 0][j]) * 1e3)}
    ax.set_xlabel("x [mm] (deformed)")
    ax.set_ylabel("vertical displacement u_y of the skin surface [mm]")
    ax.axhline(0, color="k", lw=0.5)
    ax.legend(loc="center left", bbox_to_anchor=(1.01, 0.5), fontsize=8)
    ax.set_title("skin surface profile after each stitch (> 0: up)")
    written.append(save(fig, out, name7))

    # what the figures show, as numbers read from the VTU
    # the top corner of the left flank: the right end of the left top surface
    top_left = np.flatnonzero((np.abs(X[:, 1] - H) < 1e-6 * L) & (X[:, 0] < xc))
    corner = top_left[np.argmax(X[top_left, 0])]
    below = ref[:, 1] < H - d
    # first principal stress at the left-flank node of every stitch site
    n_sites = int(geo["Number of sites"])
    w_l = xc - X[corner, 0]
    at_sites = {}
    for k in range(1, n_sites + 1):
        p = np.array([xc - w_l * k / n_sites, H - d + k * d / n_sites])
        here = np.hypot(X[:, 0] - p[0], X[:, 1] - p[1]) < 1e-6 * L  # Float32 points
        if here.any():
            at_sites[str(k)] = float(s1[here].max() / 1e3)
    summary = {
        "increment": increment,
        "load": time,
        "vtu": name,
        "max_abs_ux_mm": float(np.abs(u[:, 0]).max() * 1e3),
        "max_abs_uy_mm": float(np.abs(u[:, 1]).max() * 1e3),
        "max_abs_u_component_mm": float(np.abs(u).max() * 1e3),
        "max_u_magnitude_mm": float(umag.max() * 1e3),
        "max_uy_mm": float(u[:, 1].max() * 1e3),
        "max_uy_at_mm": [float(v * 1e3) for v in X[int(np.argmax(u[:, 1]))]],
        "min_uy_mm": float(u[:, 1].min() * 1e3),
        "min_uy_at_mm": [float(v * 1e3) for v in X[int(np.argmin(u[:, 1]))]],
        "ux_antisymmetry_mm": antisymmetry(X, u, xc, L),
        "max_u_magnitude_at_mm": [float(v * 1e3) for v in X[int(np.argmax(umag))]],
        "left_flank_top_corner_u_mm": [float(v * 1e3) for v in u[corner]],
        "max_first_principal_kPa": float(s1.max() / 1e3),
        "max_first_principal_at_mm": [float(v * 1e3) for v in X[int(np.argmax(s1))]],
        "first_principal_at_left_sites_kPa": at_sites,
        "max_first_principal_below_apex_kPa": float(values[below].max() / 1e3) if below.any() else None,
        "max_von_mises_kPa": float(vm.max() / 1e3),
        "top_surface": top_rise,
        "figures": [os.path.basename(p) for p in written],
    }
    run_manifest.record(os.path.join(out, "summary.json"))
    with open(os.path.join(out, "summary.json"), "w") as f:
        json.dump(summary, f, indent=1)
    for p in written:
        print(p)
    print(os.path.join(out, "summary.json"))


if __name__ == "__main__":
    main()
