#!/usr/bin/env python3
"""The validation report of vmbeam against Meirovitch & Wesley (shared/paper/meirovitch-wesley.txt).

One command, from the repository root after the build:

    /usr/bin/python3 validation/report.py

runs every case with build/apps/vmbeam (two at a time), writes validation/REPORT.md, its figures
validation/figures/*.png and validation/results.json, and prints one progress line per case. The
case outputs go to out/validation/runs/<case>/ (not committed). With --check it reruns only the
fast subset and compares its numbers with the committed results.json within the tolerances of
TOLERANCES (the CTest test `validation_report_drift`, label validation); nothing is written then.

Debian's python3 with python3-matplotlib (which brings numpy); no other module is needed. The
independent references (the paper's own finite-difference scheme, the closed forms, the Mathieu and
Floquet estimates, the modal reference of the pressure resonance) are written below in numpy; the
derivations are in docs/validation.md.
"""
import argparse
import concurrent.futures
import json
import math
import os
import shlex
import subprocess
import sys
import threading
import time
import tomllib

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
EXE_SHOWN = "build/apps/vmbeam"  # the program as the report names it in every command
PAPER_DECK = "meshes/paper.toml"
FIG_DIR = os.path.join(ROOT, "validation", "figures")
RESULTS = os.path.join(ROOT, "validation", "results.json")
REPORT = os.path.join(ROOT, "validation", "REPORT.md")

PAPER_PERIOD_DIFFERENCE = 0.275  # per cent, Sec. 6.2 (the 40th cycle, "720 time increments")
PAPER_PERIOD_DECREASE = 5.8      # per cent, Sec. 6.2 (initial lateral period, Figs. 6.5-6.6)


# ----------------------------------------------------------------------------------------------
# Running the program
# ----------------------------------------------------------------------------------------------

class Case:
    """One vmbeam invocation: verb, deck, --set overrides, verb options; -o is added for the
    verbs that write a folder, --json always (the summary is read from stdout)."""

    def __init__(self, name, verb, deck, sets=(), opts=(), may_fail=False):
        self.name, self.verb, self.deck = name, verb, deck
        self.sets, self.opts, self.may_fail = list(sets), list(opts), may_fail

    def outdir(self, runs):
        return os.path.join(runs, self.name)

    def argv(self, exe, runs_shown):
        a = [exe, self.verb, self.deck]
        for s in self.sets:
            a += ["--set", s]
        a += self.opts
        if self.verb in ("run", "series", "compare"):
            a += ["-o", os.path.join(runs_shown, self.name)]
        return a + ["--json"]

    def command(self):
        """The exact command, as run from the repository root."""
        return shlex.join(self.argv(EXE_SHOWN, "out/validation/runs"))


class Result:
    def __init__(self, case, summary, folder, cpu, wall, status, stderr):
        self.case, self.json, self.dir = case, summary, folder
        self.cpu, self.wall, self.status, self.stderr = cpu, wall, status, stderr

    def path(self, name):
        return os.path.join(self.dir, name)


class Runner:
    """Runs cases on a pool of `jobs` workers; each case once (by name); records CPU time
    (user + system of the vmbeam process, from wait4) and wall time per case."""

    def __init__(self, exe, runs, jobs, runs_shown, reuse=False):
        self.exe, self.runs, self.runs_shown, self.reuse = exe, runs, runs_shown, reuse
        self.pool = concurrent.futures.ThreadPoolExecutor(max_workers=jobs)
        self.futures, self.cases, self.lock, self.done = {}, {}, threading.Lock(), 0
        self.python_times = {}
        os.makedirs(runs, exist_ok=True)

    def submit(self, case):
        with self.lock:
            if case.name in self.futures:
                return self.futures[case.name]
            self.cases[case.name] = case
            f = self.pool.submit(self._run, case)
            self.futures[case.name] = f
            return f

    def get(self, case):
        return self.submit(case).result()

    def _run(self, case):
        # Real paths of this machine; the report shows build/apps/vmbeam and out/validation/runs.
        argv = case.argv(self.exe, self.runs)
        log = os.path.join(self.runs, case.name + ".stdout")
        err = os.path.join(self.runs, case.name + ".stderr")
        meta = os.path.join(self.runs, case.name + ".meta.json")
        if self.reuse and os.path.exists(meta):
            with open(meta) as f:
                m = json.load(f)
            if m["argv"] == argv:
                with open(err) as fe:
                    stderr = fe.read()
                summary = None
                if m["status"] == 0:
                    with open(log) as fo:
                        summary = json.load(fo)
                return Result(case, summary, case.outdir(self.runs), m["cpu"], m["wall"], m["status"], stderr)
        t0 = time.monotonic()
        with open(log, "w") as fo, open(err, "w") as fe:
            p = subprocess.Popen(argv, cwd=ROOT, stdout=fo, stderr=fe, stdin=subprocess.DEVNULL)
            _, status, ru = os.wait4(p.pid, 0)
            p.returncode = os.waitstatus_to_exitcode(status)
        wall = time.monotonic() - t0
        cpu = ru.ru_utime + ru.ru_stime
        with open(err) as fe:
            stderr = fe.read()
        if p.returncode != 0 and not case.may_fail:
            raise RuntimeError(f"{case.command()} failed with status {p.returncode}:\n{stderr}")
        summary = None
        if p.returncode == 0:
            with open(log) as fo:
                summary = json.load(fo)
        with open(meta, "w") as f:
            json.dump({"argv": argv, "status": p.returncode, "cpu": cpu, "wall": wall}, f)
        with self.lock:
            self.done += 1
            print(f"[{self.done:3d}/{len(self.futures):3d}] {case.name:40s} {case.verb:8s}"
                  f" {cpu:7.2f} s cpu {wall:7.2f} s wall", file=sys.stderr, flush=True)
        return Result(case, summary, case.outdir(self.runs), cpu, wall, p.returncode, stderr)

    def python(self, name, fn):
        """Times a Python reference computation for the timing table."""
        t0 = time.thread_time()
        v = fn()
        self.python_times[name] = time.thread_time() - t0
        print(f"[ py ] {name:40s} python   {self.python_times[name]:7.2f} s cpu",
              file=sys.stderr, flush=True)
        return v


def load_history(path):
    """history.csv as a dict of numpy columns (one C-level parse; the burn files have 500k rows)."""
    with open(path) as f:
        header = f.readline().strip().split(",")
        data = np.fromstring(f.read().replace("\n", ","), sep=",")
    data = data.reshape(-1, len(header))
    return {h: data[:, i] for i, h in enumerate(header)}


def load_shapes(path):
    with open(path) as f:
        header = f.readline().strip().split(",")
        rows = [list(map(float, line.split(","))) for line in f if line.strip()]
    d = np.array(rows)
    out = {}
    for t in sorted(set(d[:, 0])):
        m = d[:, 0] == t
        out[t] = {h: d[m, i] for i, h in enumerate(header)}
    return out


# ----------------------------------------------------------------------------------------------
# The paper's body, closed forms and independent references (docs/validation.md)
# ----------------------------------------------------------------------------------------------

class Body:
    """The paper's data (Sec. 5.3) read from meshes/paper.toml, and the closed forms built on them."""

    def __init__(self, deck):
        with open(os.path.join(ROOT, deck), "rb") as f:
            d = tomllib.load(f)
        b, g, fl = d["body"], d["grain"], d["flow"]
        self.L, self.E, self.A, self.I = b["length"], b["E"], b["area"], b["I"]
        self.m0, self.mdot = g["m0"], g["burn_rate"]
        self.AF, self.AT = fl["flow_area"], fl["throat_area"]
        self.p, self.kN = float(fl["chamber_pressure"]), fl["nozzle_coefficient"]
        self.g = d["flight"]["gravity"]
        self.EA = self.E * self.A
        self.c = math.sqrt(self.EA / self.m0)                 # (5.51)
        self.beta = self.mdot / self.m0                        # (5.15)
        self.w1 = math.pi * self.c / self.L                    # (5.13)-(5.14), i = 1
        self.lam = 2.0 * self.w1 / self.beta                   # (5.20)
        self.Ff = self.p * self.AF                             # (6.7)
        self.Fa = self.kN * self.p * self.AF * (1.0 - self.AT / self.AF)  # (4.17), (6.8)
        self.T = self.Ff - self.Fa                             # (6.20)
        self.M0 = self.m0 * self.L
        self.es = (self.Fa + self.Ff) * self.L / (2.0 * self.EA)  # static elongation

    def t_of_phase(self, D):
        """Time at which the first mode's phase lambda (1 - sqrt(1 - beta t)) reaches D (5.26)."""
        return (1.0 - (1.0 - np.asarray(D) / self.lam) ** 2) / self.beta

    def phase(self, t):
        """Phase of the first axial mode's exact (Bessel) solution, with Hankel's first phase
        corrections eps_0(lambda) = -1/(8 lambda), eps_1(z) = 3/(8 z) (docs/series.md Sec. 4)."""
        tau = np.sqrt(1.0 - self.beta * np.asarray(t))
        return self.lam * (1.0 - tau) - 1.0 / (8.0 * self.lam) - 3.0 / (8.0 * self.lam * tau)

    def maxima_exact(self, k):
        """Times of the k-th elongation maximum as vmbeam times them (midpoint of the up- and
        down-crossings of the static level), for the exact solution: the elongation is
        e_s - (1 - beta t)^(1/4) e_s F(D) with F the triangle wave, whose crossings are at
        D = (2k - 1) pi -+ pi/2 (docs/validation.md Sec. 1)."""
        k = np.asarray(k, dtype=float)
        return 0.5 * (self.t_of_phase((2 * k - 1.5) * math.pi) + self.t_of_phase((2 * k - 0.5) * math.pi))

    def period_exact(self, k):
        """Local period at the k-th maximum, between the exact maxima k and k + 1."""
        return self.maxima_exact(np.asarray(k) + 1) - self.maxima_exact(k)

    def omega1(self, t):
        """Frozen first axial frequency pi c(t) / L at time t."""
        return self.w1 / math.sqrt(1.0 - self.beta * t)


def tracker_maxima(t, e, level):
    """Times of the elongation maxima exactly as vmbeam's ElongationTracker finds them: after the
    signal has left a band of 0.25 |level| about the static level, an up-crossing and the next
    down-crossing are linearly interpolated and their midpoint is the maximum's time."""
    band = 0.25 * abs(level)
    armed, above, ups, maxima = False, False, [], []
    for k in range(1, len(t)):
        if not armed and abs(e[k] - level) > band:
            armed = True
        up = (not above) and e[k - 1] < level <= e[k]
        down = above and e[k - 1] > level >= e[k]
        if armed and (up or down):
            tc = t[k - 1] + (level - e[k - 1]) / (e[k] - e[k - 1]) * (t[k] - t[k - 1])
            if up:
                ups.append(tc)
            elif ups:
                maxima.append(0.5 * (ups[-1] + tc))
            above, armed = up, False
    return np.array(maxima)


def maxima_values(t, e, level):
    """(time, value) of the largest sample between each up-crossing of `level` and the next
    down-crossing."""
    above = e > level
    idx = np.nonzero(np.diff(above.astype(np.int8)))[0]
    tv, vv = [], []
    for a, b in zip(idx[:-1], idx[1:]):
        if above[a + 1]:
            k = a + 1 + int(np.argmax(e[a + 1:b + 1]))
            tv.append(t[k])
            vv.append(e[k])
    return np.array(tv), np.array(vv)


def phase_error_percent(body, t, e, ks):
    """Crossing-midpoint time of the k-th maximum minus the exact one, in per cent of the local
    period (vmbeam compare's measure, against the closed form instead of a truncated series)."""
    m = tracker_maxima(t, e, body.es)
    ks = [k for k in ks if k <= len(m)]
    return {k: 100.0 * (m[k - 1] - body.maxima_exact(k)) / body.period_exact(k) for k in ks}, m


def fundamental_phase_percent(body, t, e, k):
    """Phase error of the fundamental (first axial mode) over the k-th cycle, in per cent of a
    period: least squares of e over 2 (k - 1) pi <= D <= 2 k pi on 1 and (1 - beta t)^(1/4)
    {cos, sin}(i D), i = 1, 3, ..., 15, with D the exact phase; positive is late (a lag), as in
    `compare`."""
    D = body.phase(t)
    m = (D >= 2 * (k - 1) * math.pi) & (D <= 2 * k * math.pi)
    tt, ee, DD = t[m], e[m], D[m]
    amp = (1.0 - body.beta * tt) ** 0.25
    cols = [np.ones_like(tt)]
    for i in range(1, 16, 2):
        cols += [amp * np.cos(i * DD), amp * np.sin(i * DD)]
    B = np.column_stack(cols)
    w = np.sqrt(np.gradient(tt))
    sol = np.linalg.lstsq(B * w[:, None], ee * w, rcond=None)[0]
    # e - e_s ~ -A cos(D + theta) = -A cos(theta) cos D + A sin(theta) sin D; theta > 0 is ahead
    return -100.0 * math.atan2(sol[2], -sol[1]) / (2.0 * math.pi)


def predicted_fundamental_phase_percent(body, n, dt, k, method="newmark-consistent", courant=None):
    """Phase error of the fundamental from the discrete dispersion relations, integrated over the
    burn up to the middle of the k-th cycle: consistent-mass linear bar
    w_h^2 = (6 c^2 / h^2)(1 - cos kh)/(2 + cos kh), trapezoidal rule tan(w dt / 2) = w_h dt / 2;
    or lumped bar w_h = (2 c / h) sin(kh / 2) with central difference sin(w dt / 2) = w_h dt / 2
    (Hughes 2000, Sec. 9.1; docs/validation.md Sec. 6). c = c(t) grows as the mass burns.
    Positive is a lag (a higher numerical frequency gives a negative value)."""
    kh, h = math.pi / n, body.L / n
    tc = float(body.t_of_phase((2 * k - 1) * math.pi))
    t = np.linspace(0.0, tc, 4001)
    ct = body.c / np.sqrt(1.0 - body.beta * t)
    if method == "newmark-consistent":
        wh = np.sqrt(6.0 * (1.0 - math.cos(kh)) / (2.0 + math.cos(kh))) * ct / h
        wn = 2.0 / dt * np.arctan(wh * dt / 2.0)
    else:  # central difference, lumped, step = courant h / c(t)
        wh = 2.0 * ct / h * math.sin(kh / 2.0)
        dts = courant * h / ct
        wn = 2.0 / dts * np.arcsin(np.minimum(1.0, wh * dts / 2.0))
    return -100.0 * np.trapz(wn - math.pi * ct / body.L, t) / (2.0 * math.pi)


def discrete_frequency_ratio(n, i, method, courant):
    """Numerical over exact frequency of the i-th axial mode of an n-element bar at a fixed Courant
    number c dt / h: consistent mass with the trapezoidal rule, or lumped mass with central
    difference (the dispersion relations of predicted_fundamental_phase_percent)."""
    kh = i * math.pi / n
    if method == "newmark-consistent":
        wh = math.sqrt(6.0 * (1.0 - math.cos(kh)) / (2.0 + math.cos(kh)))
        return 2.0 / courant * math.atan(wh * courant / 2.0) / kh
    return 2.0 / courant * math.asin(min(1.0, courant * math.sin(kh / 2.0))) / kh


def predicted_paper_scheme_lag_percent(body, n, k):
    """Lag of the paper's recurrence (6.4) used with tau_j = h/c(t_j): at Courant number 1 its
    solution in step numbers is the constant-mass one, so its time is the left Riemann sum
    sum_j h/c(t_j) of t(s) = int ds/c, which exceeds the integral by (tau_0/2)(1 - sqrt(1 - beta t))
    (Euler-Maclaurin); in per cent of the local period at the k-th maximum."""
    tk = float(body.maxima_exact(k))
    tau0 = body.L / n / body.c
    return 100.0 * 0.5 * tau0 * (1.0 - math.sqrt(1.0 - body.beta * tk)) / float(body.period_exact(k))


def paper_scheme(body, n=9, t_end=0.058, courant=1.0):
    """The paper's explicit finite differences for the axial bar (Sec. 6.1): the recurrence (6.4)
    with the relief -tau^2 (X'' + g sin theta) = -tau^2 T / M(t) (5.8), the start (6.6), the
    ghost nodes of the end conditions (6.7) and (6.8) with the self-consistent sign at the nozzle,
    and the increment tau = courant h / c(t) re-evaluated every step from the current mass (the
    paper: "the time mesh size varies slightly from one time to the next"). Returns t, the
    elongation and the nodal u at every increment."""
    h = body.L / n
    u_prev, u = np.zeros(n + 1), np.zeros(n + 1)
    ts, el, us = [0.0], [0.0], [u.copy()]
    t, first = 0.0, True
    ext = np.empty(n + 3)
    while t < t_end - 1e-15:
        m = body.m0 * (1.0 - body.beta * t)
        c2 = body.EA / m
        tau = courant * h / math.sqrt(c2)
        ext[1:-1] = u
        ext[0] = u[1] - 2.0 * h * body.Fa / body.EA    # (6.8), tension at the nozzle end
        ext[-1] = u[-2] + 2.0 * h * body.Ff / body.EA  # (6.7)
        a = c2 * (ext[2:] - 2.0 * u + ext[:-2]) / h ** 2 - body.T / (m * body.L)
        u_new = u + 0.5 * tau ** 2 * a if first else 2.0 * u - u_prev + tau ** 2 * a
        first = False
        u_prev, u = u, u_new
        t += tau
        ts.append(t)
        el.append(u[-1] - u[0])
        us.append(u.copy())
    return np.array(ts), np.array(el), np.array(us)


def paper_series_form(body, N, t, x):
    """The paper's series (5.12) with its asymptotic modal coordinates (5.26)/(5.46) from rest:
    u = sum phi_i [U_i/w_i^2 (1 - (1 - beta t)^(1/4) cos(lambda_i (1 - sqrt(1 - beta t))))],
    phi_i = sqrt(2/(m0 L)) cos(i pi (x + L/2)/L), U_i = sqrt(2/(m0 L)) ((-1)^i F_f - F_a)
    (5.18, with the self-consistent sign of (6.8)); the static part is expanded too."""
    cc = math.sqrt(2.0 / (body.m0 * body.L))
    u = np.zeros_like(x)
    s = 1.0 - body.beta * t
    for i in range(1, N + 1):
        wi = i * body.w1
        Ui = cc * ((-1) ** i * body.Ff - body.Fa)
        q = Ui / wi ** 2 * (1.0 - s ** 0.25 * math.cos(2.0 * wi / body.beta * (1.0 - math.sqrt(s))))
        u += cc * np.cos(i * math.pi * (x + body.L / 2.0) / body.L) * q
    return u


def lateral_mode_coefficients(body, n_axial=79):
    """For the first free-free bending mode psi_1 (5.28)-(5.29), m0-normalised: the mean stiffening
    g_s = int P_s psi_1'^2 dx with P_s = F_a + T (x + L/2)/L, and the Fourier amplitudes a_i of the
    modulation g_d(t) = sum_i a_i cos(i w_1 t) that the axial response from rest adds, a_i =
    -(U_i / w_i^2) int EA phi_i' psi_1'^2 dx (i odd; docs/series.md Sec. 6, docs/validation.md
    Sec. 4). Returned as ratios a_i / g_s, which depend only on the mode shapes."""
    b1 = 4.730040744862704
    kap, s = b1 / body.L, b1 / 2.0
    x, wq = np.polynomial.legendre.leggauss(400)
    x, wq = x * body.L / 2.0, wq * body.L / 2.0
    psi = np.cos(kap * x) / math.cos(s) + np.cosh(kap * x) / math.cosh(s)
    nrm = math.sqrt(np.sum(wq * body.m0 * psi ** 2))
    dpsi = (-kap * np.sin(kap * x) / math.cos(s) + kap * np.sinh(kap * x) / math.cosh(s)) / nrm
    xi = x + body.L / 2.0
    gs = np.sum(wq * (body.Fa + body.T * xi / body.L) * dpsi ** 2)
    cc = math.sqrt(2.0 / (body.m0 * body.L))
    ratios = []
    for i in range(1, n_axial + 1, 2):
        wi = i * body.w1
        Ui = -cc * (body.Ff + body.Fa)
        Qi = np.sum(wq * body.EA * (-cc * i * math.pi / body.L * np.sin(i * math.pi * xi / body.L)) * dpsi ** 2)
        ratios.append(-(Ui / wi ** 2) * Qi / gs)
    return gs, np.array(ratios)


def floquet_rate(omega_ps, w, a, steps=4000):
    """Largest Floquet exponent (1/s) of Hill's equation eta'' + [omega_ps^2 + sum_i a_i
    cos(i w t)] eta = 0 (a indexed by odd i = 1, 3, ...): RK4 over one period 2 pi / w for the
    two unit initial states, then the eigenvalues of the monodromy matrix (Floquet 1883)."""
    T = 2.0 * math.pi / w
    h = T / steps
    orders = np.arange(1, 2 * len(a), 2)

    def k2(t):
        return omega_ps ** 2 + np.dot(a, np.cos(orders * w * t))

    Y = np.eye(2)
    for n in range(steps):
        t = n * h
        kk = (k2(t), k2(t + h / 2), k2(t + h))

        def f(y, k):
            return np.array([y[1], -k * y[0]])

        cols = []
        for j in range(2):
            y = Y[:, j]
            s1 = f(y, kk[0])
            s2 = f(y + h / 2 * s1, kk[1])
            s3 = f(y + h / 2 * s2, kk[1])
            s4 = f(y + h * s3, kk[2])
            cols.append(y + h / 6 * (s1 + 2 * s2 + 2 * s3 + s4))
        Y = np.column_stack(cols)
    mu = np.linalg.eigvals(Y)
    return max(math.log(abs(m)) for m in mu) / T


def growth_fit(body, t, y, t_from=0.1):
    """Growth rate sigma_0 (1/s) at t = 0 of the envelope of y: the local maxima of |y| fitted by
    ln|y| - (1/4) ln(1 - beta t) = sigma_0 (4/(3 beta)) (1 - (1 - beta t)^(3/4)) + const, the
    time dependence of a parametric growth sigma(t) = sigma_0 (1 - beta t)^(-1/4) on an amplitude
    that the burn alone changes like (1 - beta t)^(1/4) (docs/validation.md Sec. 4)."""
    ay = np.abs(y)
    k = np.nonzero((ay[1:-1] > ay[:-2]) & (ay[1:-1] >= ay[2:]))[0] + 1
    te, ae = t[k], ay[k]
    m = te >= t_from
    F = 4.0 / (3.0 * body.beta) * (1.0 - (1.0 - body.beta * te[m]) ** 0.75)
    z = np.log(ae[m]) - 0.25 * np.log(1.0 - body.beta * te[m])
    slope = np.polyfit(F, z, 1)[0]
    return float(slope), te, ae


def resonance_reference(body, omega, eps, t_end, dt=5.0e-6, burn=True, n_modes=99):
    """Modal reference for the oscillating pressure: the odd axial modes (5.17) with
    U_i(t) = U_i (1 + eps sin(Omega t)); mode 1 integrated by RK4 from rest, modes 3..n_modes by
    their step response (5.26) plus the quasi-static part of the oscillation,
    eps U_i sin(Omega t) / (w_i^2 - (1 - beta t) Omega^2). Returns t and the elongation
    e = -2 sqrt(2/(m0 L)) sum q_i (docs/validation.md Sec. 5)."""
    beta = body.beta if burn else 0.0
    cc = math.sqrt(2.0 / (body.m0 * body.L))
    U = -cc * (body.Ff + body.Fa)
    w = body.w1
    nsteps = int(round(t_end / dt))
    ts = np.arange(nsteps + 1) * dt

    def acc(t, q):
        return (U * (1.0 + eps * math.sin(omega * t)) - w * w * q) / (1.0 - beta * t)

    q, v = 0.0, 0.0
    q1 = np.empty(nsteps + 1)
    q1[0] = 0.0
    for n in range(nsteps):
        t = ts[n]
        k1q, k1v = v, acc(t, q)
        k2q, k2v = v + dt / 2 * k1v, acc(t + dt / 2, q + dt / 2 * k1q)
        k3q, k3v = v + dt / 2 * k2v, acc(t + dt / 2, q + dt / 2 * k2q)
        k4q, k4v = v + dt * k3v, acc(t + dt, q + dt * k3q)
        q += dt / 6 * (k1q + 2 * k2q + 2 * k3q + k4q)
        v += dt / 6 * (k1v + 2 * k2v + 2 * k3v + k4v)
        q1[n + 1] = q
    s = 1.0 - beta * ts
    rest = np.zeros_like(ts)
    for i in range(3, n_modes + 1, 2):
        wi = i * w
        D = wi * ts if beta == 0.0 else 2.0 * wi / beta * (1.0 - np.sqrt(s))
        rest += U / wi ** 2 * (1.0 - s ** 0.25 * np.cos(D)) + eps * U * np.sin(omega * ts) / (wi ** 2 - s * omega ** 2)
    return ts, -2.0 * cc * (q1 + rest)


# ----------------------------------------------------------------------------------------------
# Formatting
# ----------------------------------------------------------------------------------------------

def g(x, sig=6):
    """A number for the report: `sig` significant digits, no trailing noise."""
    if x is None:
        return "-"
    if isinstance(x, (int, np.integer)):
        return f"{int(x):,}" if abs(int(x)) >= 10000 else str(int(x))
    x = float(x)
    if x == 0.0:
        return "0"
    if not math.isfinite(x):
        return str(x)
    e = math.floor(math.log10(abs(x)))
    if -4 <= e < 6:
        s = f"{x:.{max(sig - 1 - e, 0)}f}"
        if "." in s:
            s = s.rstrip("0").rstrip(".")
        return s
    return f"{x:.{sig - 1}e}"


def rounded(x, sig=7):
    """Floats of results.json: 7 significant digits, so that the file is stable and readable."""
    if isinstance(x, dict):
        return {k: rounded(v, sig) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [rounded(v, sig) for v in x]
    if isinstance(x, (float, np.floating)):
        x = float(x)
        return 0.0 if x == 0.0 else float(f"{x:.{sig - 1}e}")
    if isinstance(x, np.integer):
        return int(x)
    return x


def table(header, rows):
    out = ["| " + " | ".join(header) + " |", "|" + "|".join("---" for _ in header) + "|"]
    out += ["| " + " | ".join(str(c) for c in r) + " |" for r in rows]
    return "\n".join(out)


def commands(results):
    """A fenced block with the exact commands of a section's runs."""
    lines = [r.case.command() for r in results]
    return "```sh\n" + "\n".join(lines) + "\n```"


# ----------------------------------------------------------------------------------------------
# Figures (fixed style and metadata, so that regeneration is byte-stable)
# ----------------------------------------------------------------------------------------------

PLT = None


def pyplot():
    global PLT
    if PLT is None:
        import matplotlib
        matplotlib.use("Agg")
        matplotlib.rcdefaults()
        matplotlib.rcParams.update({
            "font.family": "DejaVu Sans", "font.size": 9, "axes.titlesize": 9,
            "axes.labelsize": 9, "legend.fontsize": 8, "xtick.labelsize": 8, "ytick.labelsize": 8,
            "lines.linewidth": 1.2, "axes.grid": True, "grid.alpha": 0.3,
            "figure.dpi": 100, "savefig.dpi": 100, "path.simplify": False,
            "axes.formatter.useoffset": False,
        })
        import matplotlib.pyplot as plt
        PLT = plt
    return PLT


def save(fig, name):
    os.makedirs(FIG_DIR, exist_ok=True)
    fig.tight_layout()
    fig.savefig(os.path.join(FIG_DIR, name), metadata={"Software": None})
    pyplot().close(fig)
    return f"![{name}](figures/{name})"


# ----------------------------------------------------------------------------------------------
# The report's context: the runner, the body and what each section leaves for REPORT.md
# ----------------------------------------------------------------------------------------------

class Ctx:
    def __init__(self, runner, body, check):
        self.runner, self.body, self.check = runner, body, check
        self.results, self.sections, self.cache = {}, [], {}
        self.lock, self.key_locks = threading.Lock(), {}

    def get(self, case):
        return self.runner.get(case)

    def submit(self, *cases):
        for c in cases:
            self.runner.submit(c)

    def once(self, key, fn):
        """fn() computed once per key, also when sections running in parallel ask for it."""
        with self.lock:
            kl = self.key_locks.setdefault(key, threading.Lock())
        with kl:
            if key not in self.cache:
                self.cache[key] = self.runner.python(key, fn)
            return self.cache[key]

    def paper_scheme(self):
        return self.once("paper_scheme_9_increments", lambda: paper_scheme(self.body))


def fmt_set(x):
    """A number inside a --set value: 7 significant digits, always a TOML float."""
    s = f"{float(x):.7g}"
    return s if ("." in s or "e" in s) else s + ".0"


def shape_times_cycle(body, cycle):
    """Five times through an axial cycle at the phases D = 2 pi (cycle - 1) + k pi / 2."""
    return [float(body.t_of_phase(2 * math.pi * (cycle - 1) + k * math.pi / 2)) for k in range(5)]


# ----------------------------------------------------------------------------------------------
# Cases shared by several sections
# ----------------------------------------------------------------------------------------------

def case_compare_default():
    return Case("compare_paper", "compare", PAPER_DECK)


def case_compare_9():
    body = BODY
    dt = body.L / 9 / body.c / math.sqrt(2.0)
    return Case("compare_9_elements", "compare", PAPER_DECK,
                ["mesh.elements=9", f"solver.dt={dt:.6e}"])


def case_compare_9_cd(safety="0.9999"):
    return Case("compare_9_elements_central_difference" + ("" if safety == "0.9999" else "_courant_1"),
                "compare", PAPER_DECK,
                ["mesh.elements=9", "mesh.mass=lumped", "solver.method=central-difference",
                 "solver.dt=0", f"solver.safety={safety}", "body.I=0.01"])


def case_full_burn_paper():
    return Case("full_burn_paper_deck", "run", PAPER_DECK,
                ["solver.t_end=2.0", "output.shape_times=[]"])


def case_full_burn_scheduled():
    return Case("full_burn_scheduled_step", "run", "validation/decks/full_burn.toml")


BODY = None


# ----------------------------------------------------------------------------------------------
# 1. Paper numbers
# ----------------------------------------------------------------------------------------------

def sec1(ctx):
    b = ctx.body
    rc = ctx.get(Case("check_paper", "check", PAPER_DECK))
    r10 = ctx.get(Case("check_paper_dh10", "check", PAPER_DECK, ["flow.hydraulic_diameter=10"]))
    j, fl = rc.json, rc.json["flow"]
    c = j["wave_speed"]
    tau9 = b.L / 9.0 / c
    w1_fe = j["modes"]["axial_rad_s"][0]
    inc = 2.0 * math.pi / b.w1 / tau9
    inc_fe = 2.0 * math.pi / w1_fe / tau9
    t40c = 720.0 * tau9
    t40m = float(b.t_of_phase(80.0 * math.pi))
    ts, _, _ = ctx.paper_scheme()
    t720 = ts[720]
    acc = j["rigid_acceleration"] / 12.0
    acc_free = fl["acceleration"] / 12.0
    rho = fl["gas"]["density"]
    dp5000 = rho * 5000.0 * 12.0 * b.L
    res = {
        "wave_speed": c, "tau_nine_increments": tau9, "increments_per_cycle": inc,
        "increments_per_cycle_fe_100_elements": inc_fe,
        "time_40_cycles_constant_mass": t40c, "time_40_cycles_with_mass_loss": t40m,
        "thrust": j["thrust"], "rigid_acceleration_ft_s2": acc, "static_elongation": j["static_elongation"],
        "tension_aft": j["nozzle_force"], "tension_fwd": j["forward_force"],
        "pressure_change_noninertial_psi": {"at_5000_ft_s2": dp5000, "at_deck_acceleration": fl["pressure_change_noninertial"]},
        "pressure_change_friction_psi": {"D_h_10_in": r10.json["flow"]["pressure_change_friction"], "bore": fl["pressure_change_friction"]},
        "pressure_drop_flow_psi": fl["pressure_drop_flow"],
    }
    ctx.results.update(res)
    if ctx.check:
        return

    def render():
        cmp = ctx.get(case_compare_default())
        H = load_history(cmp.path("history_fe.csv"))
        m = tracker_maxima(H["t"], H["elongation"], b.es)
        tp, ep, _ = ctx.paper_scheme()
        mp = tracker_maxima(tp, ep, b.es)
        plt = pyplot()
        fig, ax = plt.subplots(1, 2, figsize=(9, 3.4))
        tt = np.linspace(0, 0.058, 400)
        T0 = 2 * math.pi / b.w1
        ax[0].plot(tt * 1e3, T0 * np.sqrt(1 - b.beta * tt) * 1e3, "k-", label="frozen 2 pi / w1(t) = T0 (1 - beta t)^(1/2)")
        ax[0].plot(0.5 * (m[1:] + m[:-1]) * 1e3, np.diff(m) * 1e3, "o", ms=3, label="FE, meshes/paper.toml")
        ax[0].plot(0.5 * (mp[1:] + mp[:-1]) * 1e3, np.diff(mp) * 1e3, "x", ms=3, label="paper's scheme, 9 increments")
        ax[0].axhline(T0 * 1e3, color="0.5", ls=":", label="constant mass, 18 increments of 0.0000775 s")
        ax[0].set_xlabel("t (ms)")
        ax[0].set_ylabel("period between elongation maxima (ms)")
        ax[0].legend(loc="lower left")
        ax[1].plot(tt * 1e3, (b.phase(tt) - b.phase(0.0)) / (2 * math.pi), "k-", label="with the mass loss (5.26)")
        ax[1].plot(tt * 1e3, tt / T0, "--", color="0.5", label="constant mass")
        ax[1].axhline(40, color="r", ls=":")
        ax[1].axvline(t40m * 1e3, color="r", ls=":")
        ax[1].axvline(t40c * 1e3, color="0.5", ls=":")
        ax[1].set_xlim(53, 57)
        ax[1].set_ylim(38, 41)
        ax[1].set_xlabel("t (ms)")
        ax[1].set_ylabel("axial cycles completed")
        ax[1].legend(loc="upper left")
        fig_md = save(fig, "sec1_cycles.png")
        rows = [
            ["axial wave speed c = sqrt(E A_C / m0)", g(c, 7) + " in/s", "(5.51), not printed", "derived from the Sec. 5.3 data"],
            ["time increment for nine increments, tau = (L/9)/c", g(tau9, 6) + " s", "0.0000775 s", "Sec. 5.3 (text after the data), (5.50)"],
            ["increments per first axial cycle, (2 pi / w1) / tau = 2 x 9", g(inc, 7) + f" (FE modes, 100 elements: {g(inc_fe, 7)})", "-", "(5.13), (5.50)"],
            ["720 increments at constant mass = 40 cycles", g(t40c, 6) + " s", "\"720 time increments\"", "Sec. 6.2"],
            ["40 cycles with the mass loss, lambda (1 - sqrt(1 - beta t)) = 80 pi", g(t40m, 6) + f" s ({g(100 * (t40m / t40c - 1), 3)} %)", "-", "(5.26)"],
            ["720 increments of the paper's scheme, tau = h/c(t) each", g(t720, 6) + " s", "-", "Sec. 6.1 (6.16)-(6.17)"],
            ["thrust T = p A_F [1 - k_N (1 - A_T/A_F)]", g(j["thrust"], 7) + " lb", "(6.20), not evaluated", "(6.20)"],
            ["rigid acceleration X'' = T/M - g (vertical)", g(acc, 5) + f" ft/s^2 (T/M alone: {g(acc_free, 5)})", "\"of the order of 5,000 ft sec^-2\"", "Sec. 4.1, before (4.13)"],
            ["static elongation (F_a + F_f) L / (2 E A_C)", g(j["static_elongation"], 6) + " in", "-", "(6.7), (6.8) with the sign of Sec. 10"],
            ["end tension, nozzle end F_a = k_N p A_F (1 - A_T/A_F)", g(j["nozzle_force"], 6) + " lb", "0.236 p A_F (1 - A_T/A_F)", "(4.17), (6.8)"],
            ["end tension, forward end F_f = p A_F", g(j["forward_force"], 6) + " lb", "p A_F", "(4.16), (6.7)"],
            ["non-inertial pressure change rho a L at 5,000 ft/s^2", g(dp5000, 3) + f" psi (at the deck's T/M: {g(fl['pressure_change_noninertial'], 3)})", "9 psi per 100 in", "(4.13)"],
            ["friction pressure drop, f = 0.005, D_h = 10 in", g(r10.json["flow"]["pressure_change_friction"], 3) + f" psi (bore of A_F, D_h = 6.81 in: {g(fl['pressure_change_friction'], 3)})", "3.3 psi per 100 in", "(4.14)"],
            ["flow-acceleration pressure drop p_L - p_N", g(fl["pressure_drop_flow"], 3) + f" psi ({g(100 * fl['pressure_drop_flow'] / b.p, 2)} % of p)", "\"approximately 5 per cent\"", "(4.12), Price"],
        ]
        md = f"""## 1. Paper numbers

**Paper.** Sec. 5.3 gives the data (E = 30e6 psi, A_C = 7.53 in^2, A_F = 36.4 in^2, A_T = 18.2 in^2,
m0 = 0.011 lb s^2/in^2, m-dot = 0.004 lb s/in^2, L = 100 in, p = 2,000 psi) and the increment
0.0000775 s for nine increments of length; Sec. 6.2 speaks of 720 increments up to the 40th cycle;
Sec. 4.1 estimates the pressure changes along the chamber.

**vmbeam.** `check` on the paper deck; the cycle counts are closed forms of the first mode's phase
(5.26) (`docs/validation.md` Sec. 1); the last but one row is the paper's own scheme (Sec. 3 below).

{commands([rc, r10])}

{table(["quantity", "vmbeam", "paper", "source"], rows)}

{fig_md}

**Verdict.** Every increment and cycle number the paper prints is reproduced: 7.7535e-5 s rounds to the paper's
0.0000775 s, 18 increments make one axial cycle, so 720 increments are 40 cycles *at constant mass*.
With the mass loss the period shrinks like (1 - beta t)^(1/2), and 40 cycles take
{g(t40m, 5)} s instead of {g(t40c, 5)} s ({g(100 * (t40c - t40m) / t40c, 2)} % less); the paper's scheme,
whose increment h/c(t) shrinks with the period, completes exactly 40 cycles in its 720 increments
({g(t720, 6)} s). The paper's 5,000 ft/s^2 is an order of magnitude ("typical"), and the deck's net
acceleration is {g(acc, 4)} ft/s^2. (4.13) gives {g(dp5000, 3)} psi at 5,000 ft/s^2 with the gas of
`docs/fluid.md` Sec. 3 (paper: 9 psi). The paper's "0.45 per cent of the pressure change due to flow
acceleration" is 9 psi over the 2,000 psi chamber pressure (0.45 %), not over the flow-acceleration
drop ({g(fl['pressure_drop_flow'], 3)} psi, of which 9 psi is {g(100 * 9 / fl['pressure_drop_flow'], 2)} %): the
sentence's reference is garbled or loose. The friction estimate (4.14) brackets the paper's 3.3 psi:
{g(r10.json['flow']['pressure_change_friction'], 3)} psi for a 10-in hydraulic diameter and {g(fl['pressure_change_friction'], 3)} psi for the
bore of A_F; no single gas matches both 9 and 3.3 psi (`docs/fluid.md` Sec. 3).
"""
        return md
    ctx.sections.append(("1", render))


# ----------------------------------------------------------------------------------------------
# 2. Series convergence (Fig. 5.2)
# ----------------------------------------------------------------------------------------------

SERIES_TERMS = [1, 2, 4, 8, 10, 16, 20, 32, 64, 128, 256]
SERIES_REF = 1000
SERIES_TIME = 0.00035  # s, about a quarter of the first axial period


def case_series_terms(n):
    return Case(f"series_terms_{n}", "series", PAPER_DECK,
                [f"series.terms={n}", "solver.t_end=0.0004", f"output.shape_times=[{SERIES_TIME}]"])


def sec2(ctx):
    b = ctx.body
    cases = [case_series_terms(n) for n in SERIES_TERMS + [SERIES_REF]]
    ctx.submit(*cases)
    shapes = {}
    for n, c in zip(SERIES_TERMS + [SERIES_REF], cases):
        s = load_shapes(ctx.get(c).path("shapes.csv"))
        (t, sh), = s.items()
        shapes[n] = (t, sh["x"], sh["u"])
    t, x, ref = shapes[SERIES_REF]
    scale = float(np.max(np.abs(ref)))
    err_v, err_p, paper = {}, {}, {}
    for n in SERIES_TERMS:
        paper[n] = paper_series_form(b, n, t, x)
        err_v[n] = float(np.max(np.abs(shapes[n][2] - ref))) / scale
        err_p[n] = float(np.max(np.abs(paper[n] - ref))) / scale
    sel = [n for n in SERIES_TERMS if 8 <= n <= 128]

    def rate(err):
        return -float(np.polyfit(np.log(sel), np.log([err[n] for n in sel]), 1)[0])

    paper_1000 = float(np.max(np.abs(paper_series_form(b, SERIES_REF, t, x) - ref))) / scale
    res = {"series_convergence": {
        "time": t, "rate_vmbeam": rate(err_v), "rate_paper_form": rate(err_p),
        "max_error_vmbeam": {str(n): err_v[n] for n in (1, 2, 10, 20)},
        "max_error_paper_form": {str(n): err_p[n] for n in (1, 2, 10, 20)},
        "paper_form_1000_terms_vs_vmbeam": paper_1000}}
    ctx.results.update(res)
    if ctx.check:
        return

    def render():
        plt = pyplot()
        fig, ax = plt.subplots(1, 3, figsize=(11, 3.4))
        for n, col in zip((1, 2, 10, 20), ("C0", "C1", "C2", "C3")):
            ax[0].plot(x, shapes[n][2], color=col, label=f"{n} terms")
            ax[1].plot(x, paper[n], color=col, label=f"{n} terms")
        for a in ax[:2]:
            a.plot(x, ref, "k:", label=f"{SERIES_REF} terms")
            a.set_xlabel("x (in)")
            a.set_ylabel("u (in)")
            a.legend(loc="upper left")
        ax[0].set_title(f"vmbeam series, t = {g(t * 1e3, 5)} ms")
        ax[1].set_title("paper's form (5.26) (static part expanded)")
        ax[2].loglog(SERIES_TERMS, [err_v[n] for n in SERIES_TERMS], "o-", label=f"vmbeam, rate {g(res['series_convergence']['rate_vmbeam'], 3)}")
        ax[2].loglog(SERIES_TERMS, [err_p[n] for n in SERIES_TERMS], "s-", label=f"paper's form, rate {g(res['series_convergence']['rate_paper_form'], 3)}")
        ax[2].set_xlabel("terms N")
        ax[2].set_ylabel(f"max |u_N - u_{SERIES_REF}| / max |u|")
        ax[2].legend()
        fig_md = save(fig, "sec2_series_convergence.png")
        rows = [[n, g(err_v[n], 4), g(err_p[n], 4)] for n in SERIES_TERMS]
        rs = res["series_convergence"]
        return f"""## 2. Series convergence (Fig. 5.2)

**Paper.** Fig. 5.2 compares the deflected shape at "a typical time" for 1, 2, 10 and 20 terms of
(5.12) with the modal coordinates (5.26)/(5.46); the OCR text keeps the caption, not the curves, so
the comparison here is with the paper's formula, not its plot.

**vmbeam.** `series` at t = {g(t * 1e3, 6)} ms (the output step nearest {SERIES_TIME * 1e3} ms, a quarter
period) with N terms; the reference is N = {SERIES_REF}. vmbeam expands only the dynamic part about
the exact static solution u_s (`docs/series.md` Sec. 3); the paper's form expands u_s as well. The
paper's form is evaluated here by numpy from (5.26) (`paper_series_form`). Error: largest nodal
difference over the 101 nodes, over the largest |u|.

{commands([ctx.get(c) for c in cases])}

{table(["terms N", "vmbeam", "paper's form (5.26)"], rows)}

{fig_md}

**Verdict.** Both forms converge to the same shape: the paper's form with {SERIES_REF} terms differs
from vmbeam's by {g(rs['paper_form_1000_terms_vs_vmbeam'], 2)}, its own truncation at N = {SERIES_REF}. The
paper's form converges at rate {g(rs['rate_paper_form'], 3)} (1/N: the cosine series of the static shape,
whose end slopes F_a/EA and F_f/EA are not those of the cosines, has coefficients ~1/i^2), vmbeam's
at {g(rs['rate_vmbeam'], 3)} over N = 8 to 128 (the dynamic part has slope kinks at the stress-wave
fronts; next to them a cosine series converges like 1/N, away from them like 1/N^2). With 20 terms
the paper's form is within {g(100 * err_p[20], 2)} % of the shape, vmbeam's within {g(100 * err_v[20], 2)} %;
one term of vmbeam's form ({g(100 * err_v[1], 3)} %) is as close as two of the paper's
({g(100 * err_p[2], 3)} %).
"""
    ctx.sections.append(("2", render))


# ----------------------------------------------------------------------------------------------
# 3. Axial response (Figs. 5.3, 5.4, 6.2-6.4) and the paper's 0.275 %
# ----------------------------------------------------------------------------------------------

def sec3(ctx):
    b = ctx.body
    cd = case_compare_default()
    c9 = case_compare_9()
    c9cd = case_compare_9_cd()
    c9cd1 = case_compare_9_cd("1.0")
    ctx.submit(cd, c9, c9cd, c9cd1)
    tp, ep, up = ctx.paper_scheme()
    methods = {}
    for key, case in (("fe_default", cd), ("fe_9_elements", c9), ("fe_9_elements_central_difference", c9cd)):
        r = ctx.get(case)
        H = load_history(r.path("history_fe.csv"))
        methods[key] = (H["t"], H["elongation"], r)
    methods["paper_scheme_9_increments"] = (tp, ep, None)
    ks = list(range(1, 42))
    meas = {}
    for key, (t, e, r) in methods.items():
        pe, mx = phase_error_percent(b, t, e, ks)
        fph = {k: fundamental_phase_percent(b, t, e, k) for k in ks if b.t_of_phase(2 * k * math.pi) <= t[-1]}
        meas[key] = {"crossing": pe, "maxima": mx, "fundamental": fph,
                     "of_time_40": 100.0 * (mx[39] - b.maxima_exact(40)) / b.maxima_exact(40),
                     "compare_40": r.json["phase_error_cycle40_percent"] if r else None,
                     "compare_1": r.json["phase_error_cycle1_percent"] if r else None}
    dt9 = b.L / 9 / b.c / math.sqrt(2.0)
    pred = {"fe_default": predicted_fundamental_phase_percent(b, 100, 4.9344e-6, 40),
            "fe_9_elements": predicted_fundamental_phase_percent(b, 9, dt9, 40),
            "fe_9_elements_central_difference": predicted_fundamental_phase_percent(b, 9, 0.0, 40, "cd", 0.9999),
            "paper_scheme_9_increments": predicted_paper_scheme_lag_percent(b, 9, 40)}
    mdef = meas["fe_default"]["maxima"]
    r1 = ctx.get(c9cd1)
    H1 = load_history(r1.path("history_fe.csv"))
    res = {
        "elongation_max_times_cycle1": float(mdef[0]), "elongation_max_times_cycle40": float(mdef[39]),
        "elongation_max_times_exact": {"cycle1": float(b.maxima_exact(1)), "cycle40": float(b.maxima_exact(40))},
        "phase_error_cycle40_percent": {k: meas[k]["crossing"][40] for k in meas},
        "phase_error_cycle1_percent": {k: meas[k]["crossing"][1] for k in meas},
        "phase_error_cycle40_percent_of_elapsed_time": {k: meas[k]["of_time_40"] for k in meas},
        "fundamental_phase_error_cycle40_percent": {k: meas[k]["fundamental"][40] for k in meas},
        "fundamental_phase_error_cycle40_percent_predicted": pred,
        "phase_error_cycle40_percent_vs_20_term_series": {k: meas[k]["compare_40"] for k in meas if meas[k]["compare_40"] is not None},
        "elongation_error_vs_20_term_series": {
            k: {"max": methods[k][2].json["elongation_max_rel_error"], "rms": methods[k][2].json["elongation_rms_rel_error"]}
            for k in ("fe_default", "fe_9_elements", "fe_9_elements_central_difference")},
        "central_difference_courant_1_max_abs_P_mid_last_cycle": float(np.max(np.abs(H1["P_mid"][H1["t"] > 0.0557]))),
    }
    ctx.results.update(res)
    if ctx.check:
        return

    t1, t40 = shape_times_cycle(b, 1), shape_times_cycle(b, 40)
    st = "output.shape_times=[" + ", ".join(f"{x:.7g}" for x in t1 + t40) + "]"
    rs = Case("run_paper_shapes", "run", PAPER_DECK, [st])
    ss = Case("series_paper_shapes", "series", PAPER_DECK, [st])
    ctx.submit(rs, ss)

    def render():
        plt = pyplot()
        rcmp = methods["fe_default"][2]
        S = load_history(rcmp.path("history_series.csv"))
        labels = {"fe_default": "FE, meshes/paper.toml (100 elements)", "fe_9_elements": "FE, 9 elements (Newmark)",
                  "fe_9_elements_central_difference": "FE, 9 elements (central difference, lumped)",
                  "paper_scheme_9_increments": "paper's scheme, 9 increments"}
        styles = {"fe_default": "C0-", "fe_9_elements": "C1.-", "fe_9_elements_central_difference": "C2x--",
                  "paper_scheme_9_increments": "C3o"}
        fig, ax = plt.subplots(2, 1, figsize=(9, 6.4))
        for a, cyc in zip(ax, (1, 40)):
            lo, hi = float(b.t_of_phase(2 * math.pi * (cyc - 1))), float(b.t_of_phase(2 * math.pi * cyc))
            m = (S["t"] >= lo) & (S["t"] <= hi)
            a.plot(S["t"][m] * 1e3, S["elongation"][m], "k-", lw=2.2, alpha=0.35, label="series, 20 terms")
            for key in ("fe_default", "fe_9_elements", "fe_9_elements_central_difference", "paper_scheme_9_increments"):
                t, e, _ = methods[key]
                mm = (t >= lo) & (t <= hi)
                a.plot(t[mm] * 1e3, e[mm], styles[key], ms=3, lw=0.9, label=labels[key])
            a.set_xlabel("t (ms)")
            a.set_ylabel("elongation u(L/2) - u(-L/2) (in)")
            a.set_title(f"cycle {cyc}" + (" (cf. Fig. 6.2)" if cyc == 1 else " (cf. Figs. 6.3, 6.4)"))
        ax[0].legend(loc="lower center", ncol=2)
        fig_el = save(fig, "sec3_elongation.png")

        RS = load_shapes(ctx.get(rs).path("shapes.csv"))
        SS = load_shapes(ctx.get(ss).path("shapes.csv"))
        fig, ax = plt.subplots(1, 2, figsize=(10, 3.6))
        times = sorted(RS)
        for a, sel, title in ((ax[0], times[:5], "first cycle (cf. Fig. 5.3)"), (ax[1], times[5:], "40th cycle (cf. Fig. 5.4)")):
            for k, tt in enumerate(sel):
                a.plot(RS[tt]["x"], RS[tt]["u"], color=f"C{k}", label=f"t = {g(tt * 1e3, 5)} ms")
                a.plot(SS[tt]["x"], SS[tt]["u"], "k:", lw=1.0)
            a.set_xlabel("x (in)")
            a.set_ylabel("u (in)")
            a.set_title(title + "; dotted: series")
            a.legend(fontsize=7)
        fig_sh = save(fig, "sec3_shapes.png")

        fig, ax = plt.subplots(1, 2, figsize=(10, 3.6))
        for key in ("fe_default", "fe_9_elements", "fe_9_elements_central_difference", "paper_scheme_9_increments"):
            pe, fph = meas[key]["crossing"], meas[key]["fundamental"]
            ax[0].plot(list(pe), list(pe.values()), styles[key][:2] + "-", ms=3, label=labels[key])
            ax[1].plot(list(fph), list(fph.values()), styles[key][:2] + "-", ms=3, label=labels[key])
        kk = np.arange(1, 42)
        ax[0].plot(kk, PAPER_PERIOD_DIFFERENCE * b.maxima_exact(kk) / b.period_exact(kk), "r:", label="0.275 % of the elapsed time")
        ax[0].axhline(PAPER_PERIOD_DIFFERENCE, color="r", ls="--", lw=0.8, label="0.275 % of a period")
        ax[0].set_ylim(-3, 12)
        ax[0].set_title("maximum (crossing midpoint) minus exact")
        ax[1].set_title("fundamental (first mode) phase, least squares per cycle")
        for a in ax:
            a.set_xlabel("axial cycle k")
            a.set_ylabel("per cent of the period")
        ax[0].legend(fontsize=7)
        fig_ph = save(fig, "sec3_phase.png")

        order = ("paper_scheme_9_increments", "fe_9_elements_central_difference", "fe_9_elements", "fe_default")
        rows = []
        for key in order:
            mm = meas[key]
            rows.append([labels[key], g(mm["crossing"][1], 3), g(mm["crossing"][40], 3),
                         g(mm["compare_40"], 3) if mm["compare_40"] is not None else "-",
                         g(mm["of_time_40"], 3), g(mm["fundamental"][40], 3), g(pred[key], 3)])
        runs = [ctx.get(c) for c in (cd, c9, c9cd, c9cd1, rs, ss)]
        pm = meas["paper_scheme_9_increments"]
        t40x = float(b.maxima_exact(40))
        tau9 = b.L / 9.0 / b.c
        cmp_j = rcmp.json
        return f"""## 3. Axial response (Figs. 5.3, 5.4, 6.2-6.4) and the paper's 0.275 %

**Paper.** Figs. 5.3 and 5.4 show the series' axial deflection through the first and the 40th
cycle; Figs. 6.2-6.4 compare finite differences with the 20-term series. Sec. 6.2: "The actual time
at which the indicated displacement occurs is slightly (0.275 per cent) different for the two
methods, which is attributed to error accumulation in the finite-difference solution over the 720
time increments." The scheme (Sec. 6.1): central differences (6.3)-(6.4), the end conditions (6.7),
(6.8) by ghost nodes, nine increments of length, tau^2 <= h^2/c^2 (6.17).

**vmbeam.** Four solutions against the exact maxima times (the closed form of Sec. 1, the limit of
the series; `docs/validation.md` Sec. 1):

- the paper's scheme, written here in numpy (`paper_scheme`, 30 lines): nine increments, lumped
  mass (the ghost-node form is the lumped bar), Courant number exactly 1 with tau = h/c(t)
  recomputed every step from the current mass, as the paper says;
- vmbeam's FE at nine elements with the deck's method (Newmark, consistent mass, dt = h/(c sqrt 2));
- vmbeam's FE at nine elements with the paper's method: central difference, lumped mass, the
  automatic step at `solver.safety = 0.9999`. The lateral field's explicit limit would refuse this
  step (beam element limit 2.2e-5 s against the bar's 7.75e-5 s); from zero lateral initial
  conditions the lateral field stays exactly zero (Sec. 6) and does not act on the axial one, so
  `body.I = 0.01` moves its limit out of the way without changing the axial answer. At
  `solver.safety = 1` the run is marginally unstable: the step taken at t_n is the limit of the mass
  at t_n, the mass at t_n+1 is smaller, so the Courant number exceeds 1 by beta tau / 2 = 1.4e-5 in
  every step, and the sawtooth mode grows (its P_mid reaches {g(res['central_difference_courant_1_max_abs_P_mid_last_cycle'], 3)} lb in the
  last cycle, against 81,390 lb of the physical swing);
- the default deck `meshes/paper.toml` (100 elements, Newmark, dt = h/(c sqrt 2)).

Two measures: the time of each elongation maximum as `compare` times it (midpoint of the crossings
of the static level), and the phase of the fundamental alone (least squares over each cycle). The
predicted fundamental phase comes from the discrete dispersion relations of each scheme, with the
wave speed growing as the mass burns (`docs/validation.md` Sec. 6).

{commands(runs)}

{table(["solution", "max. 1 (% period)", "max. 40 (% period)", "max. 40, `compare` vs 20-term series", "max. 40 (% of elapsed time)", "fundamental, cycle 40 (% period)", "predicted fundamental (% period)"], rows)}

The default deck's FE maxima: cycle 1 at {g(res['elongation_max_times_cycle1'], 7)} s and cycle 40 at
{g(res['elongation_max_times_cycle40'], 7)} s (exact {g(float(b.maxima_exact(1)), 7)} s and {g(t40x, 7)} s); against the
20-term series its elongation error is {g(100 * cmp_j['elongation_max_rel_error'], 3)} % (max) and
{g(100 * cmp_j['elongation_rms_rel_error'], 3)} % (rms) of the amplitude.

{fig_el}

{fig_sh}

{fig_ph}

**Verdict.** The paper's scheme at Courant number 1 is the exact d'Alembert solution on its grid: with
tau = h/c(t) every coefficient of (6.4) and the relief tau^2 T/M = h^2 T/(EA L) are the same in every
step, so the solution *in step numbers* is the constant-mass one and only the time labels sum
tau(t). Its 40th maximum is late by {g(pm['crossing'][40], 3)} % of a period, {g(pm['of_time_40'], 2)} % of
the elapsed time. That is the one error left: the uniform-step recurrence (6.4) is used with an
increment that shrinks, so its time sum h/c(t_j) runs ahead of the integral of ds/c by
(tau_0/2)(1 - (1 - beta t)^(1/2)), predicted {g(pred['paper_scheme_9_increments'], 3)} % of a period. (vmbeam's central difference
takes variable steps at second order and has no such lag.) The paper's 0.275 % is therefore not the
truncation error of its scheme. Read as a
percentage of the elapsed time ({g(t40x, 4)} s), it is {g(PAPER_PERIOD_DIFFERENCE / 100 * t40x / tau9, 3)} increments of
0.0000775 s, i.e. two of the 720 increments (0.278 %), the resolution at which the paper printed its
solution; read as a percentage of a period it would be 1/20 of an increment, below what 18
increments per cycle resolve. The likeliest reading is a difference of two output increments
between the two printed solutions; the paper does not say how it was measured, and the sources
that could produce it are outside the scheme (a series evaluated with the small-time form (5.49)
would lag by beta t/4 = {g(100 * b.beta * t40x / 4, 3)} % of the elapsed time; the misprinted sign of (5.47)
would double that). This is a plausible reading, not a reproduction.

vmbeam's FE at nine elements with Newmark is {g(meas['fe_9_elements']['crossing'][40], 3)} % of a period early at the 40th
maximum, although its fundamental is only {g(meas['fe_9_elements']['fundamental'][40], 2)} % off (predicted {g(pred['fe_9_elements'], 2)} %):
at nine elements the harmonics of the triangle-shaped elongation are dispersed (the dispersion
relations give modes 3, 5, 7 and 9 frequencies {", ".join(g(100 * (discrete_frequency_ratio(9, i, "newmark-consistent", 1 / math.sqrt(2)) - 1), 2) for i in (3, 5, 7, 9))} % off), so that
after 40 cycles they have drifted by whole periods against the fundamental and move the crossings
of the static level. The same holds for the paper's method in vmbeam (central difference at
Courant 0.9999: fundamental {g(meas['fe_9_elements_central_difference']['fundamental'][40], 2)} %, maximum {g(meas['fe_9_elements_central_difference']['crossing'][40], 3)} %): 1e-4 below
Courant 1 the highest mode, the sawtooth, is already {g(100 * (discrete_frequency_ratio(9, 9, "cd", 0.9999) - 1), 2)} % off. The default
deck is {g(meas['fe_default']['crossing'][40], 2)} % of a period early at the 40th maximum (`compare`, against the 20-term series:
{g(meas['fe_default']['compare_40'], 2)} %), with its fundamental within {g(abs(meas['fe_default']['fundamental'][40]), 1)} % (predicted
{g(pred['fe_default'], 1)} %): {g(PAPER_PERIOD_DIFFERENCE / abs(meas['fe_default']['crossing'][40]), 2)} times smaller than the paper's figure read as a period fraction, and
{g(PAPER_PERIOD_DIFFERENCE / abs(meas['fe_default']['of_time_40']), 2)} times smaller read as a fraction of the elapsed time. Figs. 5.3/5.4: the FE shapes lie on the series
shapes in both cycles; the 40th cycle's shapes have the smaller amplitude (1 - beta t)^(1/4) and
the shorter period that the paper points out.
"""
    ctx.sections.append(("3", render))


# ----------------------------------------------------------------------------------------------
# 4. Rigid flight (Fig. 6.1)
# ----------------------------------------------------------------------------------------------

def rigid_closed_form(b, t):
    """X(t) of (5.8) from rest with M = M0 (1 - beta t) and constant thrust:
    X = T/(M0 beta^2) [(1 - beta t) ln(1 - beta t) + beta t] - g t^2 / 2."""
    s = 1.0 - b.beta * t
    return b.T / (b.M0 * b.beta ** 2) * (s * np.log(s) + b.beta * t) - 0.5 * b.g * t ** 2


def sec4(ctx):
    b = ctx.body
    r = ctx.get(case_full_burn_paper())
    H = ctx.once("history_full_burn_paper_deck", lambda: load_history(r.path("history.csv")))
    t, X = H["t"], H["X"]
    Xc = rigid_closed_form(b, t)
    Xk = 0.5 * (b.T / b.M0 - b.g) * t ** 2
    err = float(np.max(np.abs(X - Xc)) / np.max(np.abs(Xc)))
    sel = [0.25, 0.5, 1.0, 1.5, 2.0]
    idx = [int(np.argmin(np.abs(t - s))) for s in sel]
    res = {"rigid_flight": {"X_at_2s": float(X[idx[-1]]), "X_constant_mass_at_2s": float(Xk[idx[-1]]),
                            "max_rel_error_vs_closed_form": err}}
    ctx.results.update(res)

    def render():
        plt = pyplot()
        fig, ax = plt.subplots(1, 2, figsize=(9, 3.4))
        step = max(1, len(t) // 2000)
        ax[0].plot(t[::step], X[::step] / 12.0, "C0-", label="vmbeam, burning (M = M0 (1 - beta t))")
        ax[0].plot(t[::step], Xc[::step] / 12.0, "k:", label="closed form of (5.8)")
        ax[0].plot(t[::step], Xk[::step] / 12.0, "C1--", label="constant mass, constant thrust")
        ax[0].set_xlabel("t (s)")
        ax[0].set_ylabel("X (ft)")
        ax[0].legend()
        ax[1].plot(t[::step][1:], (X[::step][1:] / Xk[::step][1:]), "C0-")
        ax[1].set_xlabel("t (s)")
        ax[1].set_ylabel("X burning / X constant mass")
        fig_md = save(fig, "sec4_rigid_flight.png")
        rows = [[g(t[i], 4), g(X[i], 6), g(Xc[i], 6), g(Xk[i], 6), g(X[i] / Xk[i], 5)] for i in idx]
        return f"""## 4. Rigid flight (Fig. 6.1)

**Paper.** Fig. 6.1 plots the linear rigid-body displacement of the burning missile and, for
comparison, of a constant-mass missile of constant thrust (Sec. 6.2); the OCR text has no values.
(5.8) with the m_C v_C term zero (4.2): M(t) X'' = T - M(t) g in vertical flight.

**vmbeam.** The `X` column of the full-burn run of the paper deck (Sec. 8) against the closed form
of (5.8) from rest, X = T/(M0 beta^2) [(1 - beta t) ln(1 - beta t) + beta t] - g t^2/2, and the
constant-mass, constant-thrust X = (T/M0 - g) t^2/2.

{commands([r])}

{table(["t (s)", "X vmbeam (in)", "X closed form (in)", "X constant mass (in)", "ratio burning/constant"], rows)}

{fig_md}

**Verdict.** vmbeam's rigid flight equals the closed form of (5.8) to {g(err, 2)} of X over the whole
run. The burning rocket pulls ahead of the constant-mass one as its mass falls: {g(100 * (X[idx[-1]] / Xk[idx[-1]] - 1), 3)} %
farther at 2 s, when 72.7 % of the propellant is gone. This is the trend of the paper's Fig. 6.1; its
values cannot be read from the OCR text.
"""
    ctx.sections.append(("4", render))


# ----------------------------------------------------------------------------------------------
# 5. Lateral (Figs. 6.5, 6.6)
# ----------------------------------------------------------------------------------------------

BURN_TIMES = [0.0, 0.25, 0.5, 0.75, 1.0, 1.25, 1.5, 1.75, 2.0]
I_PAPER_LATERAL = 10.48


def case_modes(name, deck=PAPER_DECK, sets=(), time_=None, count=2):
    opts = ["--count", str(count)] + (["--time", fmt_set(time_)] if time_ is not None else [])
    return Case(name, "modes", deck, sets, opts)


def decrease_percent(j):
    return 100.0 * (1.0 - j["lateral_unstressed_rad_s"][0] / j["lateral_rad_s"][0])


def zero_crossings(t, y):
    s = np.signbit(y)
    k = np.nonzero(s[1:] != s[:-1])[0]
    return t[k] - y[k] * (t[k + 1] - t[k]) / (y[k + 1] - y[k])


def inst_frequency(t, y):
    """Instantaneous frequency from the zero crossings: 2 pi over the time between a crossing and
    the next but one, at their midpoint."""
    tc = zero_crossings(t, y)
    return 0.5 * (tc[2:] + tc[:-2]), 2.0 * math.pi / (tc[2:] - tc[:-2])


def secant_I(ctx, name, deck, sets, target, i0, iters, key):
    """I at which a frozen quantity reaches `target`, by the model omega^2 = kappa I + g_s of a beam
    whose unstressed omega^2 is proportional to I (the prestress term g_s does not depend on I):
    each step reads kappa and g_s from `modes` at the current I."""
    I = i0
    hist = []
    for k in range(iters + 1):
        r = ctx.get(case_modes(f"{name}_{k}", deck, list(sets) + [f"body.I={fmt_set(I)}"], count=1))
        j = r.json
        w0, wp = j["lateral_unstressed_rad_s"][0], j["lateral_rad_s"][0]
        hist.append((I, r))
        if k == iters:
            break
        kappa, gs = w0 ** 2 / I, wp ** 2 - w0 ** 2
        I = float(f"{key(kappa, gs, target):.7g}")
    return I, hist


def sec5(ctx):
    b = ctx.body
    m92 = case_modes("modes_I_92_79")
    m10 = case_modes("modes_I_10_48", sets=[f"body.I={I_PAPER_LATERAL}"])
    m10e = case_modes("modes_I_10_48_effective", sets=[f"body.I={I_PAPER_LATERAL}", "model.pressure_tension=effective"])
    ctx.submit(m92, m10, m10e)
    if not ctx.check:
        li = Case("lateral_initial", "run", "validation/decks/lateral_initial.toml")
        li0 = Case("lateral_initial_no_pressure", "run", "validation/decks/lateral_initial.toml", ["flow.chamber_pressure=0"])
        lb = Case("lateral_burn_I_10_48", "run", "validation/decks/lateral_burn.toml")
        lb0 = Case("lateral_burn_I_10_48_no_pressure", "run", "validation/decks/lateral_burn.toml", ["flow.chamber_pressure=0"])
        lbe = Case("lateral_burn_I_10_48_effective", "run", "validation/decks/lateral_burn.toml",
                   ["model.pressure_tension=effective", "solver.t_end=0.1"])
        lbx = Case("lateral_burn_I_10_48_effective_to_1s", "run", "validation/decks/lateral_burn.toml",
                   ["model.pressure_tension=effective", "solver.t_end=1.0"], may_fail=True)
        frozen = {(m, t): case_modes(f"modes_I_10_48_{m}_t_{t:.2f}", sets=[f"body.I={I_PAPER_LATERAL}", f"model.pressure_tension={m}"], time_=t)
                  for m in ("wall", "effective") for t in BURN_TIMES}
        ctx.submit(li, li0, lb, lb0, lbe, lbx, *frozen.values())
    j92, j10, j10e = ctx.get(m92).json, ctx.get(m10).json, ctx.get(m10e).json

    def key(kappa, gs, d):
        q = (1.0 - d / 100.0) ** 2
        return gs * q / (kappa * (1.0 - q))

    I58, hist = secant_I(ctx, "modes_I_for_5_8_percent", PAPER_DECK, [], PAPER_PERIOD_DECREASE, I_PAPER_LATERAL, 2, key)
    jl = hist[-1][1].json
    kappa = jl["lateral_unstressed_rad_s"][0] ** 2 / I58
    gs = jl["lateral_rad_s"][0] ** 2 - jl["lateral_unstressed_rad_s"][0] ** 2
    res = {
        "lateral_period_decrease_percent": {"I_92_79": decrease_percent(j92), "I_10_48": decrease_percent(j10),
                                            "I_10_48_effective_tension": decrease_percent(j10e)},
        "I_for_5_8_percent": I58,
        "I_for_5_8_percent_check": decrease_percent(jl),
        "I_for_5_75_to_5_85_percent": [key(kappa, gs, 5.85), key(kappa, gs, 5.75)],
        "lateral_first_bending_rad_s_I_10_48": {"unstressed": j10["lateral_unstressed_rad_s"][0], "wall": j10["lateral_rad_s"][0],
                                                "effective": j10e["lateral_rad_s"][0]},
        "rigid_rotation_pseudo_mode_rad_s": {"I_92_79": j92["rigid_modes"]["lateral_rad_s"][-1],
                                             "I_10_48": j10["rigid_modes"]["lateral_rad_s"][-1],
                                             "I_10_48_effective": min(j10e["rigid_modes"]["lateral_rad_s"])},
    }
    ctx.results.update(res)
    if ctx.check:
        return

    R = {c.name: ctx.get(c) for c in (li, li0, lb, lb0, lbe)}
    rx = ctx.get(lbx)
    import re
    mdiv = re.search(r"diverged at t = ([0-9.eE+-]+)", rx.stderr)
    t_div = float(mdiv.group(1)) if mdiv else None
    Hi, Hi0 = load_history(R["lateral_initial"].path("history.csv")), load_history(R["lateral_initial_no_pressure"].path("history.csv"))
    tc, tc0 = zero_crossings(Hi["t"], Hi["y_mid"]), zero_crossings(Hi0["t"], Hi0["y_mid"])
    T1, T10 = tc[2] - tc[0], tc0[2] - tc0[0]
    T3, T30 = (tc[6] - tc[0]) / 3, (tc0[6] - tc0[0]) / 3
    meas_dec = 100.0 * (1.0 - T1 / T10)
    meas_dec4 = 100.0 * (1.0 - T3 / T30)
    FZ = {k: ctx.get(c).json for k, c in frozen.items()}
    Hb = {k: load_history(R[k].path("history.csv")) for k in ("lateral_burn_I_10_48", "lateral_burn_I_10_48_no_pressure", "lateral_burn_I_10_48_effective")}
    fw = {k: inst_frequency(H["t"], H["y_mid"]) for k, H in Hb.items()}
    w_wall0, w_un0 = j10["lateral_rad_s"][0], j10["lateral_unstressed_rad_s"][0]
    scale_dev = max(abs(FZ[("wall", t)]["lateral_rad_s"][0] * math.sqrt(1 - b.beta * t) / w_wall0 - 1) for t in BURN_TIMES)

    def frozen_at(w0, t):
        return w0 / np.sqrt(1.0 - b.beta * t)

    tm, wm = fw["lateral_burn_I_10_48"]
    tm0, wm0 = fw["lateral_burn_I_10_48_no_pressure"]
    rel = wm / frozen_at(w_wall0, tm) - 1.0
    rel0 = wm0 / frozen_at(w_un0, tm0) - 1.0
    ctx.results["lateral_measured"] = {
        "initial_period_decrease_percent": meas_dec, "three_period_decrease_percent": meas_dec4,
        "frequency_vs_frozen_rel": {"wall_mean": float(np.mean(rel)), "wall_max_abs": float(np.max(np.abs(rel))),
                                    "unstressed_mean": float(np.mean(rel0)), "unstressed_max_abs": float(np.max(np.abs(rel0)))},
        "effective_tension_divergence_time": t_div}

    def render():
        plt = pyplot()
        fig, ax = plt.subplots(1, 2, figsize=(10, 3.6))
        ax[0].plot(Hi["t"] * 1e3, Hi["y_fwd"], "C0-", label="with the axial strain (p = 2,000 psi)")
        ax[0].plot(Hi0["t"] * 1e3, Hi0["y_fwd"], "C1--", label="without (p = 0)")
        ax[0].set_xlabel("t (ms)")
        ax[0].set_ylabel("y(+L/2) (in)")
        ax[0].set_title("cf. Fig. 6.5")
        ax[0].legend(loc="lower left")
        S, S0 = load_shapes(R["lateral_initial"].path("shapes.csv")), load_shapes(R["lateral_initial_no_pressure"].path("shapes.csv"))
        for k, tt in enumerate(sorted(S)):
            ax[1].plot(S[tt]["x"], S[tt]["y"], color=f"C{k}", label=f"t = {g(tt * 1e3, 4)} ms")
            t0 = sorted(S0)[k]
            ax[1].plot(S0[t0]["x"], S0[t0]["y"], color=f"C{k}", ls=":")
        ax[1].set_xlabel("x (in)")
        ax[1].set_ylabel("y (in)")
        ax[1].set_title("cf. Fig. 6.6; dotted: without the axial strain")
        ax[1].legend(fontsize=7)
        fig1 = save(fig, "sec5_lateral_response.png")

        fig, ax = plt.subplots(1, 2, figsize=(10, 3.6))
        T = np.array(BURN_TIMES)
        ax[0].plot(T, [FZ[("wall", t)]["lateral_unstressed_rad_s"][0] for t in T], "k^-", ms=4, label="frozen, unstressed")
        ax[0].plot(T, [FZ[("wall", t)]["lateral_rad_s"][0] for t in T], "C0s-", ms=4, label="frozen, P_s (paper, wall)")
        ax[0].plot(T, [FZ[("effective", t)]["lateral_rad_s"][0] for t in T], "C2o-", ms=4, label="frozen, P_s - p A_F (effective)")
        st = max(1, len(tm) // 150)
        ax[0].plot(tm[::st], wm[::st], "C0.", ms=3, label="measured, P (dynamic), wall")
        ax[0].plot(tm0[::st], wm0[::st], "k.", ms=3, label="measured, p = 0")
        te, we = fw["lateral_burn_I_10_48_effective"]
        ax[0].plot(te, we, "C2x", ms=4, label="measured, effective (to 0.1 s)")
        ax[0].set_xlabel("t (s)")
        ax[0].set_ylabel("first bending frequency (rad/s)")
        ax[0].legend(fontsize=7)
        ax[1].plot(T, [FZ[("wall", t)]["rigid_modes"]["lateral_rad_s"][-1] for t in T], "C0s-", ms=4, label="wall")
        ax[1].plot(T, [min(FZ[("effective", t)]["rigid_modes"]["lateral_rad_s"]) for t in T], "C2o-", ms=4, label="effective (omega^2 < 0)")
        ax[1].set_xlabel("t (s)")
        ax[1].set_ylabel("sign(omega^2) sqrt|omega^2| (rad/s)")
        ax[1].set_title("rigid-rotation pseudo-mode")
        ax[1].legend()
        fig2 = save(fig, "sec5_frequencies.png")
        d = res["lateral_period_decrease_percent"]
        rows = [["92.79 (meshes/paper.toml, ratio 4)", g(j92["lateral_unstressed_rad_s"][0], 7), g(j92["lateral_rad_s"][0], 7), g(d["I_92_79"], 4), g(j92["rigid_modes"]["lateral_rad_s"][-1], 4)],
                ["10.48", g(j10["lateral_unstressed_rad_s"][0], 7), g(j10["lateral_rad_s"][0], 7), g(d["I_10_48"], 4), g(j10["rigid_modes"]["lateral_rad_s"][-1], 4)],
                ["10.48, effective tension", g(j10e["lateral_unstressed_rad_s"][0], 7), g(j10e["lateral_rad_s"][0], 7), g(d["I_10_48_effective_tension"], 4), g(min(j10e["rigid_modes"]["lateral_rad_s"]), 4)],
                [f"{g(I58, 6)} (found)", g(jl["lateral_unstressed_rad_s"][0], 7), g(jl["lateral_rad_s"][0], 7), g(res["I_for_5_8_percent_check"], 5), "-"]]
        rows2 = []
        for t in BURN_TIMES:
            fz, fe = FZ[("wall", t)], FZ[("effective", t)]
            sel = np.abs(tm - t) <= 0.03
            meas = float(np.mean(rel[sel])) if np.any(sel) else None
            rows2.append([g(t, 3), g(fz["lateral_unstressed_rad_s"][0], 6), g(fz["lateral_rad_s"][0], 6), g(fe["lateral_rad_s"][0], 6),
                          g(100 * meas, 2) if meas is not None else "-", g(fz["rigid_modes"]["lateral_rad_s"][-1], 4), g(min(fe["rigid_modes"]["lateral_rad_s"]), 4)])
        runs = [ctx.get(c) for c in (m92, m10, m10e)] + [h[1] for h in hist] + [R[k] for k in R] + [rx] + [ctx.get(c) for c in frozen.values()]
        fwr = ctx.results["lateral_measured"]["frequency_vs_frozen_rel"]
        return f"""## 5. Lateral (Figs. 6.5, 6.6)

**Paper.** Sec. 6.2: an example with an initial lateral deformation (Figs. 6.5, 6.6); "The stiffening
due to the internal pressure also produced a decrease in the initial period of vibration of 5.8%
compared to the period of a force-free beam of constant mass." The paper does not give I. Its
lateral equation (5.10) carries the axial force P = EA u_x (5.11), with the wall tension from the
closure forces and no fluid pressure term.

**vmbeam.** `modes` at t = 0 (full basis, rigid modes included; Physics notes of README.md) for the
paper deck's I = 92.79 in^4, for I = 10.48 in^4 with the paper's wall tension and with the effective
tension P - p A_F (`model.pressure_tension = "effective"`); the I of the 5.8 % by two secant steps
on omega^2 = kappa I + g_s. The response from the first bending mode (0.01 in at the ends) with and
without the axial strain (chamber pressure 0) over four lateral periods; the frozen frequencies at
nine times of the burn; the instantaneous frequency from the zero crossings of y(0) over a burn
(`validation/decks/lateral_burn.toml`, 40 elements, step following the burn).

{commands(runs)}

{table(["I (in^4)", "unstressed (rad/s)", "prestressed (rad/s)", "period decrease (%)", "pseudo-mode (rad/s)"], rows)}

The paper's 5.8 % (rounded: 5.75 to 5.85 %) needs I = {g(res['I_for_5_75_to_5_85_percent'][0], 4)} to {g(res['I_for_5_75_to_5_85_percent'][1], 4)} in^4.
Measured from the response (zero crossings of y(0)), the first period with the axial strain is
{g(meas_dec, 3)} % shorter than without, and {g(meas_dec4, 3)} % over the first three periods.

{table(["t (s)", "unstressed", "P_s (wall)", "P_s - p A_F (effective)", "measured / frozen P_s - 1, wall (%, mean over +-0.03 s)", "pseudo-mode, wall", "pseudo-mode, effective"], rows2)}

{fig1}

{fig2}

**Verdict.** I = {g(I58, 4)} in^4 reproduces the paper's 5.8 % with the paper's model (the paper deck's
I = 92.79 in^4 gives only {g(d['I_92_79'], 2)} %: the same prestress stiffening g_s on a stiffer beam).
The response confirms it: the lateral period with the axial strain is {g(meas_dec, 2)} % shorter over the first
cycle, although the axial force is zero at t = 0 and swings between 0 and 2 P_s (the lateral mode
averages the fast axial oscillation). The trend agrees with the paper (stiffening by the internal
pressure) but the physics does not: with the effective tension of a pressurised tube the closures'
tension p A_F is cancelled by the fluid's push on the curved wall, and the same body *softens* by
{g(-d['I_10_48_effective_tension'], 2)} % (the period grows), from the compression of the inertial relief alone.
Over the burn all frozen frequencies scale like (1 - beta t)^(-1/2) (K constant, M proportional to
m(t); largest departure of the modes from this scaling {g(scale_dev, 1)}), and the measured instantaneous
frequency follows the frozen P_s frequency to {g(100 * fwr['wall_max_abs'], 2)} % (mean {g(100 * fwr['wall_mean'], 2)} %), the unstressed
run its frozen frequency to {g(100 * fwr['unstressed_max_abs'], 2)} %. The rigid-rotation pseudo-mode (axis-fixed end loads) is
{g(res['rigid_rotation_pseudo_mode_rad_s']['I_10_48'], 3)} rad/s with the wall tension; with the effective tension it is statically unstable
(omega = {g(res['rigid_rotation_pseudo_mode_rad_s']['I_10_48_effective'], 3)} rad/s, i.e. omega^2 < 0), and a transient run with that model
diverges{'' if t_div is None else f' at t = {g(t_div, 4)} s'} (`vmbeam: failed: the solution diverged`) as the pseudo-mode grows from
round-off: the effective-tension model with axis-fixed loads is usable for frozen frequencies and
short runs only (a follower-load option would remove the pseudo-mode's stiffness, see Sec. 10).
"""
    ctx.sections.append(("5", render))


# ----------------------------------------------------------------------------------------------
# 6. Lateral non-excitation and parametric response (Sec. 6.2)
# ----------------------------------------------------------------------------------------------

RATIO_DECKS = [(0.5, "meshes/ratio_0_5.toml"), (1.0, "meshes/ratio_1.toml"), (2.0, "meshes/ratio_2.toml"),
               (3.0, "meshes/ratio_3.toml"), (4.0, PAPER_DECK)]
SWEEP = [-0.0015, -0.00075, 0.0, 0.00075, 0.0015]


def deck_I(deck):
    with open(os.path.join(ROOT, deck), "rb") as f:
        return tomllib.load(f)["body"]["I"]


def sec6(ctx):
    b = ctx.body
    nonexc = [(ratio, deck, Case(f"non_excitation_ratio_{g(ratio)}".replace(".", "_"), "run", deck)) for ratio, deck in RATIO_DECKS]
    ctx.submit(*[c for _, _, c in nonexc])
    if not ctx.check:
        par = [(ratio, deck_I(deck), Case(f"parametric_ratio_{g(ratio)}".replace(".", "_"), "run", "validation/decks/lateral_burn.toml",
                                         [f"body.I={fmt_set(deck_I(deck))}"])) for ratio, deck in RATIO_DECKS]
        ctx.submit(*[c for _, _, c in par])
    rows_ne, res_ne = [], []
    for ratio, deck, c in nonexc:
        r = ctx.get(c)
        H = load_history(r.path("history.csv"))
        S = load_shapes(r.path("shapes.csv"))
        m = max(float(np.max(np.abs(H[k]))) for k in ("y_aft", "y_mid", "y_fwd"))
        m = max([m] + [float(np.max(np.abs(s["y"]))) for s in S.values()])
        res_ne.append({"ratio": ratio, "I": deck_I(deck), "max_abs_y": m})
        rows_ne.append([g(ratio), deck, g(deck_I(deck), 6), g(m), g(float(np.max(np.abs(H["elongation"]))), 5)])
    ctx.results["lateral_non_excitation"] = res_ne
    if ctx.check:
        return

    # The principal region: first bending frequency of the prestressed body at half the first
    # axial frequency of the transient (pi c / L; the deck's step cancels the dispersion).
    target = b.w1 / 2.0

    def key(kappa, gs, w):
        return (w ** 2 - gs) / kappa

    deck40 = "validation/decks/lateral_burn.toml"
    I_t, hist = secant_I(ctx, "modes_tuned_2_to_1", deck40, [], target, deck_I("meshes/ratio_2.toml"), 2, key)
    sweep = []
    for d in SWEEP:
        I = float(f"{I_t * (1.0 + d):.7g}")
        sweep.append((d, I, Case(f"parametric_tuned_{'m' if d < 0 else 'p'}{abs(d) * 1e5:.0f}e-5", "run", deck40, [f"body.I={fmt_set(I)}"]),
                      case_modes(f"modes_tuned_{'m' if d < 0 else 'p'}{abs(d) * 1e5:.0f}e-5", deck40, [f"body.I={fmt_set(I)}"], count=1)))
    ctx.submit(*[c for s in sweep for c in s[2:]])
    gs_an, ratios = ctx.once("lateral_mode_coefficients", lambda: lateral_mode_coefficients(b))

    def estimates(jm):
        w0, wp = jm["lateral_unstressed_rad_s"][0], jm["lateral_rad_s"][0]
        gs = wp ** 2 - w0 ** 2
        a = ratios[:12] * gs
        mathieu = math.sqrt(max(0.0, (abs(a[0]) / (4.0 * wp)) ** 2 - (wp - target) ** 2))
        return wp, gs, a, mathieu

    rows_sw, res_sw = [], []
    for d, I, c, cm in sweep:
        r = ctx.get(c)
        H = load_history(r.path("history.csv"))
        sig, te, ae = growth_fit(b, H["t"], H["y_fwd"])
        wp, gs, a, mathieu = estimates(ctx.get(cm).json)
        fl = ctx.once(f"floquet_{I}", lambda: floquet_rate(wp, b.w1, a, steps=800))
        res_sw.append({"I": I, "growth_rate_per_s": sig, "floquet_estimate_per_s": fl, "mathieu_estimate_per_s": mathieu,
                       "detuning_rad_s": wp - target, "env": (te, ae)})
        rows_sw.append([g(I, 7), g(100 * d, 3), g(wp, 7), g(wp - target, 3), g(sig, 3), g(fl, 3), g(mathieu, 3)])
    tuned = res_sw[SWEEP.index(0.0)]
    res_par, rows_par, envs = [], [], {}
    for ratio, I, c in par:
        r = ctx.get(c)
        H = load_history(r.path("history.csv"))
        sig, te, ae = growth_fit(b, H["t"], H["y_fwd"])
        envs[ratio] = (te, ae)
        res_par.append({"ratio": ratio, "I": I, "growth_rate_per_s": sig})
        rows_par.append([g(ratio), g(I, 6), g(sig, 3), g(float(ae[-1] / ae[0]), 4)])
    wp_t = estimates(ctx.get(sweep[SWEEP.index(0.0)][3]).json)
    ctx.results["parametric"] = res_par
    ctx.results["parametric_tuned"] = {"I": tuned["I"], "growth_rate_per_s": tuned["growth_rate_per_s"],
                                       "floquet_estimate_per_s": tuned["floquet_estimate_per_s"],
                                       "mathieu_estimate_per_s": tuned["mathieu_estimate_per_s"]}
    ctx.results["parametric_sweep"] = [{k: v for k, v in s.items() if k != "env"} for s in res_sw]
    ctx.results["parametric_modulation"] = {"g_s_modes": wp_t[1], "g_s_closed_form": gs_an, "a1_over_g_s": float(ratios[0]),
                                            "a3_over_g_s": float(ratios[1])}

    def render():
        plt = pyplot()
        fig, ax = plt.subplots(1, 2, figsize=(10, 3.8))
        for ratio in envs:
            te, ae = envs[ratio]
            ax[0].semilogy(te, ae, "-", lw=0.9, label=f"ratio {g(ratio)} (I = {g(deck_I(dict(RATIO_DECKS)[ratio]), 6)})")
        te, ae = tuned["env"]
        ax[0].semilogy(te, ae, "k-", lw=1.4, label=f"tuned 2:1, I = {g(tuned['I'], 6)}")
        tt = np.linspace(0, 2.0, 200)
        pred = ae[0] * (1 - b.beta * tt) ** 0.25 * np.exp(tuned["floquet_estimate_per_s"] * 4 / (3 * b.beta) * (1 - (1 - b.beta * tt) ** 0.75))
        ax[0].semilogy(tt, pred, "r:", label="Floquet estimate, sigma0 (1 - beta t)^(-1/4)")
        ax[0].set_xlabel("t (s)")
        ax[0].set_ylabel("envelope of |y(+L/2)| (in)")
        ax[0].legend(fontsize=7)
        Is = np.array([s["I"] for s in res_sw])
        ax[1].plot(Is, [s["growth_rate_per_s"] for s in res_sw], "ko", label="measured (vmbeam run)")
        ax[1].plot(Is, [s["floquet_estimate_per_s"] for s in res_sw], "C0s--", label="Floquet, Hill equation (frozen)")
        ax[1].plot(Is, [s["mathieu_estimate_per_s"] for s in res_sw], "C1^:", label="Mathieu, first order")
        ax[1].axvline(deck_I("meshes/ratio_2.toml"), color="0.5", ls=":", label="meshes/ratio_2.toml (I = 371.16)")
        ax[1].set_xlabel("I (in^4)")
        ax[1].set_ylabel("growth rate at t = 0 (1/s)")
        ax[1].legend(fontsize=7)
        fig_md = save(fig, "sec6_parametric.png")
        runs = [ctx.get(c) for _, _, c in nonexc] + [ctx.get(c) for _, _, c in par] + [h[1] for h in hist] + [ctx.get(c) for s in sweep for c in s[2:]]
        r2 = [s for s in res_par if s["ratio"] == 2.0][0]
        return f"""## 6. Lateral non-excitation and parametric response (Sec. 6.2)

**Paper.** Sec. 6.2: "Further substantiation of the analytical solution was indicated by the lack of
any lateral deformation. Test cases included those where the ratio of the initial periods of
lateral and axial vibration was unity, as well as 2:1, 3:1, 4:1, and 0.5:1." Sec. 5.2 (after 5.45):
y is zero for zero initial conditions. Sec. VII repeats it.

**vmbeam.** (a) The `ratio_*` decks (meshes/paper.toml is the ratio 4) from zero lateral initial
conditions over 41 axial cycles. (b) The same I's on `validation/decks/lateral_burn.toml` (40
elements, the step following the burn, to t = 2.0 s) with an imperfection of 1e-6 L in the first
bending mode; growth rate sigma_0 fitted to the envelope as in `docs/validation.md` Sec. 4.
(c) The I at which the *prestressed* first bending frequency is half the first axial frequency
(pi c / L / 2 = {g(target, 7)} rad/s, frozen `modes` on the same mesh, two secant steps), and four
neighbours; the Floquet exponent of the frozen one-mode Hill equation and the first-order Mathieu
estimate, with the modulation amplitudes a_i from the mode shapes (a_1 = {g(float(ratios[0]), 4)} g_s,
a_3 = {g(float(ratios[1]), 4)} g_s, g_s = omega_ps^2 - omega_0^2 from `modes`; `docs/validation.md` Sec. 4).

{commands(runs)}

(a) Zero initial conditions:

{table(["ratio", "deck", "I (in^4)", "max abs y, history and shapes (in)", "max elongation (in)"], rows_ne)}

(b) With the 1e-6 L imperfection:

{table(["ratio", "I (in^4)", "growth rate sigma_0 (1/s)", "envelope at 2 s / at 0"], rows_par)}

(c) The principal (2:1) region of the prestressed body:

{table(["I (in^4)", "I - I_tuned (%)", "omega_ps (rad/s)", "omega_ps - w1/2 (rad/s)", "measured sigma_0 (1/s)", "Floquet (1/s)", "Mathieu (1/s)"], rows_sw)}

{fig_md}

**Verdict.** (a) vmbeam reproduces the paper exactly: from zero lateral initial conditions y is
identically zero (0.0 in every output, bit for bit) at all five ratios, because the lateral
equation is homogeneous in y and the integrators keep y = 0 exactly. (b) With an imperfection the
oscillating axial force does drive the lateral mode parametrically, but only where the first
bending frequency of the *prestressed* body lies in the principal region around half the axial
frequency. The nominal 2:1 deck (I = 371.16 in^4) is tuned on the *unstressed* frequency; the
prestress raises its first bending frequency by {g(hist[0][1].json['lateral_rad_s'][0] - target, 3)} rad/s above w1/2, {g((hist[0][1].json['lateral_rad_s'][0] - target) / (abs(ratios[0]) * wp_t[1] / (4 * target)), 2)} times the
half-width of the region ({g(abs(ratios[0]) * wp_t[1] / (4 * target), 3)} rad/s), so it only beats
(sigma_0 = {g(r2['growth_rate_per_s'], 2)} 1/s, no growth). The regions of the fundamental lie at w1 = 2 omega / n,
n = 1, 2, ...: no region has w1 > 2 omega, where ratios 3 and 4 lie (w1 = 3 and 4 omega), and ratios 1 and 0.5 sit at n = 2
and n = 4, whose widths are of order h^2 and h^4 with h = a_1/omega^2 = {g(abs(ratios[0]) * wp_t[1] / target ** 2, 2)}. (c) At I = {g(tuned['I'], 6)} in^4 ({g(100 * (1 - tuned['I'] / deck_I('meshes/ratio_2.toml')), 2)} % below the nominal deck) the
imperfection grows at sigma_0 = {g(tuned['growth_rate_per_s'], 3)} 1/s against {g(tuned['floquet_estimate_per_s'], 3)} 1/s (Floquet) and
{g(tuned['mathieu_estimate_per_s'], 3)} 1/s (Mathieu), {g(tuned['env'][1][-1] / tuned['env'][1][0], 3)} times over 2 s. Half a half-width off the centre the measured
rates fall off as the estimates do, a little less on one side ({g(res_sw[1]['growth_rate_per_s'], 2)} and {g(res_sw[3]['growth_rate_per_s'], 2)} 1/s against
{g(res_sw[1]['floquet_estimate_per_s'], 2)}): two e-foldings in 2 s leave the start from a pure bending mode in the fit, and the
frequencies of the run differ from the frozen ones by the step's (Omega dt)^2/12 = {g((target * b.L / 40 / b.c / math.sqrt(2)) ** 2 / 12, 2)}. Outside the region
the fitted rate is zero or negative: the envelope beats. Since the uniform burn scales every
frequency alike ((1 - beta t)^(-1/2)), the tuning holds through the burn while the rate grows like
(1 - beta t)^(-1/4). The growth is slow (an e-folding in about {g(1 / tuned['growth_rate_per_s'], 2)} s) because the
modulation is weak. The paper's non-excitation
statement is therefore right for its test cases, which were tuned on unstressed periods, and
would not hold for an imperfect body inside the region.
"""
    ctx.sections.append(("6", render))


# ----------------------------------------------------------------------------------------------
# 7. Chamber-pressure oscillation (end of Sec. 6.2)
# ----------------------------------------------------------------------------------------------

PO_FACTORS = [0.98, 0.99, 1.0, 1.01, 1.02, 1.03]
PO_DECK = "validation/decks/pressure_oscillation.toml"
PO_OMEGA = 4502.06   # rad/s, the deck's frequency (pi c / L to 6 digits)
STRAIN_LIMIT = 0.002  # the proportional limit of a steel case (added assumption, Sec. 10)


def sec7(ctx):
    b = ctx.body
    cases = []
    for f in PO_FACTORS:
        sets = [] if f == 1.0 else [f"flow.chamber_pressure.frequency={fmt_set(PO_OMEGA * f)}"]
        cases.append((f, Case(f"pressure_oscillation_{g(f)}".replace(".", "_"), "run", PO_DECK, sets)))
    cm = Case("pressure_oscillation_1_constant_mass", "run", PO_DECK, ["grain.burn_rate=0"])
    ctx.submit(*[c for _, c in cases], cm)
    rows, sweep, curves = [], [], {}
    for f, c in cases:
        r = ctx.get(c)
        H = load_history(r.path("history.csv"))
        tv, vv = maxima_values(H["t"], H["elongation"], b.es)
        k = int(np.argmax(vv))
        om = PO_OMEGA * f
        tr, er = ctx.once(f"resonance_reference_{g(f)}", lambda: resonance_reference(b, om, 0.01, 0.3))
        trv, vrv = maxima_values(tr, er, b.es)
        kr = int(np.argmax(vrv))
        t_cross = (1.0 - (b.w1 / om) ** 2) / b.beta if om > b.w1 else None
        curves[f] = (tv, vv, trv, vrv)
        sweep.append({"omega_rad_s": om, "peak_over_steady": vv[k] / b.es, "t_peak": tv[k],
                      "reference_peak_over_steady": vrv[kr] / b.es, "reference_t_peak": trv[kr], "t_resonance_crossing": t_cross})
        rows.append([g(f), g(om, 7), "-" if t_cross is None else g(t_cross, 3), g(vv[k] / b.es, 4), g(tv[k], 4),
                     g(vrv[kr] / b.es, 4), g(trv[kr], 4), g(vv[k] / b.L, 3)])
    r = ctx.get(cm)
    H = load_history(r.path("history.csv"))
    tcm, vcm = maxima_values(H["t"], H["elongation"], b.es)
    trc, erc = ctx.once("resonance_reference_constant_mass", lambda: resonance_reference(b, b.w1, 0.01, 0.3, burn=False))
    trcv, vrcv = maxima_values(trc, erc, b.es)
    slope = np.polyfit(tcm, vcm / b.es, 1)
    t_limit = (STRAIN_LIMIT * b.L / b.es - slope[1]) / slope[0]
    main = sweep[PO_FACTORS.index(1.0)]
    # The constant-pressure envelope (eps = 0) from the scheduled full burn, for comparison.
    rb = ctx.get(case_full_burn_scheduled())
    Hb = ctx.once("history_full_burn_scheduled_step", lambda: load_history(rb.path("history.csv")))
    tb, vb = maxima_values(Hb["t"], Hb["elongation"], b.es)
    ctx.results["pressure_oscillation"] = {"eps": 0.01, "omega_rad_s": main["omega_rad_s"], "peak_over_steady": main["peak_over_steady"],
                                           "t_peak": main["t_peak"]}
    ctx.results["pressure_oscillation_sweep"] = sweep
    ctx.results["pressure_oscillation_constant_mass"] = {"envelope_growth_per_s_over_static": float(slope[0]),
                                                         "t_strain_limit_0_2_percent": float(t_limit),
                                                         "peak_over_steady_at_0_3_s": float(vcm[-1] / b.es)}

    def render():
        plt = pyplot()
        fig, ax = plt.subplots(1, 2, figsize=(10, 3.8))
        for i, f in enumerate(PO_FACTORS):
            tv, vv, trv, vrv = curves[f]
            ax[0].plot(tv, vv / b.es, "-", color=f"C{i}", lw=0.9, label=f"Omega = {g(f)} w1")
            ax[0].plot(trv, vrv / b.es, ":", color=f"C{i}", lw=0.9)
        m = tb <= 0.3
        ax[0].plot(tb[m], vb[m] / b.es, "k-", lw=0.9, label="eps = 0")
        ax[0].set_xlabel("t (s)")
        ax[0].set_ylabel("elongation maxima / static elongation")
        ax[0].set_title("eps = 1 %, burning; dotted: modal reference")
        ax[0].legend(fontsize=7, ncol=2)
        ax[1].plot(tcm, vcm / b.es, "C2-", label="constant mass, Omega = w1")
        ax[1].plot(trcv, vrcv / b.es, "k:", label="modal reference")
        tv, vv, _, _ = curves[1.0]
        ax[1].plot(tv, vv / b.es, "C2--", lw=0.8, label="burning, Omega = w1")
        ax[1].set_xlabel("t (s)")
        ax[1].set_ylabel("elongation maxima / static elongation")
        ax[1].legend(fontsize=7)
        fig_md = save(fig, "sec7_pressure_oscillation.png")
        runs = [ctx.get(c) for _, c in cases] + [r]
        cmres = ctx.results["pressure_oscillation_constant_mass"]
        return f"""## 7. Chamber-pressure oscillation (end of Sec. 6.2)

**Paper.** "For a pressure oscillation frequency close to that of the axial vibration of the case, a
rapid increase in amplitude was experienced which soon exceeded the limitation of small deflection
theory. Unfortunately, the results were complicated by the appearance of numerical instability
such that accurate generalizations proved impossible." No amplitude or frequency is given.

**vmbeam.** p = p0 (1 + eps sin(Omega t)), eps = 1 %, on the paper deck to 0.3 s
(`validation/decks/pressure_oscillation.toml`), Omega from 0.98 to 1.03 times w1 = pi c / L, and
once with the mass held constant (`grain.burn_rate = 0`). The reference (dotted) is a modal
solution in numpy: the first axial mode integrated by RK4 with the oscillating force, the higher odd
modes from their closed forms (`docs/validation.md` Sec. 5). Peak: the largest elongation maximum
over the static elongation e_s = {g(b.es, 6)} in at p0; the first axial frequency of the burning
body passes Omega at t = (1 - (w1/Omega)^2)/beta.

{commands(runs)}

{table(["Omega / w1", "Omega (rad/s)", "w1(t) = Omega at t (s)", "peak / e_s", "t_peak (s)", "reference peak / e_s", "reference t_peak (s)", "peak strain e/L"], rows)}

Constant mass, Omega = w1: the maxima grow linearly by {g(cmres['envelope_growth_per_s_over_static'], 4)} e_s per second
({g(cmres['peak_over_steady_at_0_3_s'], 3)} e_s at 0.3 s).

{fig_md}

**Verdict.** At Omega = w1 the elongation envelope grows from 2 e_s to {g(main['peak_over_steady'], 3)} e_s at
t = {g(main['t_peak'], 3)} s and then stops growing: the mass loss raises the axial frequency
(w1 (1 - beta t)^(-1/2)) away from the fixed Omega, the forced response falls out of phase and the
envelope beats about a level of about 2.5 e_s. Frequencies above w1 are met by the rising axial
frequency later (1.01 w1 at t = {g(sweep[3]['t_resonance_crossing'], 2)} s, 1.03 w1 at {g(sweep[5]['t_resonance_crossing'], 2)} s); the peak then depends on the
phase between the forced response and the free oscillation of the step load when the resonance is
passed: at 1.01 w1 they add ({g(sweep[3]['peak_over_steady'], 3)} e_s, the largest), at 1.02 and 1.03 w1 they partly cancel
({g(sweep[4]['peak_over_steady'], 3)} and {g(sweep[5]['peak_over_steady'], 3)} e_s). Frequencies below w1 are never met and give the smallest peaks. The modal
reference reproduces peak and timing (peak within {g(max(abs(s['peak_over_steady'] / s['reference_peak_over_steady'] - 1) for s in sweep) * 100, 2)} %). With 1 % pressure
oscillation the peak strain stays below {g(max(s['peak_over_steady'] for s in sweep) * b.es / b.L, 2)}, well inside small-deflection and
linear-elastic theory; the mass loss itself limits the resonance. Without the mass loss the growth
is unbounded and linear in time, and a peak strain of 0.2 % (the proportional limit of a steel case,
an added assumption) would be reached after about {g(cmres['t_strain_limit_0_2_percent'], 2)} s
({g(cmres['t_strain_limit_0_2_percent'] * b.w1 / (2 * math.pi), 3)} cycles). The paper's "soon exceeded" fits a constant-mass resonance or
a larger eps, not a 1 % oscillation on the burning body; vmbeam's implicit scheme shows no numerical
instability in any of these runs.
"""
    ctx.sections.append(("7", render))


# ----------------------------------------------------------------------------------------------
# 8. A full burn
# ----------------------------------------------------------------------------------------------

def burn_measures(ctx, b, r, key):
    H = ctx.once(f"history_{r.case.name}", lambda: load_history(r.path("history.csv")))
    t, e = H["t"], H["elongation"]
    tv, vv = maxima_values(t, e, b.es)
    mt = tracker_maxima(t, e, b.es)
    k = np.arange(1, len(mt) + 1)
    phase = 100.0 * (mt - b.maxima_exact(k)) / b.period_exact(k)
    y = (vv - b.es) / b.es
    s = 1.0 - b.beta * tv
    m = tv >= 0.2
    expo = float(np.polyfit(np.log(s[m]), np.log(y[m]), 1)[0])
    tmid = 0.5 * (mt[-1] + mt[-2])
    w_meas = 2.0 * math.pi / (mt[-1] - mt[-2])
    sel = list(range(0, len(tv), 100)) + [len(tv) - 1]
    return {"t": tv, "v": vv, "y": y, "phase": phase, "mt": mt, "expo": expo, "tmid": tmid, "w_meas": w_meas,
            "maxima": [[float(tv[i]), float(vv[i])] for i in sel], "cycles": len(mt)}


def sec8(ctx):
    b = ctx.body
    rp, rs = ctx.get(case_full_burn_paper()), ctx.get(case_full_burn_scheduled())
    ctx.submit(*[case_modes(f"modes_paper_t_{x:.2f}", time_=x, count=1) for x in BURN_TIMES])
    me = ctx.get(case_modes("modes_paper_t_2.00", time_=2.0, count=1))
    w_end = me.json["axial_rad_s"][0]
    out = {}
    for key, r in (("full_burn", rp), ("full_burn_scheduled_step", rs)):
        M = burn_measures(ctx, b, r, key)
        w_frozen = w_end * math.sqrt((1.0 - b.beta * 2.0) / (1.0 - b.beta * M["tmid"]))
        out[key] = M
        ctx.results[key] = {"t_end": 2.0, "first_axial_frequency_end_rad_s": M["w_meas"], "at_time": M["tmid"],
                            "frozen_first_axial_frequency_rad_s": w_frozen, "exact_first_axial_frequency_rad_s": b.omega1(M["tmid"]),
                            "elongation_maxima": M["maxima"], "envelope_exponent": M["expo"], "cycles": M["cycles"],
                            "last_maximum_over_law": float(M["y"][-1] / (M["y"][0] * (1 - b.beta * M["t"][-1]) ** 0.25))}
    ctx.results["full_burn"]["frozen_first_axial_frequency_t_end_rad_s"] = w_end

    def render():
        plt = pyplot()
        fig, ax = plt.subplots(1, 3, figsize=(12, 3.6))
        for key, lab, col in (("full_burn", "meshes/paper.toml (fixed dt)", "C1"), ("full_burn_scheduled_step", "full_burn.toml (dt follows c(t))", "C0")):
            M = out[key]
            ax[0].plot(M["t"], M["y"], ".", color=col, ms=1.5, label=lab)
            ax[1].plot(M["mt"], M["phase"], "-", color=col, lw=0.8, label=lab)
            mt = M["mt"]
            ax[2].plot(0.5 * (mt[1:] + mt[:-1])[::20], (2 * math.pi / np.diff(mt))[::20], ".", color=col, ms=2, label=lab)
        tt = np.linspace(0, 2.0, 300)
        ax[0].plot(tt, (1 - b.beta * tt) ** 0.25, "k-", label="(1 - beta t)^(1/4) (exact, infinite terms)")
        ax[0].set_xlabel("t (s)")
        ax[0].set_ylabel("(e_max - e_s) / e_s")
        ax[0].legend(fontsize=7)
        ax[1].set_xlabel("t (s)")
        ax[1].set_ylabel("maximum time - exact (% of period)")
        ax[1].legend(fontsize=7)
        ax[2].plot(tt, [b.omega1(x) for x in tt], "k-", label="frozen, pi c(t) / L")
        ax[2].plot(BURN_TIMES, [ctx.get(case_modes(f"modes_paper_t_{x:.2f}", time_=x, count=1)).json["axial_rad_s"][0] for x in BURN_TIMES], "ks", ms=4, label="modes --time")
        ax[2].set_xlabel("t (s)")
        ax[2].set_ylabel("first axial frequency (rad/s)")
        ax[2].legend(fontsize=7)
        fig_md = save(fig, "sec8_full_burn.png")
        rows = []
        for key, lab in (("full_burn", "`meshes/paper.toml`, fixed dt = 4.9344e-6 s"), ("full_burn_scheduled_step", "`validation/decks/full_burn.toml`, dt = h/(c(t) sqrt 2)")):
            M, R = out[key], ctx.results[key]
            rows.append([lab, M["cycles"], g(M["y"][0], 4), g(M["y"][-1], 4), g(R["last_maximum_over_law"], 4), g(M["expo"], 3),
                         g(M["phase"][-1], 3), g(R["first_axial_frequency_end_rad_s"], 6), g(R["frozen_first_axial_frequency_rad_s"], 6),
                         g(R["exact_first_axial_frequency_rad_s"], 6)])
        rows_m = [[g(t, 4), g(v, 6), g(v / b.es, 5), g(1 + (1 - b.beta * t) ** 0.25, 5)] for t, v in out["full_burn_scheduled_step"]["maxima"][::4]]
        runs = [rp, rs] + [ctx.get(case_modes(f"modes_paper_t_{x:.2f}", time_=x, count=1)) for x in BURN_TIMES]
        fb, fs = ctx.results["full_burn"], ctx.results["full_burn_scheduled_step"]
        return f"""## 8. A full burn

**Paper.** Sec. 5.3 programs the series "from time = 0 to burnout"; Sec. 5.2 stresses that the
body "does not possess any natural frequencies in the ordinary sense, and the amplitudes are not
constant at a given period in different cycles". No values over the burn are printed.

**vmbeam.** The paper deck run to t = 2.0 s (73 % of the propellant burnt), once as it is (fixed
step) and once with the step following the burn (`validation/decks/full_burn.toml`). The envelope
law of the maxima (`docs/validation.md` Sec. 2): every odd mode has the amplitude factor
(1 - beta t)^(1/4) of (5.26) and the phase i D(t), so the elongation keeps its triangle shape and
scales as a whole: e_max(t) = e_s [1 + (1 - beta t)^(1/4)], at the times t_k of Sec. 1, with the
period T(t) = T0 (1 - beta t)^(1/2). Fitted exponent: ln((e_max - e_s)/e_s) against ln(1 - beta t)
for t >= 0.2 s. Frequencies at the end: 2 pi over the last period between maxima, against the frozen
`modes` at the same time (scaled from `modes --time 2.0` by (1 - beta t)^(-1/2)) and pi c(t)/L.

{commands(runs)}

{table(["run", "cycles", "(e_max - e_s)/e_s, cycle 1", "last cycle", "last / law", "exponent", "last maximum - exact (% period)", "w1 measured at the end (rad/s)", "w1 frozen, modes", "w1 = pi c(t)/L"], rows)}

Maxima of the scheduled run (every 400th cycle):

{table(["t (s)", "e_max (in)", "e_max / e_s", "1 + (1 - beta t)^(1/4)"], rows_m)}

{fig_md}

**Verdict.** With the step following the burn the maxima follow the derived law: fitted exponent
{g(fs['envelope_exponent'], 3)} (law 1/4), the last maximum at {g(fs['last_maximum_over_law'], 3)} of the law scaled by the first cycle's amplitude,
and the maxima times stay within {g(max(abs(out['full_burn_scheduled_step']['phase'])), 2)} % of a period of the closed form over
{fs['cycles']} cycles. With the paper deck's fixed step the Courant number rises from 0.71 to 1.35
as c(t) grows, the dispersion no longer cancels, the corners of the triangle wave round off and the
maxima fall below the law (exponent {g(fb['envelope_exponent'], 3)}, last maximum {g(fb['last_maximum_over_law'], 3)} of the law); the
maxima times drift to {g(out['full_burn']['phase'][-1], 2)} % of a period. For runs over a burn the step should follow
the wave speed (`solver.dt_schedule`). The first axial frequency measured at the end of the
scheduled run, {g(fs['first_axial_frequency_end_rad_s'], 6)} rad/s at t = {g(fs['at_time'], 5)} s, agrees with the frozen modes
({g(fs['frozen_first_axial_frequency_rad_s'], 6)} rad/s) to {g(100 * abs(fs['first_axial_frequency_end_rad_s'] / fs['frozen_first_axial_frequency_rad_s'] - 1), 2)} %
(the fixed-step run: {g(fb['first_axial_frequency_end_rad_s'], 6)} rad/s), and both with pi c(t)/L: the
frozen-time frequency is the instantaneous frequency of the burning body, 1/(1 - beta t)^(1/2) times
the initial one ({g(fb['frozen_first_axial_frequency_t_end_rad_s'], 6)} rad/s at 2.0 s).
"""
    ctx.sections.append(("8", render))


# ----------------------------------------------------------------------------------------------
# 9. Convergence and cost
# ----------------------------------------------------------------------------------------------

CONV_CYCLE = 10
MESH_N = [10, 20, 40, 80, 160]
STEP_DT = [4.0e-5, 2.0e-5, 1.0e-5, 5.0e-6]
STEP_N = 400


def conv_case(b, name, n, dt):
    t_end = float(b.t_of_phase(2 * CONV_CYCLE * math.pi)) + 2 * dt
    return Case(name, "run", PAPER_DECK, [f"mesh.elements={n}", f"solver.dt={dt:.6e}", f"solver.t_end={t_end:.7g}",
                                         "output.shape_times=[]"])


def sec9(ctx):
    b = ctx.body
    fams = {
        "mesh": [(n, b.L / n / b.c / 8.0, conv_case(b, f"convergence_mesh_{n}", n, b.L / n / b.c / 8.0)) for n in MESH_N],
        "rule": [(n, b.L / n / b.c / math.sqrt(2.0), conv_case(b, f"convergence_rule_{n}", n, b.L / n / b.c / math.sqrt(2.0))) for n in MESH_N],
        "step": [(STEP_N, dt, conv_case(b, f"convergence_step_{dt:.0e}".replace("-0", "-"), STEP_N, dt)) for dt in STEP_DT],
    }
    ctx.submit(*[c for f in fams.values() for _, _, c in f])
    data = {}
    for fam, items in fams.items():
        rows = []
        for n, dt, c in items:
            r = ctx.get(c)
            H = load_history(r.path("history.csv"))
            err = fundamental_phase_percent(b, H["t"], H["elongation"], CONV_CYCLE)
            pred = predicted_fundamental_phase_percent(b, n, dt, CONV_CYCLE)
            rows.append({"n": n, "dt": dt, "err": err, "pred": pred, "steps": r.json["steps"], "work": n * r.json["steps"], "run": r})
        data[fam] = rows

    def order(rows, x):
        return float(np.polyfit(np.log([x(r) for r in rows]), np.log([abs(r["err"]) for r in rows]), 1)[0])

    mesh_order = order(data["mesh"], lambda r: b.L / r["n"])
    step_order = order(data["step"], lambda r: r["dt"])
    rule_order = order(data["rule"][1:], lambda r: b.L / r["n"])
    wm = np.log([r["work"] for r in data["mesh"]])
    em = np.log([abs(r["err"]) for r in data["mesh"]])
    gain = [float(np.exp(np.interp(math.log(r["work"]), wm, em)) / abs(r["err"])) for r in data["rule"] if wm[0] <= math.log(r["work"]) <= wm[-1]]
    ctx.results["convergence"] = {"mesh_order": mesh_order, "step_order": step_order, "rule_order_20_to_160": rule_order,
                                  "cycle": CONV_CYCLE,
                                  "errors_percent_period": {fam: [[r["n"], r["dt"], r["err"], r["pred"]] for r in rows] for fam, rows in data.items()}}
    ctx.cache["convergence_data"] = data

    def render():
        plt = pyplot()
        fig, ax = plt.subplots(1, 3, figsize=(12, 3.6))
        for fam, lab, col in (("mesh", "dt = h/(8c)", "C0"), ("rule", "dt = h/(c sqrt 2) (deck rule)", "C1")):
            rows = data[fam]
            h = [b.L / r["n"] for r in rows]
            ax[0].loglog(h, [abs(r["err"]) for r in rows], "o", color=col, label=f"measured, {lab}")
            ax[0].loglog(h, [abs(r["pred"]) for r in rows], "--", color=col, label="dispersion relations")
        ax[0].set_xlabel("element length h (in)")
        ax[0].set_ylabel(f"|fundamental phase error|, cycle {CONV_CYCLE} (% period)")
        ax[0].legend(fontsize=7)
        rows = data["step"]
        ax[1].loglog([r["dt"] for r in rows], [abs(r["err"]) for r in rows], "o", color="C2", label=f"measured, {STEP_N} elements")
        ax[1].loglog([r["dt"] for r in rows], [abs(r["pred"]) for r in rows], "--", color="C2", label="dispersion relations")
        ax[1].set_xlabel("dt (s)")
        ax[1].legend(fontsize=7)
        for fam, lab, col in (("mesh", "dt = h/(8c)", "C0"), ("rule", "deck rule", "C1"), ("step", f"{STEP_N} elements", "C2")):
            rows = data[fam]
            ax[2].loglog([r["work"] for r in rows], [abs(r["err"]) for r in rows], "o-", color=col, label=lab)
        ax[2].set_xlabel("element-steps (elements x steps)")
        ax[2].set_ylabel("|phase error| (% period)")
        ax[2].legend(fontsize=7)
        fig_md = save(fig, "sec9_convergence.png")
        tab = []
        for fam, lab in (("mesh", "mesh, dt = h/(8c)"), ("rule", "mesh, dt = h/(c sqrt 2)"), ("step", f"step, {STEP_N} elements")):
            for r in data[fam]:
                tab.append([lab, r["n"], g(r["dt"], 4), r["steps"], g(r["err"], 4), g(r["pred"], 4), g(r["work"], 4)])
        runs = [r["run"] for rows in data.values() for r in rows]
        return f"""## 9. Convergence and cost

**Exact reference.** The phase of the first axial mode of the exact solution, lambda (1 - sqrt(1 - beta t))
with Hankel's first corrections (Sec. 1); measured from each run as the phase of the fundamental of
the elongation over the {CONV_CYCLE}th cycle (least squares, `fundamental_phase_percent`). The maxima
times of Sec. 3 are not used here: at coarse meshes the dispersed harmonics move them by more than
the fundamental's error, non-monotonically. Each measured error is set beside the prediction of the
discrete dispersion relations of the consistent-mass bar and the trapezoidal rule, integrated over
the burn (`docs/validation.md` Sec. 6): a test of the whole transient, not only of its order.

{commands(runs)}

{table(["family", "elements", "dt (s)", "steps", "measured (% period)", "predicted (% period)", "element-steps"], tab)}

{fig_md}

**Verdict.** Observed orders: {g(mesh_order, 3)} in h (dt = h/(8c), time error 1/32 of the mesh error) and
{g(step_order, 3)} in dt ({STEP_N} elements, mesh error below 1e-4 %), both the expected 2, and every
measured error within a few per cent of the dispersion relations (down to 1e-5 of a period). The
deck's rule dt = h/(c sqrt 2) cancels the two second-order errors at t = 0; what remains comes from
the Courant number drifting with c(t) during the run (order {g(rule_order, 3)} from 20 to 160 elements), with an
error {g(min(gain), 2)} to {g(max(gain), 2)} times smaller than the dt = h/(8c) family at equal work. Cost: the work is
elements x steps; the measured CPU time per element-step is in the timing table at the end, so the
accuracy per second of any run follows from its row here.
"""
    ctx.sections.append(("9", render))


# ----------------------------------------------------------------------------------------------
# 10. Departures from the paper
# ----------------------------------------------------------------------------------------------

def sec10(ctx):
    b = ctx.body

    def render():
        plt = pyplot()
        fig, ax = plt.subplots(1, 1, figsize=(6, 3.4))
        x = np.linspace(-b.L / 2, b.L / 2, 201)
        xi = x + b.L / 2
        ax.plot(x, (b.Fa + b.T * xi / b.L) / 1e3, "C0-", label="self-consistent: EA u'(-L/2) = +F_a, relief T/L")
        ax.plot(x, (-b.Fa + (b.Ff + b.Fa) * xi / b.L) / 1e3, "C3--", label="(6.8) as printed: -F_a, needs (F_f + F_a)/L")
        ax.axhline(0, color="0.5", lw=0.6)
        ax.set_xlabel("x (in)")
        ax.set_ylabel("quasi-static axial force P_s (kip)")
        ax.legend(fontsize=7)
        fig_md = save(fig, "sec10_sign_of_6_8.png")
        R = ctx.results
        rows = [
            ["(6.8) sign of the nozzle-end strain", "EA u'(-L/2) = -0.236 p A_F (1 - A_T/A_F)", "+F_a: a free body accelerated by T = F_f - F_a (6.20) is in tension at both ends; with the printed sign the end forces would sum to F_f + F_a, which (6.20) and the relief T/L do not balance (figure)", "README Physics notes, docs/fluid.md Sec. 4, docs/series.md Sec. 1"],
            ["(3.39) end conditions", "EA u' = 0, pressure as delta functions (4.16)", "natural conditions EA u' = F_f, F_a (as (6.7) does); equivalent", "docs/series.md Sec. 1"],
            ["(4.12) pressure ratio", "the square on M-dot lost", "re-derived from (4.3)-(4.9)", "docs/fluid.md Sec. 3"],
            ["(5.19), (5.24), (5.35)-(5.41), (5.45)", "lost \"= 0\", misplaced braces, lost eta'', wrong B_1, B_5 coefficients, (5.35) and (5.41) missing, lost dot", "re-derived; the code uses the recurrence in matrix form", "docs/series.md Secs. 4, 6, 7"],
            ["(5.47) binomial expansion", "sqrt(1 - beta t) = 1 - beta t/2 + (beta t)^2/8 - ...", "1 - beta t/2 - (beta t)^2/8 - ...: the printed sign of the second term reverses the mass-loss phase correction w beta t^2/4 (found here; vmbeam uses the exact phase 2 w t / (1 + sqrt(1 - beta t)))", "this report, Sec. 3; docs/validation.md Sec. 1"],
            ["McLachlan's Y_n (before 5.26)", "\"zeta sin alpha - xi cos alpha\"", "P sin alpha + Q cos alpha (A-S 9.2.6)", "docs/series.md Sec. 4"],
            ["(5.34) parity, uncoupling of (5.35)", "uncoupled with one axial term", "the physical P_s couples modes 1 and 2 (thrust gradient); the code solves the coupled system", "docs/series.md Secs. 5, 6"],
            ["Sec. 6.2, the 5.8 % period decrease", "pressure stiffening", f"reproduced with the paper's wall tension at I = {g(R['I_for_5_8_percent'], 4)} in^4; with the effective tension P - p A_F of a pressurised tube (Paidoussis 1998) the body softens by {g(-R['lateral_period_decrease_percent']['I_10_48_effective_tension'], 2)} %. The default is the paper's model; `model.pressure_tension = \"effective\"` is the physical one", "README Physics notes, docs/fluid.md Sec. 5; Sec. 5 here"],
            ["Sec. 6.2, the 0.275 %", "attributed to error accumulation of the finite differences", f"the paper's scheme, reproduced, accumulates {g(R['phase_error_cycle40_percent']['paper_scheme_9_increments'], 2)} % of a period; 0.275 % of the elapsed time is two increments (Sec. 3)", "Sec. 3"],
            ["Sec. 6.2, lateral non-excitation", "no lateral motion at ratios 1, 2, 3, 4, 0.5", "confirmed from zero initial conditions; with an imperfection, parametric growth inside the principal region of the prestressed body (Sec. 6), which the paper's ratios (tuned on unstressed periods) miss", "Sec. 6"],
            ["axis-fixed end loads", "(implicit)", "the end forces do not turn with the deflected ends; the lateral rigid rotation then has a geometric stiffness (pseudo-mode, 66 rad/s; omega^2 < 0 with the effective tension)", "README Physics notes"],
            ["jet damping, Coriolis", "in (3.4), (6.9)", "not applied by `run` (skew terms); zero in vertical flight from rest", "README Physics notes"],
        ]
        rows2 = [
            ["gas: gamma = 1.4, R = 247,176 in^2/(s^2 R), T = 5,400 R", "matches k_N = 0.236 and the 9 psi of (4.13)", "docs/fluid.md Sec. 3"],
            ["paper's scheme: tau = h/c(t) at the current mass, uniform recurrence (6.4)", "the paper: \"the time mesh size varies slightly\"", "Sec. 3"],
            ["vmbeam central difference at `solver.safety = 0.9999`, `body.I = 0.01`", "Courant 1 is marginally unstable with a shrinking mass; the lateral limit moved out of the way (y = 0)", "Sec. 3"],
            ["the paper's 0.275 % read as a fraction of the elapsed time", "the paper does not say; two increments", "Sec. 3"],
            ["step following the burn for runs over the burn", "keeps the dispersion-cancelling Courant number 1/sqrt(2)", "Sec. 8"],
            ["I = 10.48 in^4 for the lateral example", "the paper's I is not given; this I gives its 5.8 %", "Sec. 5"],
            ["imperfection 1e-6 L in the first bending mode", "the issue's specification", "Sec. 6"],
            ["0.2 % strain as the end of linear theory", "a steel case's proportional limit", "Sec. 7"],
        ]
        return f"""## 10. Departures from the paper

Each place where vmbeam, or this report, does not follow the printed paper:

{table(["item", "paper", "vmbeam / this report and why", "where"], rows)}

Assumptions added where the paper is silent:

{table(["assumption", "why", "where"], rows2)}

{fig_md}
"""
    ctx.sections.append(("10", render))


# ----------------------------------------------------------------------------------------------
# The drift check: tolerances per number of the fast subset
# ----------------------------------------------------------------------------------------------

# (pattern of the flattened key, kind, tolerance, why). results.json keeps 7 significant digits,
# so no relative tolerance is below 1e-6.
TOLERANCES = [
    ("wave_speed", "rel", 1e-6, "closed form of the deck"),
    ("tau_nine_increments", "rel", 1e-6, "closed form"),
    ("increments_per_cycle", "rel", 1e-6, "closed form"),
    ("increments_per_cycle_fe_100_elements", "rel", 1e-6, "FE eigenvalue, 100 elements"),
    ("time_40_cycles_*", "rel", 1e-6, "closed forms"),
    ("thrust", "rel", 1e-6, "closed form"),
    ("rigid_acceleration_ft_s2", "rel", 1e-6, "closed form"),
    ("static_elongation", "rel", 1e-6, "quadrature of P_s/EA"),
    ("tension_*", "rel", 1e-6, "closed forms"),
    ("pressure_change_*", "rel", 1e-6, "closed forms"),
    ("pressure_drop_flow_psi", "rel", 1e-6, "(4.12)"),
    ("series_convergence.rate_*", "abs", 1e-3, "slope of a log-log fit"),
    ("series_convergence.max_error_*", "rel", 1e-4, "series against series"),
    ("series_convergence.paper_form_1000_terms_vs_vmbeam", "rel", 1e-4, "series against series"),
    ("elongation_max_times_cycle1", "abs", 1e-8, "1e-5 of a period; the FE run of meshes/paper.toml"),
    ("elongation_max_times_cycle40", "abs", 1e-8, "1e-5 of a period"),
    ("elongation_max_times_exact.*", "abs", 1e-9, "closed form"),
    ("phase_error_cycle1_percent.*", "abs", 1e-3, "per cent of a period"),
    ("phase_error_cycle40_percent.*", "abs", 1e-3, "per cent of a period"),
    ("phase_error_cycle40_percent_vs_20_term_series.*", "abs", 1e-3, "per cent of a period (compare)"),
    ("phase_error_cycle40_percent_of_elapsed_time.*", "abs", 1e-4, "per cent of the elapsed time"),
    ("fundamental_phase_error_cycle40_percent.*", "abs", 1e-4, "per cent of a period"),
    ("fundamental_phase_error_cycle40_percent_predicted.*", "abs", 1e-5, "dispersion relations"),
    ("elongation_error_vs_20_term_series.*", "rel", 1e-3, "compare's error measures"),
    ("lateral_period_decrease_percent.*", "abs", 1e-4, "per cent; frozen modes"),
    ("I_for_5_8_percent", "rel", 1e-5, "two secant steps on modes"),
    ("I_for_5_8_percent_check", "abs", 1e-4, "per cent"),
    ("I_for_5_75_to_5_85_percent.*", "rel", 1e-5, "in^4"),
    ("lateral_first_bending_rad_s_I_10_48.*", "rel", 1e-6, "frozen modes"),
    ("rigid_rotation_pseudo_mode_rad_s.*", "rel", 1e-4, "frozen modes; the pseudo-mode is a near-rigid eigenvalue"),
    ("lateral_non_excitation.*.max_abs_y", "abs", 1e-12, "in; exactly 0 expected"),
    ("lateral_non_excitation.*.I", "rel", 1e-9, "deck values"),
]


def flatten(d, prefix=""):
    out = {}
    if isinstance(d, dict):
        for k, v in d.items():
            out.update(flatten(v, f"{prefix}{k}."))
    elif isinstance(d, list):
        for i, v in enumerate(d):
            out.update(flatten(v, f"{prefix}{i}."))
    else:
        out[prefix[:-1]] = d
    return out


def tolerance_for(key):
    import fnmatch
    for pat, kind, tol, why in TOLERANCES:
        if fnmatch.fnmatchcase(key, pat):
            return kind, tol
    return None


def drift_check(results):
    with open(RESULTS) as f:
        committed = flatten(json.load(f))
    now = flatten(rounded(results))
    failures, checked = [], 0
    for key, val in sorted(now.items()):
        t = tolerance_for(key)
        if t is None:
            continue
        kind, tol = t
        if key not in committed:
            failures.append(f"{key}: not in the committed results.json")
            continue
        ref = committed[key]
        checked += 1
        if isinstance(ref, (int, float)) and isinstance(val, (int, float)):
            d = abs(val - ref)
            lim = tol if kind == "abs" else tol * abs(ref)
            if not d <= lim:
                failures.append(f"{key}: {val!r} against the committed {ref!r} (difference {d:.3g}, {kind} tolerance {tol:g})")
        elif val != ref:
            failures.append(f"{key}: {val!r} against the committed {ref!r}")
    missing = [k for k in committed if tolerance_for(k) and k not in now]
    failures += [f"{k}: not produced by the fast subset" for k in missing]
    return checked, failures


# ----------------------------------------------------------------------------------------------
# REPORT.md
# ----------------------------------------------------------------------------------------------

def headline(ctx):
    R = ctx.results
    pe = R["phase_error_cycle40_percent"]
    lp = R["lateral_period_decrease_percent"]
    pt = R["parametric_tuned"]
    po = R["pressure_oscillation"]
    fs = R["full_burn_scheduled_step"]
    cv = R["convergence"]
    rows = [
        ["time increment, nine increments (Sec. 5.3)", "0.0000775 s", f"{g(R['tau_nine_increments'], 5)} s", "reproduced"],
        ["40 cycles (Sec. 6.2, 720 increments)", "-", f"{g(R['time_40_cycles_constant_mass'], 5)} s at constant mass, {g(R['time_40_cycles_with_mass_loss'], 5)} s with the mass loss", "720 increments are 40 cycles only at constant mass"],
        ["40th-cycle time difference (Sec. 6.2)", "0.275 %", f"paper's scheme {g(pe['paper_scheme_9_increments'], 2)} %, FE 9 elements {g(pe['fe_9_elements'], 3)} %, default deck {g(pe['fe_default'], 2)} % of a period", "not the scheme's error; two of its 720 increments (Sec. 3)"],
        ["initial lateral period decrease (Sec. 6.2)", "5.8 %", f"{g(lp['I_10_48'], 3)} % at I = 10.48 in^4 (I for 5.8 %: {g(R['I_for_5_8_percent'], 4)}); {g(lp['I_92_79'], 2)} % at the deck's 92.79; effective tension {g(lp['I_10_48_effective_tension'], 2)} %", "reproduced with the paper's model; the physical model softens"],
        ["lateral non-excitation (Sec. 6.2)", "none at ratios 0.5-4", "max abs y = 0 at all five ratios", "reproduced"],
        ["parametric 2:1 with a 1e-6 L imperfection", "-", f"grows at {g(pt['growth_rate_per_s'], 3)} 1/s at I = {g(pt['I'], 6)} (Floquet {g(pt['floquet_estimate_per_s'], 3)} 1/s); the nominal ratio-2 deck does not grow", "beyond the paper"],
        ["1 % pressure oscillation at w1 (Sec. 6.2)", "\"rapid increase\"", f"peak {g(po['peak_over_steady'], 3)} e_s at t = {g(po['t_peak'], 3)} s, then the mass loss detunes it", "bounded by the burn"],
        ["full burn to 2 s", "-", f"maxima envelope exponent {g(fs['envelope_exponent'], 3)} (law 1/4); w1 at the end {g(fs['first_axial_frequency_end_rad_s'], 5)} against frozen {g(fs['frozen_first_axial_frequency_rad_s'], 5)} rad/s", "law derived and confirmed"],
        ["convergence", "-", f"order {g(cv['mesh_order'], 3)} in h, {g(cv['step_order'], 3)} in dt, errors on the dispersion relations", "as designed"],
    ]
    return table(["item", "paper", "vmbeam", "verdict"], rows)


def timing_section(ctx, t_total):
    rn = ctx.runner
    rows = []
    cpu_sum = wall_sum = 0.0
    for name in sorted(rn.futures):
        r = rn.futures[name].result()
        cpu_sum += r.cpu
        wall_sum += r.wall
        rows.append([f"`{name}`", r.case.verb, f"{r.cpu:.2f}", f"{r.wall:.2f}"])
    py = sum(rn.python_times.values())
    py_rows = [[f"`{k}`", "python", f"{v:.2f}", "-"] for k, v in sorted(rn.python_times.items())]
    data = ctx.cache.get("convergence_data", {})
    rate_rows = []
    for fam in ("mesh", "rule", "step"):
        for r in data.get(fam, []):
            rr = r["run"]
            rate_rows.append([f"`{rr.case.name}`", f"{rr.cpu:.3f}", f"{1e9 * rr.cpu / r['work']:.0f}", f"{abs(r['err']):.3g}",
                              f"{abs(r['err']) * rr.cpu:.3g}"])
    try:
        rev = subprocess.run(["git", "describe", "--always", "--dirty"], cwd=ROOT, capture_output=True, text=True).stdout.strip()
    except OSError:
        rev = "unknown"
    return f"""## Timings (the only part of this report that changes between regenerations)

Code revision `{rev}`. Wall time of the whole report: {t_total:.1f} s with {rn.pool._max_workers} jobs;
the vmbeam runs took {cpu_sum:.1f} s of CPU (user + system) and {wall_sum:.1f} s of wall time summed
over {len(rows)} runs; the Python references {py:.1f} s of CPU. The machine's load is not controlled,
so wall times can exceed CPU times.

{table(["case", "verb", "CPU (s)", "wall (s)"], rows + py_rows)}

Cost and accuracy of the convergence runs (Sec. 9): CPU per element-step, and the error times the CPU
time (smaller is better); the accuracy reached per second of CPU is the error of a row at that row's
CPU time:

{table(["case", "CPU (s)", "ns per element-step", "phase error (% period)", "error x CPU (% period s)"], rate_rows)}
"""


def write_report(ctx, t_start):
    ctx.sections.sort(key=lambda kr: int(kr[0]))
    parts = {}
    for key, render in ctx.sections:
        parts[key] = render()
    drift_rows = [[f"`{p}`", kind, f"{tol:g}", why] for p, kind, tol, why in TOLERANCES]
    md = [
        "# Validation report: vmbeam against Meirovitch & Wesley",
        "",
        "Generated by `/usr/bin/python3 validation/report.py` from the repository root after the build",
        "(`cmake --build build`); it runs every case below with `build/apps/vmbeam`, two at a time, and",
        "writes this file, `validation/figures/*.png` and `validation/results.json`. Each section names",
        "its decks and the exact commands; every run writes into `out/validation/runs/<case>/`. The paper",
        "is `shared/paper/meirovitch-wesley.txt` (an OCR text; section, figure and equation numbers are",
        "the paper's). Units: lb, in, s. The derivations behind the closed forms and the independent",
        "references are in `docs/validation.md`.",
        "",
        "## Summary",
        "",
        headline(ctx),
        "",
    ]
    for key in [k for k, _ in ctx.sections]:
        md += [parts[key], ""]
    md += ["## Drift check", "",
           "`ctest --test-dir build -L validation` runs `validation/report.py --check`: it reruns the fast",
           "subset (Secs. 1, 2, 3, the frozen modes of Sec. 5 and the non-excitation runs of Sec. 6,",
           "about a minute of CPU) and fails if a number leaves its tolerance against the committed",
           "`validation/results.json`:", "",
           table(["key (pattern)", "kind", "tolerance", "why"], drift_rows), "",
           timing_section(ctx, time.monotonic() - t_start)]
    text = "\n".join(md).rstrip() + "\n"
    with open(REPORT, "w") as f:
        f.write(text)
    res = {k: v for k, v in ctx.results.items()}
    with open(RESULTS, "w") as f:
        json.dump(rounded(res), f, indent=1, sort_keys=True)
        f.write("\n")


# ----------------------------------------------------------------------------------------------
# main
# ----------------------------------------------------------------------------------------------

SECTIONS = {"1": sec1, "2": sec2, "3": sec3, "4": sec4, "5": sec5, "6": sec6, "7": sec7, "8": sec8, "9": sec9, "10": sec10}
FAST_SECTIONS = ("1", "2", "3", "5", "6")


def prefetch(ctx):
    """The longest runs first, so that the two workers stay busy to the end."""
    ctx.submit(case_full_burn_scheduled(), case_full_burn_paper())


def main(argv=None):
    global BODY
    ap = argparse.ArgumentParser(description="vmbeam's validation report against Meirovitch & Wesley")
    ap.add_argument("--check", action="store_true",
                    help="rerun the fast subset and compare it with validation/results.json (writes nothing)")
    ap.add_argument("--vmbeam", default=os.environ.get("VMBEAM", os.path.join(ROOT, "build", "apps", "vmbeam")),
                    help="the program (default build/apps/vmbeam)")
    ap.add_argument("--out", default=os.path.join(ROOT, "out", "validation", "runs"), help="folder for the case outputs")
    ap.add_argument("--jobs", type=int, default=2, help="cases run at a time (default 2)")
    ap.add_argument("--reuse", action="store_true",
                    help="reuse the outputs of an earlier run of the same command in --out (for editing the text)")
    a = ap.parse_args(argv)
    t_start = time.monotonic()
    BODY = Body(PAPER_DECK)
    runner = Runner(os.path.abspath(a.vmbeam), os.path.abspath(a.out), a.jobs, "out/validation/runs", a.reuse)
    ctx = Ctx(runner, BODY, a.check)
    try:
        if not a.check:
            prefetch(ctx)
        # Sections run side by side (each mostly waits for its runs; the runner's pool decides how
        # many vmbeam processes run at once); figures and text are made afterwards, in order.
        keys = [k for k in SECTIONS if not a.check or k in FAST_SECTIONS]
        with concurrent.futures.ThreadPoolExecutor(max_workers=len(keys)) as sp:
            for f in [sp.submit(SECTIONS[k], ctx) for k in keys]:
                f.result()
        if a.check:
            checked, failures = drift_check(ctx.results)
            for f in failures:
                print("DRIFT " + f)
            print(f"validation drift check: {checked} numbers checked, {len(failures)} outside their tolerance "
                  f"({time.monotonic() - t_start:.1f} s)")
            return 1 if failures else 0
        write_report(ctx, t_start)
        print(f"wrote {os.path.relpath(REPORT, ROOT)}, {os.path.relpath(RESULTS, ROOT)} and "
              f"{len(os.listdir(FIG_DIR))} figures in {time.monotonic() - t_start:.1f} s", file=sys.stderr)
        return 0
    finally:
        runner.pool.shutdown(wait=True, cancel_futures=True)


if __name__ == "__main__":
    sys.exit(main())
