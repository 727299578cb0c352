"""The ParaView output of `vmbeam run` and `vmbeam modes -o` against closed forms.

Runs the paper deck (uniform grain: m = m0 - mdot t, gas velocity linear in x, 4.1 and 4.4)
and checks that every .vtu the .pvd lists parses as VTK XML with the node count and the
arrays it declares, that the values are the closed forms or the CSV outputs, that the case
frame differs from the mean axes by a rigid motion only, and that the first axial mode shape
is the free-free bar's cos(pi (x + L/2) / L). If VTK's Python module is there, the files are
read back with its own reader too. Exit status 1 on the first failure.
"""
import argparse
import csv
import math
import os
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET

PAPER = {"L": 100.0, "m0": 0.011, "mdot": 0.004, "p": 2000.0, "A_F": 36.4, "R": 247176.0, "T": 5400.0}


def fail(msg):
    print("FAIL:", msg)
    sys.exit(1)


def close(a, b, tol, what):
    if not abs(a - b) <= tol:
        fail(f"{what}: {a!r} against {b!r} (tolerance {tol:g})")


def run(vmbeam, args):
    r = subprocess.run([vmbeam] + args, capture_output=True, text=True)
    if r.returncode != 0:
        fail(f"vmbeam {' '.join(args)} exited {r.returncode}: {r.stderr}")
    return r


def read_pvd(path):
    root = ET.parse(path).getroot()
    if root.get("type") != "Collection":
        fail(f"{path} is not a VTK collection")
    return [(float(d.get("timestep")), d.get("file")) for d in root.iter("DataSet")]


def read_vtu(path):
    """Points and point arrays, each checked against the counts the file declares."""
    root = ET.parse(path).getroot()
    piece = root.find("UnstructuredGrid/Piece")
    n, cells = int(piece.get("NumberOfPoints")), int(piece.get("NumberOfCells"))
    arrays = {}
    for a in piece.find("PointData").iter("DataArray"):
        arrays[a.get("Name")] = [float(v) for v in a.text.split()]
        if len(arrays[a.get("Name")]) != n:
            fail(f"{path}: array {a.get('Name')} has {len(arrays[a.get('Name')])} values for {n} points")
    pts = [float(v) for v in piece.find("Points/DataArray").text.split()]
    if len(pts) != 3 * n:
        fail(f"{path}: {len(pts)} coordinates for {n} points")
    conn = [int(v) for v in piece.find("Cells/DataArray[@Name='connectivity']").text.split()]
    if len(conn) != 2 * cells or cells != n - 1:
        fail(f"{path}: {cells} cells with {len(conn)} connectivity entries for {n} points")
    return n, pts[0::3], pts[1::3], arrays


def read_with_vtk(path, n, names):
    try:
        import vtk  # Debian python3-vtk9
    except ImportError:
        return False
    reader = vtk.vtkXMLUnstructuredGridReader()
    reader.SetFileName(path)
    reader.Update()
    grid = reader.GetOutput()
    if grid.GetNumberOfPoints() != n:
        fail(f"VTK reads {grid.GetNumberOfPoints()} points from {path}, expected {n}")
    for name in names:
        if grid.GetPointData().GetArray(name) is None:
            fail(f"VTK finds no array {name} in {path}")
    return True


def check_run(vmbeam, out, elements):
    run(vmbeam, ["run", "meshes/paper.toml", "-o", out, "--set", f"mesh.elements={elements}",
                 "--set", "solver.t_end=0.002", "--set", "output.vtk=true", "--set", "output.vtk_every=50",
                 "--set", "output.shape_times=[0.0, 0.001, 0.002]"])
    entries = read_pvd(os.path.join(out, "fields.pvd"))
    with open(os.path.join(out, "history.csv")) as f:
        outputs = sum(1 for _ in f) - 1
    expected = len({k for k in range(outputs) if k % 50 == 0} | {0, outputs - 1})
    if len(entries) < expected:
        fail(f"fields.pvd lists {len(entries)} files, expected at least {expected} ({outputs} outputs)")
    shapes = {}
    with open(os.path.join(out, "shapes.csv")) as f:
        for row in csv.DictReader(f):
            shapes.setdefault(float(row["t"]), []).append(float(row["u"]))
    L, nodes = PAPER["L"], elements + 1
    x0 = [-L / 2 + L * i / elements for i in range(nodes)]
    rho = PAPER["p"] / (PAPER["R"] * PAPER["T"])
    used_vtk = False
    for t, name in entries:
        n, px, py, a = read_vtu(os.path.join(out, name))
        if n != nodes:
            fail(f"{name}: {n} points for {elements} elements")
        for key in ("u", "y", "theta", "P", "m", "pressure", "gas_velocity"):
            if key not in a:
                fail(f"{name}: no point array {key}")
        for i in range(n):
            close(px[i], x0[i] + a["u"][i], 1e-9, f"{name} point {i} x = x0 + u")
            close(py[i], a["y"][i], 0.0, f"{name} point {i} y")
            close(a["m"][i], PAPER["m0"] - PAPER["mdot"] * t, 1e-12, f"{name} m(x, t) at node {i}")
            close(a["pressure"][i], PAPER["p"], 1e-9, f"{name} pressure")
            # What burns forward of x flows aft past it: Mdot(x) = mdot (L/2 - x), v = -Mdot / (rho A_F).
            v = -PAPER["mdot"] * (L / 2 - x0[i]) / (rho * PAPER["A_F"])
            close(a["gas_velocity"][i], v, 1e-6 * abs(-PAPER["mdot"] * L / (rho * PAPER["A_F"])), f"{name} gas velocity at node {i}")
        match = [s for s in shapes if abs(s - t) < 1e-12]
        if match:
            for i in range(n):
                close(a["u"][i], shapes[match[0]][i], 1e-9 * max(1e-30, max(map(abs, a["u"]))), f"{name} u against shapes.csv")
        used_vtk = read_with_vtk(os.path.join(out, name), n, ("u", "y", "theta", "P", "m")) or used_vtk
    for s in shapes:
        if not any(abs(s - t) < 1e-12 for t, _ in entries):
            fail(f"shape time {s} has no .vtu")
    print(f"run: {len(entries)} .vtu files of {nodes} points checked{' (and read by VTK)' if used_vtk else ''}")


def check_frames(vmbeam, tmp):
    """The case frame is the mean axes plus a rigid motion: y_c - y_m = a + b x, theta_c - theta_m = b."""
    res = {}
    for frame in ("mean-axes", "case"):
        out = os.path.join(tmp, "frame_" + frame)
        run(vmbeam, ["run", "meshes/paper.toml", "-o", out, "--set", "mesh.elements=20", "--set", "solver.t_end=0.02",
                     "--set", "initial.lateral_mode=1", "--set", "initial.lateral_amplitude=0.1",
                     "--set", "output.vtk=true", "--set", "output.shape_times=[0.02]", "--set", f'output.frame="{frame}"'])
        entries = read_pvd(os.path.join(out, "fields.pvd"))
        res[frame] = read_vtu(os.path.join(out, entries[-1][1]))
    _, x, _, m = res["mean-axes"]
    _, _, _, c = res["case"]
    x0 = [xi - ui for xi, ui in zip(x, m["u"])]
    dy = [yc - ym for yc, ym in zip(c["y"], m["y"])]
    dth = [tc - tm for tc, tm in zip(c["theta"], m["theta"])]
    b = (dy[-1] - dy[0]) / (x0[-1] - x0[0])
    a = dy[0] - b * x0[0]
    scale = max(map(abs, m["y"]))
    for i in range(len(x0)):
        close(dy[i], a + b * x0[i], 1e-9 * scale, f"case - mean-axes y at node {i} is rigid")
        close(dth[i], b, 1e-9 * scale, f"case - mean-axes theta at node {i} is the rigid rotation")
    du = [uc - um for uc, um in zip(c["u"], m["u"])]
    for i in range(len(du)):
        close(du[i], du[0], 1e-9 * max(map(abs, m["u"])), f"case - mean-axes u at node {i} is a translation")
    # The prestress turns the rigid rotation into a pseudo-mode that the bending mode drives.
    if abs(b) < 1e-7:
        fail(f"the case frame shows no rigid rotation (b = {b:g}); the pseudo-mode is not in the output")
    print(f"frames: case = mean axes + rigid motion (rotation {b:.3g} rad, translation {a:.3g})")


def check_modes(vmbeam, out):
    run(vmbeam, ["modes", "meshes/paper.toml", "-o", out, "--count", "3", "--set", "mesh.elements=200"])
    with open(os.path.join(out, "axial_modes.csv")) as f:
        rows = list(csv.DictReader(f))
    L = PAPER["L"]
    x = [float(r["x"]) for r in rows]
    phi = [float(r["mode_1"]) for r in rows]
    exact = [math.cos(math.pi * (xi + L / 2) / L) for xi in x]
    s = sum(p * e for p, e in zip(phi, exact)) / sum(e * e for e in exact)
    err = max(abs(p - s * e) for p, e in zip(phi, exact)) / max(map(abs, phi))
    # On a uniform mesh the element model's eigenvectors are the exact cosines sampled at the
    # nodes (only the frequency carries the discretization error), so round-off is the bound.
    if err > 1e-9:
        fail(f"first axial mode differs from cos(pi (x + L/2) / L) by {err:g} of its amplitude")
    entries = read_pvd(os.path.join(out, "modes.pvd"))
    for _, name in entries:
        n, _, _, a = read_vtu(os.path.join(out, name))
        if n != 201 or not {"u", "y", "theta"} <= set(a):
            fail(f"{name}: {n} points, arrays {sorted(a)}")
    with open(os.path.join(out, "lateral_modes.csv")) as f:
        header = next(csv.reader(f))
    if len(entries) != len(header) - 1 + len(rows[0]) - 1:
        fail(f"modes.pvd lists {len(entries)} files for {len(header) - 1} lateral and {len(rows[0]) - 1} axial columns")
    print(f"modes: first axial shape within {err:.2g} of the bar's; {len(entries)} .vtu files")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--vmbeam", required=True)
    args = ap.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        check_run(args.vmbeam, os.path.join(tmp, "run"), 10)
        check_frames(args.vmbeam, tmp)
        check_modes(args.vmbeam, os.path.join(tmp, "modes"))


if __name__ == "__main__":
    main()
