#!/usr/bin/python3
"""Error against cost of the axial schemes on the paper case (docs/accuracy.md).

From the repository root after the build (build/apps/vmbeam):

    /usr/bin/python3 scripts/accuracy_cost.py [--repeat 3] [--only NAME ...]

Each candidate runs `vmbeam run meshes/paper.toml` to t = 0.058 s with its --set overrides and a
history row every step. Two errors, both against the exact solution (validation/report.py,
docs/validation.md Secs. 1-2), never against vmbeam's own output:

- the 40th-cycle phase error: the time of the 40th elongation maximum as vmbeam times it
  (midpoint of the crossings of the static level) minus the exact one, in per cent of the local
  period (report.phase_error_percent);
- the elongation's maximum error over the run, max |e - e_exact| / e_s, with e_exact the closed
  form e_s - e_s (1 - beta t)^(1/4) F(D_1(t)), F the triangle wave (the sum of all modes; its
  neglected terms are O(1/lambda_1) = 4e-5 of e_s).

The cost is the transient's wall time as `run` reports it (summary.json `wall_time_s`, the
history rows included), the minimum over --repeat runs, and the process's CPU time (user +
system, the whole run from start to exit, minimum over the runs). The figure plots the CPU time:
on a shared, loaded machine the wall time waits for other work, the CPU time much less, and on
an idle one the transient's wall time is below the process's CPU time. Writes docs/figures/accuracy_cost.png
and docs/figures/accuracy_cost.json.
"""

import argparse
import json
import math
import os
import resource
import subprocess
import sys
import tempfile

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "validation"))
import report  # noqa: E402  (the exact references of the validation report)

DECK = "meshes/paper.toml"
T_END = 0.058
FIG = os.path.join(ROOT, "docs", "figures", "accuracy_cost.png")
OUT = os.path.join(ROOT, "docs", "figures", "accuracy_cost.json")


def triangle(D):
    """F(D) = sum over odd i of 8/(pi^2 i^2) cos(i D): 1 at D = 0, -1 at D = pi, linear between."""
    d = np.abs(np.mod(D + math.pi, 2.0 * math.pi) - math.pi)
    return 1.0 - 2.0 * d / math.pi


def exact_elongation(b, t):
    """The elongation of the exact solution from rest (docs/validation.md Secs. 1-2)."""
    return b.es - b.es * (1.0 - b.beta * t) ** 0.25 * triangle(b.phase(t))


def schedule(b, n, courant, t_end=T_END, pieces_per_ms=1.0):
    """A step that follows c(t) = c0 / sqrt(1 - beta t) (5.15, 5.51): dt_k = courant h / c(t) at the
    middle of each piece, piecewise constant as solver.dt_schedule takes it."""
    k = max(1, int(round(t_end * 1e3 * pieces_per_ms)))
    w = t_end / k
    times = [i * w for i in range(k)]
    values = [courant * (b.L / n) * math.sqrt(1.0 - b.beta * (t + 0.5 * w)) / b.c for t in times]
    return times, values


def schedule_sets(times, values):
    fmt = lambda xs: "[" + ", ".join(f"{x:.9g}" for x in xs) + "]"
    return ["solver.dt=0", f"solver.dt_schedule.times={fmt(times)}", f"solver.dt_schedule.values={fmt(values)}"]


def candidates(b):
    """(name, family, elements, --set list) of every candidate measured."""
    c = []
    h = lambda n: b.L / n
    for n in (25, 50, 100, 200):
        c.append((f"consistent_fixed_{n}", "consistent, Newmark, dt = h/(c0 sqrt 2) (today's rule)", n,
                  [f"mesh.elements={n}", f"solver.dt={h(n) / b.c / math.sqrt(2):.9g}"]))
    for n in (50, 100, 200):
        c.append((f"consistent_follow_{n}", "consistent, Newmark, dt = h/(c(t) sqrt 2) (step follows c)", n,
                  [f"mesh.elements={n}"] + schedule_sets(*schedule(b, n, 1 / math.sqrt(2)))))
    for n, r in ((25, 4), (50, 4), (50, 8), (100, 8)):
        c.append((f"blended_dt_h_{r}c_{n}", "blended (M_c + M_l)/2, Newmark, dt = h/(r c0)", n,
                  [f"mesh.elements={n}", "mesh.mass=blended", f"solver.dt={h(n) / b.c / r:.9g}"]))
    for n in (10, 20, 40, 100):
        c.append((f"centroid_follow_{n}", "centroid, Newmark, dt = h/c(t) (Courant 1)", n,
                  [f"mesh.elements={n}", "mesh.mass=centroid"] + schedule_sets(*schedule(b, n, 1.0))))
    for n in (20, 40):
        c.append((f"centroid_fixed_{n}", "centroid, Newmark, dt = h/c0 (step fixed)", n,
                  [f"mesh.elements={n}", "mesh.mass=centroid", f"solver.dt={h(n) / b.c:.9g}"]))
    for n in (20, 40, 100):
        # The explicit axial field at Courant number ~1. The lateral field's explicit limit at the
        # paper's I would refuse the step; from zero lateral initial conditions the lateral field
        # stays zero and does not act on the axial one, so body.I = 0.01 moves that limit out of
        # the way without changing the axial answer (validation/REPORT.md Sec. 3). Its time
        # therefore leaves out the implicit lateral step a split scheme would take.
        c.append((f"lumped_cd_{n}", "lumped, central difference, automatic step at safety 0.9999 (body.I = 0.01)", n,
                  [f"mesh.elements={n}", "mesh.mass=lumped", "solver.method=central-difference", "solver.dt=0",
                   "solver.safety=0.9999", "body.I=0.01"]))
    return c


def run_case(exe, sets, workdir, repeat):
    out = os.path.join(workdir, "out")
    argv = [exe, "run", os.path.join(ROOT, DECK), "-o", out, f"--set=solver.t_end={T_END}", "--set=output.every=1"]
    argv += [f"--set={s}" for s in sets]
    walls, cpus = [], []
    for _ in range(repeat):
        r0 = resource.getrusage(resource.RUSAGE_CHILDREN)
        p = subprocess.run(argv, capture_output=True, text=True)
        r1 = resource.getrusage(resource.RUSAGE_CHILDREN)
        if p.returncode != 0:
            return None, p.stderr.strip()
        with open(os.path.join(out, "summary.json")) as f:
            summary = json.load(f)
        walls.append(summary["wall_time_s"])
        cpus.append(r1.ru_utime + r1.ru_stime - r0.ru_utime - r0.ru_stime)
    H = report.load_history(os.path.join(out, "history.csv"))
    return (H, summary, min(walls), min(cpus)), None


def measure(b, H):
    t, e = H["t"], H["elongation"]
    pe, _ = report.phase_error_percent(b, t, e, [40])
    err = float(np.max(np.abs(e - exact_elongation(b, t))) / b.es)
    return pe.get(40, float("nan")), 100.0 * err


def plot(rows):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    plt.rcParams.update({"svg.hashsalt": "vmbeam", "font.size": 8})
    fams = []
    for r in rows:
        if r["family"] not in fams:
            fams.append(r["family"])
    fig, ax = plt.subplots(1, 2, figsize=(11, 5.0))
    marks = "osD^vx<>"
    for i, f in enumerate(fams):
        rr = sorted([r for r in rows if r["family"] == f], key=lambda r: r["process_cpu_s"])
        x = [1e3 * r["process_cpu_s"] for r in rr]
        ax[0].loglog(x, [max(abs(r["phase40_percent"]), 1e-5) for r in rr], marks[i % len(marks)] + "-", label=f, ms=4)
        ax[1].loglog(x, [r["max_error_percent"] for r in rr], marks[i % len(marks)] + "-", label=f, ms=4)
        for r in rr:
            ax[0].annotate(str(r["elements"]), (1e3 * r["process_cpu_s"], max(abs(r["phase40_percent"]), 1e-5)), fontsize=6,
                           xytext=(2, 2), textcoords="offset points")
    ax[0].axhline(0.01, color="r", ls="--", lw=0.8)
    ax[1].axhline(0.5, color="r", ls="--", lw=0.8)
    for a in ax:
        a.axvline(50, color="r", ls=":", lw=0.8)
        a.set_xlabel("CPU time of the whole run (ms, min of 3), history every step")
    ax[0].set_ylabel("|phase error of the 40th maximum| (% of a period)")
    ax[1].set_ylabel("max |e - e_exact| / e_s over the run (%)")
    ax[0].set_title("paper case, t = 0.058 s; numbers: elements")
    ax[0].axhline(3e-4, color="0.5", ls=":", lw=0.8)
    ax[0].annotate("resolution of the exact maxima times", (ax[0].get_xlim()[0], 3.2e-4), fontsize=6, color="0.4")
    handles, labels = ax[0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="lower center", ncol=2, fontsize=7)
    fig.tight_layout(rect=(0, 0.16, 1, 1))
    fig.savefig(FIG, dpi=110, metadata={"Software": None})
    plt.close(fig)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--exe", default=os.path.join(ROOT, "build", "apps", "vmbeam"))
    ap.add_argument("--repeat", type=int, default=3, help="runs per candidate; the minimum wall time is kept")
    ap.add_argument("--only", nargs="*", help="names of candidates to run (the others are kept from the JSON)")
    ap.add_argument("--plot-only", action="store_true", help="redraw the figure from the JSON, running nothing")
    args = ap.parse_args()
    if args.plot_only:
        with open(OUT) as f:
            plot(json.load(f)["candidates"])
        return
    b = report.Body(DECK)
    old = {}
    if args.only and os.path.exists(OUT):
        with open(OUT) as f:
            old = {r["name"]: r for r in json.load(f)["candidates"]}
    rows = []
    for name, family, n, sets in candidates(b):
        if args.only and name not in args.only:
            if name in old:
                rows.append(old[name])
            continue
        with tempfile.TemporaryDirectory() as wd:
            res, err = run_case(args.exe, sets, wd, args.repeat)
        if res is None:
            print(f"{name}: refused or failed: {err}", flush=True)
            continue
        H, summary, wall, cpu = res
        pe, me = measure(b, H)
        row = {"name": name, "family": family, "elements": n, "steps": summary["steps"], "wall_s": wall,
               "process_cpu_s": cpu,
               "phase40_percent": pe, "max_error_percent": me, "sets": sets[:2] if "dt_schedule" in " ".join(sets) else sets}
        rows.append(row)
        print(f"{name:24s} steps {summary['steps']:6d}  wall {1e3 * wall:8.2f} ms  cpu {1e3 * cpu:8.2f} ms  "
              f"phase40 {pe:+.5f} %  max err {me:.3f} %",
              flush=True)
    os.makedirs(os.path.dirname(OUT), exist_ok=True)
    with open(OUT, "w") as f:
        json.dump({"t_end": T_END, "deck": DECK, "candidates": rows}, f, indent=1)
    plot(rows)


if __name__ == "__main__":
    main()
