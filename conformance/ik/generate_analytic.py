#!/usr/bin/env python3
"""Generate the fixtures of the analytic inverse kinematics (docs/SPEC.md §11;
conformance/ik/README.md, "Analytic IK").

    build/urdf-venv/bin/python conformance/ik/generate_analytic.py [--out fixtures/ik]

Writes OUT/Subproblems.json (kind "subproblem_solutions": the four Paden–Kahan
subproblems, one "function" per case) and OUT/IKinAnalytic.json (kind "ik_all_solutions").

Oracles (nothing of the implementations under test is used):

* Subproblems: the scalar equation of each subproblem is solved in mpmath at 50 digits
  directly — all roots on [−π, π] by sign changes on a 720-point grid refined by
  mpmath.findroot (anderson on the bracket), double roots and least-squares answers by
  minimising the residual (findroot on its derivative from the best grid point) —, never
  through the SPEC's closed forms (SP2: θ₂ from the scalar equation ω₁ᵀR(ω₂,θ₂)u = ω₁ᵀv, θ₁
  by minimising ‖R(ω₁,θ₁)c − v‖; its least-squares answer is the SPEC's definition, the
  point of the two planes' line nearest the origin, found as a minimum-norm solution).
* IKinAnalytic: candidates from ik_geo 1.0.3 (Elias & Wen 2024; the solvers
  spherical_two_parallel, spherical_two_intersecting, three_parallel_two_intersecting) and
  from the reference's IKinSpace started at SEEDS seeds of a fixed-seed Generator; every
  candidate polished by Newton's method in mpmath (40 digits) on FK(θ) = T and kept only if
  the residual falls below 1e-25; deduplicated modulo 2π. A reachable case is kept only if
  every multi-seed solution is one of the ik_geo set (completeness cross-check) and the
  ik_geo set holds the generating θ*; its comment records both counts. Continuum branches
  (θ₅ = 0 on a UR, a wrist singularity, a shoulder singularity) are polished with the SPEC's
  free joint held at its SPEC value (the reference's value, else 0) and the other five
  joints solved (Gauss–Newton, 40 digits). Wrapping and sorting follow §11.3 step 3 and the
  query rules.

Deterministic and CPU-independent: the process re-executes itself with the fixture
generator's fixed arithmetic (conformance/gen/kernels.py), fixed seeds, every written number is an mpmath value
rounded to double (float64 numpy and ik_geo only find candidates), inputs built from
correctly rounded mpmath values.
"""

import argparse
import hashlib
import importlib.metadata
import json
import math
import sys
import time
import zlib
from pathlib import Path

import mpmath as mp
import numpy as np

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "conformance" / "urdf"))

PI = math.pi
SEEDS = 8
WIDE = 4 * math.pi

# ---------------------------------------------------------------------------------------
# mpmath helpers (plain lists of mpf: 3-vectors and 3×3 row-major lists)


def mpv(x):
    return [mp.mpf(float(t)) for t in x]


def dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def add(a, b):
    return [a[0] + b[0], a[1] + b[1], a[2] + b[2]]


def sub(a, b):
    return [a[0] - b[0], a[1] - b[1], a[2] - b[2]]


def scal(k, a):
    return [k * a[0], k * a[1], k * a[2]]


def norm(a):
    return mp.sqrt(dot(a, a))


def unit(a):
    n = norm(a)
    return [t / n for t in a]


def rot_vec(w, th, x):
    """R(ŵ, θ)x (Rodrigues), w unit."""
    c, s = mp.cos(th), mp.sin(th)
    wx = cross(w, x)
    wd = dot(w, x)
    return [x[i] * c + wx[i] * s + w[i] * wd * (1 - c) for i in range(3)]


def rot_pt(w, q, th, p):
    return add(q, rot_vec(w, th, sub(p, q)))


def wrap(th):
    """into (−π, π]"""
    t = mp.fmod(th, 2 * mp.pi)
    if t > mp.pi:
        t -= 2 * mp.pi
    elif t <= -mp.pi:
        t += 2 * mp.pi
    return t


def fl(x):
    return float(x)


# ---------------------------------------------------------------------------------------
# Subproblem oracles


def scale(*pts):
    return max([mp.mpf(1)] + [abs(t) if not isinstance(t, list) else norm(t) for t in pts])


def roots_on_circle(f, n=720):
    """All simple roots of a 2π-periodic f on (−π, π], by sign changes and findroot."""
    xs = [-mp.pi + 2 * mp.pi * k / n for k in range(n + 1)]
    fs = [f(x) for x in xs]
    out = []
    for k in range(n):
        a, b, fa, fb = xs[k], xs[k + 1], fs[k], fs[k + 1]
        if fa == 0:
            out.append(a)
        elif fa * fb < 0:
            r = mp.findroot(f, (a, b), solver="anderson")
            out.append(r)
    res = []
    for r in out:
        r = wrap(r)
        if all(abs(wrap(r - t)) > mp.mpf("1e-30") for t in res):
            res.append(r)
    return res, xs, fs


def extremum(f, df, sign, xs, fs):
    """θ maximising sign·f (grid start, findroot on the derivative)."""
    k = max(range(len(xs)), key=lambda i: sign * fs[i])
    return wrap(mp.findroot(df, xs[k]))


def sp1_oracle(w, q, p, t):
    w = unit(w)
    s = scale(sub(p, q), sub(t, q))
    u, v = sub(p, q), sub(t, q)
    uperp = sub(u, scal(dot(w, u), w))
    vperp = sub(v, scal(dot(w, v), w))
    if norm(uperp) <= mp.mpf("1e-9") * s or norm(vperp) <= mp.mpf("1e-9") * s:
        res = norm(sub(rot_pt(w, q, 0, p), t))
        return [mp.mpf(0)], res <= mp.mpf("1e-9") * s, True, res

    def g(th):  # ‖Rot p − t‖²
        d = sub(rot_pt(w, q, th, p), t)
        return dot(d, d)

    def dg(th):
        x = rot_pt(w, q, th, p)
        return 2 * dot(sub(x, t), cross(w, sub(x, q)))
    xs = [-mp.pi + 2 * mp.pi * k / 64 for k in range(64)]
    fs = [g(x) for x in xs]
    th = extremum(g, dg, -1, xs, fs)
    res = mp.sqrt(g(th))
    return [th], res <= mp.mpf("1e-9") * s, False, res


def scalar_sp(f, df, d_lo_hi_tol):
    """Roots of f (2π-periodic); none: the extremum nearest zero (least squares)."""
    roots, xs, fs = roots_on_circle(f)
    tol = d_lo_hi_tol
    if roots:
        return roots, True
    # least squares (or a double root): minimise |f|
    if min(fs) > 0:
        th = extremum(f, df, -1, xs, fs)
    else:
        th = extremum(f, df, +1, xs, fs)
    return [th], abs(f(th)) <= tol


def sp4_oracle(w, q, h, p, d):
    w, h = unit(w), unit(h)
    s = scale(sub(p, q), d)

    def f(th):
        return dot(h, rot_pt(w, q, th, p)) - d

    def df(th):
        return dot(h, cross(w, sub(rot_pt(w, q, th, p), q)))
    amp = norm(sub(sub(p, q), scal(dot(w, sub(p, q)), w))) * norm(sub(h, scal(dot(w, h), w)))
    if amp <= mp.mpf("1e-9") * s:
        return [mp.mpf(0)], abs(f(0)) <= mp.mpf("1e-9") * s, True, amp
    th, exact = scalar_sp(f, df, mp.mpf("1e-9") * s)
    return th, exact, False, amp


def sp3_oracle(w, q, p, t, delta):
    w = unit(w)
    s = scale(sub(p, q), sub(t, q), delta)

    def dist(th):
        return norm(sub(rot_pt(w, q, th, p), t))

    def f(th):
        return dist(th) ** 2 - delta ** 2

    def df(th):
        x = rot_pt(w, q, th, p)
        return 2 * dot(sub(x, t), cross(w, sub(x, q)))
    u, v = sub(p, q), sub(t, q)
    amp = norm(sub(u, scal(dot(w, u), w))) * norm(sub(v, scal(dot(w, v), w))) / max(norm(v), mp.mpf(10) ** -40)
    if norm(v) <= mp.mpf("1e-9") * s or amp <= mp.mpf("1e-9") * s:
        return [mp.mpf(0)], abs(dist(0) - delta) <= mp.mpf("1e-9") * s, True, amp
    roots, xs, fs = roots_on_circle(f)
    if roots:
        return roots, True, False, amp
    th = extremum(f, df, -1 if min(fs) > 0 else 1, xs, fs)
    return [th], abs(dist(th) - delta) <= mp.mpf("1e-9") * s, False, amp


def sp2_oracle(w1, w2, q, p, t):
    w1, w2 = unit(w1), unit(w2)
    u, v = sub(p, q), sub(t, q)
    s = scale(u, v)
    tol = mp.mpf("1e-9") * s

    def finish(th2, c):
        th1, _, cont1, _ = sp1_oracle(w1, [0, 0, 0], c, v)
        th1 = th1[0]
        x = rot_vec(w1, th1, rot_vec(w2, th2, u))
        return (th1, th2), norm(sub(x, v)), cont1
    uperp = sub(u, scal(dot(w2, u), w2))
    if norm(uperp) <= tol:  # u on axis 2: θ₂ free (0), c = u
        pair, res, _ = finish(mp.mpf(0), u)
        return [pair], res <= tol, True

    def f(th2):
        return dot(w1, rot_vec(w2, th2, u)) - dot(w1, v)

    def df(th2):
        return dot(w1, cross(w2, rot_vec(w2, th2, u)))
    roots, xs, fs = roots_on_circle(f)
    pairs, exact, cont = [], True, False
    if roots:
        for r in roots:
            pair, res, c1 = finish(r, rot_vec(w2, r, u))
            pairs.append(pair)
            exact = exact and res <= tol
            cont = cont or c1
        return pairs, exact, cont
    # least squares: c0 = the point of the line {ω₁ᵀx = ω₁ᵀv, ω₂ᵀx = ω₂ᵀu} nearest the
    # origin (minimum-norm solution of the 2×3 system), then θ₂ = argmin ‖R₂u − c0‖,
    # θ₁ = argmin ‖R₁c0 − v‖
    A = mp.matrix([w1, w2])
    b = mp.matrix([dot(w1, v), dot(w2, u)])
    c0 = A.T * mp.lu_solve(A * A.T, b)
    c0 = [c0[0], c0[1], c0[2]]
    th2, _, c2, _ = sp1_oracle(w2, [0, 0, 0], u, c0)
    th1, _, c1, _ = sp1_oracle(w1, [0, 0, 0], c0, v)
    x = rot_vec(w1, th1[0], rot_vec(w2, th2[0], u))
    return [(th1[0], th2[0])], norm(sub(x, v)) <= tol, c1 or c2


# ---------------------------------------------------------------------------------------
# Subproblem cases


def unit_np(rng):
    x = rng.normal(size=3)
    return x / np.linalg.norm(x)


def r6(x):
    """inputs: doubles rounded to a few digits are fine (they are inputs)"""
    return [float(t) for t in x]


def sub_cases():
    rng = np.random.default_rng(zlib.crc32(b"analytic:subproblems"))
    cases = []

    def near_edge(angles):
        return any(abs(abs(float(a)) - PI) < 1e-7 for a in angles)

    def add_case(fn, inp, flags, comment):
        m = {k: (mpv(v) if isinstance(v, list) else mp.mpf(float(v))) for k, v in inp.items()}
        if fn == "Subproblem1":
            th, exact, cont, res = sp1_oracle(m["omega"], m["q"], m["p"], m["target"])
            exp = {"angles": [fl(wrap(t)) for t in th], "exact": bool(exact), "continuum": bool(cont)}
            angles = exp["angles"]
            if not cont and not exact and res < 1e-4:
                return False
        elif fn == "Subproblem4":
            th, exact, cont, amp = sp4_oracle(m["omega"], m["q"], m["h"], m["p"], m["d"])
            exp = {"angles": [fl(wrap(t)) for t in th], "exact": bool(exact), "continuum": bool(cont)}
            angles = exp["angles"]
        elif fn == "Subproblem3":
            th, exact, cont, amp = sp3_oracle(m["omega"], m["q"], m["p"], m["target"], m["delta"])
            exp = {"angles": [fl(wrap(t)) for t in th], "exact": bool(exact), "continuum": bool(cont)}
            angles = exp["angles"]
        else:
            pairs, exact, cont = sp2_oracle(m["omega1"], m["omega2"], m["q"], m["p"], m["target"])
            exp = {"pairs": [[fl(wrap(a)), fl(wrap(b))] for a, b in pairs], "exact": bool(exact),
                   "continuum": bool(cont)}
            angles = [a for pr in exp["pairs"] for a in pr]
        if "edge" not in flags and near_edge(angles):
            return False
        # two roots closer than 1e-6: knife edge of the double-root rule
        close = angles if fn != "Subproblem2" else [pr[1] for pr in exp["pairs"]]
        if "edge" not in flags and len(close) == 2 and \
                abs(math.remainder(close[0] - close[1], 2 * PI)) < 1e-5:
            return False
        cases.append({"function": fn, "comment": comment, "flags": flags, "input": inp,
                      "expected": exp})
        return True

    def err(fn, inp, cat, comment, flags=("error",)):
        cases.append({"function": fn, "comment": comment, "flags": list(flags), "input": inp,
                      "expected_error": cat})

    def rpoint(k=1.0):
        return rng.uniform(-k, k, 3)

    # --- Subproblem 1
    n = 0
    while n < 24:
        w, q, p = unit_np(rng) * rng.uniform(0.5, 2.0), rpoint(), rpoint(1.5)
        th = rng.uniform(-3, 3)
        t = np.array([fl(x) for x in rot_pt(unit(mpv(w)), mpv(q), mp.mpf(th), mpv(p))])
        if n % 3 == 2:  # least squares: move the target off the circle
            t = t + rng.uniform(0.05, 0.5) * unit_np(rng)
            n += add_case("Subproblem1", {"omega": r6(w), "q": r6(q), "p": r6(p), "target": r6(t)},
                          ["random"], "random axis, target off the circle: least squares")
        else:
            n += add_case("Subproblem1", {"omega": r6(w), "q": r6(q), "p": r6(p), "target": r6(t)},
                          ["random"], f"random axis (ω not unit), target = Rot(θ = {th:.3f}) p")
    add_case("Subproblem1", {"omega": [0, 0, 1], "q": [0, 0, 0], "p": [0, 0, 2], "target": [0, 0, 2]},
             ["edge"], "p on the axis: continuum, θ = 0, exact")
    add_case("Subproblem1", {"omega": [0, 0, 1], "q": [1, 0, 0], "p": [2, 0, 0], "target": [1, 0, 3]},
             ["edge"], "target on the axis, p off it: continuum, θ = 0, least squares")
    add_case("Subproblem1", {"omega": [0, 0, 1], "q": [0, 0, 0], "p": [1, 0, 0], "target": [0, 1, 0]},
             ["edge"], "quarter turn about z: θ = π/2")
    add_case("Subproblem1", {"omega": [0, 0, 1], "q": [0, 0, 0], "p": [1, 0, 0], "target": [-1, 0, 0]},
             ["edge"], "half turn: θ = π (the interval's closed end)")
    add_case("Subproblem1", {"omega": [0, 0, 1], "q": [0, 0, 0], "p": [1, 0, 0], "target": [2, 2, 5]},
             ["edge"], "target off the circle: least squares θ = π/4")
    err("Subproblem1", {"omega": [0, 0, 0], "q": [0, 0, 0], "p": [1, 0, 0], "target": [0, 1, 0]},
        "invalid_argument", "zero axis direction")
    err("Subproblem1", {"omega": [0, 0, 1], "q": [0, 0, 0], "p": ["NaN", 0, 0], "target": [0, 1, 0]},
        "invalid_argument", "NaN in p", ("error", "non_finite"))
    err("Subproblem1", {"omega": [0, 0, 1], "q": [0, 0], "p": [1, 0, 0], "target": [0, 1, 0]},
        "dimension_mismatch", "q of length 2")

    # --- Subproblem 4
    n = 0
    while n < 30:
        w, q, h, p = unit_np(rng), rpoint(), unit_np(rng) * rng.uniform(0.5, 2), rpoint(1.5)
        kind = n % 3
        wm, hm = unit(mpv(w)), unit(mpv(h))
        if kind == 0:  # two roots: d = hᵀRot(θ*)p
            th = rng.uniform(-3, 3)
            d = fl(dot(hm, rot_pt(wm, mpv(q), mp.mpf(th), mpv(p))))
            comment = f"random, d = hᵀRot(θ = {th:.3f})p: two solutions"
        else:  # beyond the extremes: least squares
            vals = [fl(dot(hm, rot_pt(wm, mpv(q), mp.mpf(x), mpv(p)))) for x in np.linspace(-PI, PI, 181)]
            d = (max(vals) + rng.uniform(0.05, 0.5)) if kind == 1 else (min(vals) - rng.uniform(0.05, 0.5))
            comment = "random, d beyond the " + ("maximum" if kind == 1 else "minimum") + \
                      ": least squares"
        n += add_case("Subproblem4", {"omega": r6(w), "q": r6(q), "h": r6(h), "p": r6(p), "d": d},
                      ["random"], comment)
    add_case("Subproblem4", {"omega": [0, 0, 1], "q": [0, 0, 0], "h": [1, 0, 0], "p": [1, 0, 0], "d": 1},
             ["edge"], "tangent: hᵀRot p = cos θ = 1, one (double) root θ = 0, exact")
    add_case("Subproblem4", {"omega": [0, 0, 1], "q": [0, 0, 0], "h": [1, 0, 0], "p": [0, 2, 0], "d": -2},
             ["edge"], "tangent at the minimum: −2 sin θ = −2, θ = π/2")
    add_case("Subproblem4", {"omega": [0, 0, 1], "q": [0, 0, 0], "h": [0, 0, 1], "p": [1, 0, 3], "d": 3},
             ["edge"], "h along the axis: continuum, θ = 0, exact")
    add_case("Subproblem4", {"omega": [0, 0, 1], "q": [0, 0, 0], "h": [0, 0, 2], "p": [1, 0, 3], "d": 1},
             ["edge"], "h along the axis, d unattainable: continuum, least squares")
    add_case("Subproblem4", {"omega": [0, 0, 1], "q": [0, 0, 0], "h": [1, 0, 0], "p": [0, 0, 1], "d": 0},
             ["edge"], "p on the axis: continuum, exact")
    add_case("Subproblem4", {"omega": [0, 0, 1], "q": [0, 0, 0], "h": [1, 0, 0], "p": [1, 0, 0], "d": 0},
             ["edge"], "cos θ = 0: θ = ±π/2")
    err("Subproblem4", {"omega": [0, 0, 1], "q": [0, 0, 0], "h": [0, 0, 0], "p": [1, 0, 0], "d": 0},
        "invalid_argument", "zero h")
    err("Subproblem4", {"omega": [0, 0, 1], "q": [0, 0, 0], "h": [1, 0, 0], "p": [1, 0, 0], "d": "Infinity"},
        "invalid_argument", "infinite d", ("error", "non_finite"))
    err("Subproblem4", {"omega": [0, 0, 1, 0], "q": [0, 0, 0], "h": [1, 0, 0], "p": [1, 0, 0], "d": 0},
        "dimension_mismatch", "ω of length 4")

    # --- Subproblem 3
    n = 0
    while n < 30:
        w, q, p, t = unit_np(rng), rpoint(), rpoint(1.5), rpoint(1.5)
        wm = unit(mpv(w))
        kind = n % 3
        if kind == 0:
            th = rng.uniform(-3, 3)
            delta = fl(norm(sub(rot_pt(wm, mpv(q), mp.mpf(th), mpv(p)), mpv(t))))
            comment = f"random, δ = ‖Rot(θ = {th:.3f})p − target‖: two solutions"
        else:
            ds = [fl(norm(sub(rot_pt(wm, mpv(q), mp.mpf(x), mpv(p)), mpv(t)))) for x in np.linspace(-PI, PI, 181)]
            if kind == 1:
                delta = max(ds) + rng.uniform(0.05, 0.5)
                comment = "random, δ beyond the farthest distance: least squares"
            else:
                if min(ds) < 0.06:
                    continue
                delta = min(ds) * rng.uniform(0.0, 0.8)
                comment = "random, δ below the nearest distance: least squares"
        n += add_case("Subproblem3", {"omega": r6(w), "q": r6(q), "p": r6(p), "target": r6(t), "delta": delta},
                      ["random"], comment)
    add_case("Subproblem3", {"omega": [0, 0, 1], "q": [0, 0, 0], "p": [1, 0, 0], "target": [0, 0, 0], "delta": 1},
             ["edge"], "target on q: continuum, θ = 0, exact")
    add_case("Subproblem3", {"omega": [0, 0, 1], "q": [0, 0, 0], "p": [1, 0, 0], "target": [0, 0, 0], "delta": 2},
             ["edge"], "target on q, δ unattainable: continuum, least squares")
    add_case("Subproblem3", {"omega": [0, 0, 1], "q": [0, 0, 0], "p": [1, 0, 0], "target": [3, 0, 0], "delta": 2},
             ["edge"], "tangent (nearest point at distance δ): one root θ = 0, exact")
    add_case("Subproblem3", {"omega": [0, 0, 1], "q": [0, 0, 0], "p": [1, 0, 0], "target": [2, 0, 0],
                             "delta": math.sqrt(2)},
             ["edge"], "δ = √2: cos θ = 3/4, two roots")
    add_case("Subproblem3", {"omega": [0, 0, 1], "q": [0, 0, 0], "p": [1, 0, 0], "target": [3, 0, 0], "delta": 0},
             ["edge"], "δ = 0, the circle misses the target: least squares θ = 0")
    err("Subproblem3", {"omega": [0, 0, 1], "q": [0, 0, 0], "p": [1, 0, 0], "target": [2, 0, 0], "delta": -1},
        "invalid_argument", "δ < 0")
    err("Subproblem3", {"omega": [0, 0, 0], "q": [0, 0, 0], "p": [1, 0, 0], "target": [2, 0, 0], "delta": 1},
        "invalid_argument", "zero axis direction")
    err("Subproblem3", {"omega": [0, 0, 1], "q": [0, 0, 0], "p": [1, 0, 0], "target": [2, 0], "delta": 1},
        "dimension_mismatch", "target of length 2")

    # --- Subproblem 2
    n = 0
    while n < 30:
        w1, w2, q, p = unit_np(rng), unit_np(rng), rpoint(), rpoint(1.5)
        if np.linalg.norm(np.cross(w1, w2)) < 0.2:
            continue
        kind = n % 3
        m1, m2 = unit(mpv(w1)), unit(mpv(w2))
        u = sub(mpv(p), mpv(q))
        if kind < 2:
            a, b = rng.uniform(-3, 3, 2)
            t = [fl(x) for x in add(mpv(q), rot_vec(m1, mp.mpf(a), rot_vec(m2, mp.mpf(b), u)))]
            comment = f"random, target = Rot₁({a:.3f})Rot₂({b:.3f})p: two pairs"
        else:
            # target on the sphere but outside the band both circles reach: least squares
            for _ in range(200):
                x = unit_np(rng)
                xm = scal(norm(u), mpv(x))
                # the line misses the sphere when no θ₂ solves ω₁ᵀR₂u = ω₁ᵀv
                vals = [fl(dot(m1, rot_vec(m2, mp.mpf(th), u))) for th in np.linspace(-PI, PI, 91)]
                if not (min(vals) - 0.05 < fl(dot(m1, xm)) < max(vals) + 0.05):
                    break
            else:
                continue
            t = [fl(y) for y in add(mpv(q), xm)]
            comment = "random, target on p's sphere, no pair reaches it: least squares"
        n += add_case("Subproblem2", {"omega1": r6(w1), "omega2": r6(w2), "q": r6(q), "p": r6(p), "target": t},
                      ["random"], comment)
    add_case("Subproblem2", {"omega1": [0, 0, 1], "omega2": [1, 0, 0], "q": [0, 0, 0], "p": [0, 1, 0],
                             "target": [0, 0, 1]},
             ["edge"], "tangent: one pair, the intermediate point on axis 1 (θ₁ continuum, 0)")
    add_case("Subproblem2", {"omega1": [0, 0, 1], "omega2": [1, 0, 0], "q": [0, 0, 0], "p": [2, 0, 0],
                             "target": [0, 2, 0]},
             ["edge"], "p on axis 2: one pair, θ₂ continuum (0), θ₁ = π/2")
    add_case("Subproblem2", {"omega1": [0, 0, 1], "omega2": [0, 1, 0], "q": [1, 1, 1], "p": [2, 1, 1],
                             "target": [1, 2, 1]},
             ["edge"], "axis-aligned, q = (1,1,1): the quarter turn about z (θ₂ = 0 or π pairs)")
    err("Subproblem2", {"omega1": [0, 0, 1], "omega2": [0, 0, 2], "q": [0, 0, 0], "p": [1, 0, 0],
                        "target": [0, 1, 0]}, "invalid_argument", "parallel axes")
    err("Subproblem2", {"omega1": [0, 0, 1], "omega2": [0, 0, -1], "q": [0, 0, 0], "p": [1, 0, 0],
                        "target": [0, 1, 0]}, "invalid_argument", "antiparallel axes")
    err("Subproblem2", {"omega1": [0, 0, 1], "omega2": [1, 0, 0], "q": [0, 0, 0], "p": [1, 0, 0],
                        "target": [0, "-Infinity", 0]}, "invalid_argument", "−∞ in the target",
        ("error", "non_finite"))
    err("Subproblem2", {"omega1": [0, 0, 1], "omega2": [1, 0], "q": [0, 0, 0], "p": [1, 0, 0],
                        "target": [0, 1, 0]}, "dimension_mismatch", "ω₂ of length 2")
    return cases


# ---------------------------------------------------------------------------------------
# Chains, FK and Newton in mpmath


class Chain:
    """A 6R chain from its inputs (doubles), in mpmath: space screws (a body chain is
    converted exactly, S = [Ad_M]B)."""

    def __init__(self, form, M, screws):
        self.form = form
        self.Mf = [[float(x) for x in row] for row in M]
        self.screwsf = [[float(x) for x in row] for row in screws]
        Mm = [[mp.mpf(x) for x in row] for row in self.Mf]
        self.RM = [r[:3] for r in Mm[:3]]
        self.pM = [Mm[i][3] for i in range(3)]
        cols = [[mp.mpf(self.screwsf[r][j]) for r in range(6)] for j in range(6)]
        if form == "body":
            sc = []
            for c in cols:
                w = matvec(self.RM, c[:3])
                v = add(matvec(self.RM, c[3:]), cross(self.pM, w))
                sc.append(w + v)
            cols = sc
        self.w = [c[:3] for c in cols]
        self.v = [c[3:] for c in cols]
        self.pre = []
        for w, v in zip(self.w, self.v):
            n = norm(w)
            wh, vh = scal(1 / n, w), scal(1 / n, v)
            K = skew(wh)
            self.pre.append((n, vh, K, matmul(K, K)))

    def exp(self, i, th):
        """(R, p) of e^{[S_i]θ}."""
        n, vh, K, K2 = self.pre[i]
        t = th * n
        c, s = mp.cos(t), mp.sin(t)
        R = [[(1 if a == b else 0) + s * K[a][b] + (1 - c) * K2[a][b] for b in range(3)] for a in range(3)]
        G = [[(t if a == b else 0) + (1 - c) * K[a][b] + (t - s) * K2[a][b] for b in range(3)] for a in range(3)]
        return R, matvec(G, vh)

    def fk(self, th):
        R = eye3()
        p = [mp.mpf(0)] * 3
        frames = []
        for i in range(6):
            frames.append((R, p))
            Ri, pi = self.exp(i, th[i])
            p = add(matvec(R, pi), p)
            R = matmul(R, Ri)
        return matmul(R, self.RM), add(matvec(R, self.pM), p), frames

    def error(self, th, Rd, pd):
        """space twist taking FK(θ) to T, first order (vee of the skew part, p_d − R_e p)."""
        R, p, frames = self.fk(th)
        Re = matmul(Rd, transpose(R))
        we = [(Re[2][1] - Re[1][2]) / 2, (Re[0][2] - Re[2][0]) / 2, (Re[1][0] - Re[0][1]) / 2]
        # v of the twist at the origin for a small rotation about we: p_d − p − we × p
        ve = sub(sub(pd, p), cross(we, p))
        return we + ve, frames

    def jac(self, frames):
        cols = []
        for i, (R, p) in enumerate(frames):
            w = matvec(R, self.w[i])
            v = add(matvec(R, self.v[i]), cross(p, w))
            cols.append(w + v)
        return cols

    def polish(self, th, Rd, pd, fixed=None, also=(), iters=40):
        """Newton on FK(θ) = T; with fixed = (joint, value) that joint is moved to the value
        in 8 continuation steps and the joints of `also` set to their values, the others
        solved (Gauss–Newton) at each step."""
        th = [mp.mpf(float(x)) for x in th]
        if fixed is None:
            return self._newton(th, Rd, pd, (), iters)
        j, val = fixed[0], mp.mpf(float(fixed[1]))
        for a, v in also:
            th[a] = mp.mpf(v)
        held = [j] + [a for a, _ in also]
        start = th[j]
        delta = wrap(val - start)
        for k in range(1, 9):
            th[j] = start + delta * k / 8
            th, res = self._newton(th, Rd, pd, held, 12 if k < 8 else iters)
            if th is None:
                return None, None
        th[j] = val
        return th, res

    def _newton(self, th, Rd, pd, held, iters):
        free = [i for i in range(6) if i not in held]
        fixed = held or None
        for _ in range(iters):
            e, frames = self.error(th, Rd, pd)
            if max(abs(x) for x in e) < mp.mpf(10) ** -29:
                break
            J = self.jac(frames)
            A = mp.matrix([[J[j][r] for j in free] for r in range(6)])
            b = mp.matrix(e)
            try:
                if fixed is None:
                    d = mp.lu_solve(A, b)
                else:
                    d = mp.lu_solve(A.T * A, A.T * b)
            except ZeroDivisionError:
                return None, None
            step = max(abs(x) for x in d)
            if step > 1:
                d = d / step
            for k, j in enumerate(free):
                th[j] += d[k]
        e, _ = self.error(th, Rd, pd)
        return th, max(abs(x) for x in e)


def eye3():
    return [[mp.mpf(1 if a == b else 0) for b in range(3)] for a in range(3)]


def skew(w):
    return [[0, -w[2], w[1]], [w[2], 0, -w[0]], [-w[1], w[0], 0]]


def matmul(A, B):
    return [[A[a][0] * B[0][b] + A[a][1] * B[1][b] + A[a][2] * B[2][b] for b in range(3)] for a in range(3)]


def matvec(A, x):
    return [A[a][0] * x[0] + A[a][1] * x[1] + A[a][2] * x[2] for a in range(3)]


def transpose(A):
    return [[A[b][a] for b in range(3)] for a in range(3)]


def T_of(R, p):
    return [[fl(R[0][0]), fl(R[0][1]), fl(R[0][2]), fl(p[0])],
            [fl(R[1][0]), fl(R[1][1]), fl(R[1][2]), fl(p[1])],
            [fl(R[2][0]), fl(R[2][1]), fl(R[2][2]), fl(p[2])], [0.0, 0.0, 0.0, 1.0]]


# ---------------------------------------------------------------------------------------
# Robots


def pin_robot(path, tip):
    import pinocchio as pin  # noqa: PLC0415
    from generate import reduced  # noqa: PLC0415
    rm, fid = reduced(path.read_text(), None, tip)
    data = rm.createData()
    q0 = pin.neutral(rm)
    pin.forwardKinematics(rm, data, q0)
    pin.updateFramePlacements(rm, data)
    pin.computeJointJacobians(rm, data, q0)
    J = np.array(pin.getJointJacobian(rm, data, rm.njoints - 1, pin.WORLD))
    S = np.vstack([J[3:], J[:3]])
    M = np.array(data.oMf[fid].homogeneous)
    lo, hi = [], []
    for j in range(1, rm.njoints):
        jm = rm.joints[j]
        if jm.nq == 2:
            lo.append(-math.inf)
            hi.append(math.inf)
        else:
            lo.append(float(rm.lowerPositionLimit[jm.idx_q]))
            hi.append(float(rm.upperPositionLimit[jm.idx_q]))
    # the conversion, checked against Pinocchio's FK at random configurations
    import modern_robotics as mr  # noqa: PLC0415
    from generate import q_of  # noqa: PLC0415
    rng = np.random.default_rng(5)
    for _ in range(5):
        th = rng.uniform(-3, 3, 6)
        pin.forwardKinematics(rm, data, q_of(rm, th))
        pin.updateFramePlacements(rm, data)
        err = np.abs(mr.FKinSpace(M, S, th) - data.oMf[fid].homogeneous).max()
        assert err < 1e-12, (path, err)
    return M, S, np.array(lo), np.array(hi)


def puma560():
    """PUMA 560, standard DH (Corke): a, d, α; joint i about z_{i−1} through o_{i−1}."""
    a = [0, 0.4318, 0.0203, 0, 0, 0]
    d = [0, 0, 0.15005, 0.4318, 0, 0]
    al = [PI / 2, 0, -PI / 2, PI / 2, -PI / 2, 0]
    T = np.eye(4)
    S = np.zeros((6, 6))
    for i in range(6):
        z, o = T[:3, 2], T[:3, 3]
        S[:3, i] = z
        S[3:, i] = -np.cross(z, o)
        ca, sa = math.cos(al[i]), math.sin(al[i])
        A = np.array([[1, 0, 0, a[i]], [0, ca, -sa, 0], [0, sa, ca, d[i]], [0, 0, 0, 1]])
        T = T @ A
    lo = np.array([-2.7925, -3.9270, -0.7854, -1.9199, -1.7453, -4.6426])
    hi = np.array([2.7925, 0.7854, 3.9270, 2.9671, 1.7453, 4.6426])
    return T, S, lo, hi


def axis_points(S):
    w = S[:3].T.copy()
    v = S[3:].T
    n = np.linalg.norm(w, axis=1)
    q = np.cross(w / n[:, None], v / n[:, None])
    return w / n[:, None], q


def meet(w1, q1, w2, q2):
    A = np.array([[w1 @ w1, -w1 @ w2], [w1 @ w2, -w2 @ w2]])
    b = np.array([(q2 - q1) @ w1, (q2 - q1) @ w2])
    t = np.linalg.solve(A, b)
    return (q1 + t[0] * w1 + q2 + t[1] * w2) / 2


def ikgeo_robot(family, S, M):
    import ik_geo  # noqa: PLC0415
    w, q = axis_points(S)
    q = q.copy()
    if family.startswith("spherical"):
        pw = meet(w[3], q[3], w[4], q[4])
        q[3] = q[4] = q[5] = pw
    if family == "spherical_wrist_two_intersecting":
        q[0] = q[1] = meet(w[0], q[0], w[1], q[1])
    if family == "three_parallel_two_intersecting":
        q[4] = q[5] = meet(w[4], q[4], w[5], q[5])
    pts = [q[0]] + [q[i] - q[i - 1] for i in range(1, 6)] + [M[:3, 3] - q[5]]
    ctor = {"spherical_wrist_two_parallel": ik_geo.Robot.spherical_two_parallel,
            "spherical_wrist_two_intersecting": ik_geo.Robot.spherical_two_intersecting,
            "three_parallel_two_intersecting": ik_geo.Robot.three_parallel_two_intersecting}[family]
    return ctor(w.tolist(), np.array(pts).tolist())


def random_chain(rng, family):
    def u():
        x = rng.normal(size=3)
        return x / np.linalg.norm(x)

    def notpar(a):
        while True:
            b = u()
            if np.linalg.norm(np.cross(a, b)) > 0.3:
                return b
    w = [None] * 6
    q = [None] * 6
    if family.startswith("spherical"):
        w[0] = u()
        w[1] = notpar(w[0])
        if family == "spherical_wrist_two_parallel":
            w[2] = w[1] * (1 if rng.random() < 0.5 else -1)
            q[0], q[1] = rng.uniform(-0.3, 0.3, 3), rng.uniform(-0.3, 0.3, 3) + [0, 0, 0.4]
            q[2] = q[1] + rng.uniform(-0.2, 0.2, 3) + 0.5 * notpar(w[1])
        else:
            w[2] = notpar(w[1])
            q[0] = q[1] = rng.uniform(-0.3, 0.3, 3) + [0, 0, 0.4]
            q[2] = q[1] + 0.5 * notpar(w[2]) + rng.uniform(-0.1, 0.1, 3)
        pw = q[2] + 0.5 * notpar(w[2]) + rng.uniform(-0.1, 0.1, 3)
        w[3] = u()
        w[4] = notpar(w[3])
        w[5] = notpar(w[4])
        q[3] = q[4] = q[5] = pw
    else:
        h = u()
        w[0] = notpar(h)
        q[0] = rng.uniform(-0.2, 0.2, 3)
        w[1] = h
        w[2] = h * (1 if rng.random() < 0.5 else -1)
        w[3] = h * (1 if rng.random() < 0.5 else -1)
        q[1] = q[0] + rng.uniform(-0.2, 0.2, 3) + [0, 0, 0.3]
        q[2] = q[1] + 0.5 * notpar(h)
        q[3] = q[2] + 0.4 * notpar(h)
        w[4] = notpar(h)
        w[5] = notpar(w[4])
        q[4] = q[5] = q[3] + 0.15 * notpar(w[4])
    S = np.zeros((6, 6))
    for i in range(6):
        # the point moved along the axis, so that the screw's v is not the foot point
        qi = q[i] + rng.uniform(-0.2, 0.2) * w[i]
        S[:3, i] = w[i]
        S[3:, i] = -np.cross(w[i], qi)
    import modern_robotics as mr  # noqa: PLC0415
    R = mr.MatrixExp3(mr.VecToso3(u() * rng.uniform(0, 3)))
    M = mr.RpToTrans(R, q[5] + 0.1 * u())
    return M, S


# ---------------------------------------------------------------------------------------
# The solution sets


def wrap_to(th, lo, hi, ref):
    """SPEC §11.3 step 3 for one joint (unit axis): θ ∈ (−π, π] moved by whole turns into
    [lo, hi] when a turn does it, nearest ref (else θ; ties the smaller)."""
    if lo is None:
        lo = -math.inf
    if hi is None:
        hi = math.inf
    if lo <= th <= hi and ref is None:
        return th, True
    ks = []
    if math.isfinite(lo) and math.isfinite(hi):
        kmin, kmax = math.ceil((lo - th) / (2 * PI) - 1e-15), math.floor((hi - th) / (2 * PI) + 1e-15)
    else:
        base = th if ref is None else ref
        kc = round((base - th) / (2 * PI))
        kmin, kmax = kc - 2, kc + 2
    for k in range(kmin, kmax + 1):
        x = th + 2 * PI * k
        if lo <= x <= hi:
            ks.append(x)
    if not ks:
        return th, False
    target = th if ref is None else ref
    best = min(ks, key=lambda x: (abs(x - target), x))
    return best, True


class Unusable(Exception):
    pass


def solution_set(chain, T, family, ikrob, S_space, Mf, rng, theta_star, lo, hi, ref,
                 within_only, singular=None, seeds_n=SEEDS, strict=False):
    """The expected solutions of one query; raises Unusable on any disagreement."""
    import modern_robotics as mr  # noqa: PLC0415
    Rd = [[mp.mpf(T[a][b]) for b in range(3)] for a in range(3)]
    pd = [mp.mpf(T[a][3]) for a in range(3)]
    Tn = np.array(T)
    Rg = Tn[:3, :3] @ Mf[:3, :3].T
    cands = [np.array(s) for s, _ in ikrob.get_ik(Rg.T, Tn[:3, 3])]
    accurate = [c for c in cands if np.abs(mr.FKinSpace(Mf, S_space, c) - Tn).max() < 1e-8]
    seeds = []
    for _ in range(seeds_n):
        th0 = rng.uniform(-PI, PI, 6)
        th, ok = mr.IKinSpace(S_space, Mf, Tn, th0, 1e-10, 1e-10)
        if ok:
            seeds.append(np.array(th))
    free = singular  # (joint index, value) for continuum branches, or None

    def is_sing(th):
        return singular is not None and singular[2](th)

    sols = []

    def insert(th, cont):
        thw = [wrap(x) for x in th]
        for s in sols:
            if max(abs(wrap(a - b)) for a, b in zip(s[0], thw)) < 1e-9:
                return s
        sols.append((thw, cont))
        return sols[-1]

    def polish(c):
        if is_sing(c):
            # the free joint at its SPEC value; θ₅ at its exact singular value (0 or π)
            # for a wrist singularity: T is rounded, so the singular set is met to ~1e-16
            also = [(4, mp.pi * round(float(c[4]) / PI))] if free[0] != 0 else []
            th, res = chain.polish(c, Rd, pd, fixed=(free[0], free[1](ref)), also=also)
            if th is not None and also:
                # a chain that fits its family only within τ (the Kinova's URDF angles are
                # π/2 to 11 digits) is not exactly singular at θ₅ = 0: release θ₅
                th2, res2 = chain._newton(list(th), Rd, pd, [free[0]], 8)
                if th2 is not None and res2 < res:
                    th, res = th2, res2
            cont = True
            tol = mp.mpf(10) ** -10
        else:
            th, res = chain.polish(c, Rd, pd)
            cont = False
            tol = mp.mpf(10) ** -25
        if th is None or res > tol:
            return None
        return th, cont
    geo = []
    if theta_star is not None and is_sing(theta_star):
        # ik_geo's answer on a singular branch can be far off: θ* itself is on that branch
        cands = cands + [np.asarray(theta_star, float)]
    for c in cands:
        r = polish(c)
        if r is not None:
            geo.append(insert(*r))
    n_geo = len(sols)
    extra = 0
    for c in seeds:
        if any(max(abs(math.remainder(float(a) - float(b), 2 * PI)) for a, b in zip(c, th)) < 1e-6
               for th, _ in sols):
            continue
        r = polish(c)
        if r is not None:
            before = len(sols)
            insert(*r)
            if len(sols) > before:
                extra += 1
    if extra:
        raise Unusable(f"multi-seed found {extra} solutions outside ik_geo's")
    if theta_star is not None and not is_sing(theta_star):
        before = len(sols)
        insert(chain.polish(theta_star, Rd, pd)[0], False)
        if len(sols) > before:
            raise Unusable("θ* not in ik_geo's set")
    if not sols:
        raise Unusable("no solution")
    if strict:
        n_acc = []
        for c in accurate:
            if not any(max(abs(math.remainder(float(a) - float(b), 2 * PI)) for a, b in zip(c, x)) < 1e-6
                       for x in n_acc):
                n_acc.append(c)
        if len(n_acc) != len(sols):
            raise Unusable("ik_geo's accurate candidates and the polished set differ in number")
    # SPEC's internal angles lie in (−π, π]: avoid the ±π knife edge and near-duplicates
    for th, _ in sols:
        # (only limits make the choice between π and −π matter: the runners compare modulo
        # 2π, and a reference moves the angle nearest it either way)
        if lo is not None and any(abs(abs(fl(x)) - PI) < 1e-7 for x in th):
            raise Unusable("an angle at ±π " + str([round(fl(x), 4) for x in th]))
    for i in range(len(sols)):
        for j in range(i):
            if max(abs(fl(wrap(a - b))) for a, b in zip(sols[i][0], sols[j][0])) < 1e-5:
                raise Unusable("two solutions within 1e-5")
    seed_found = set()
    for c in seeds:
        for k, (th, _) in enumerate(sols):
            if max(abs(math.remainder(float(a) - float(b), 2 * PI)) for a, b in zip(c, th)) < 1e-6:
                seed_found.add(k)
    out = []
    for th, cont in sols:
        vals = [fl(x) for x in th]
        wl = True
        wrapped = []
        for i in range(6):
            lo_i = None if lo is None else lo[i]
            hi_i = None if hi is None else hi[i]
            x, ok = wrap_to(vals[i], lo_i, hi_i, None if ref is None else ref[i])
            if lo is not None:
                if (lo_i is not None and abs(x - lo_i) < 1e-6) or (hi_i is not None and abs(x - hi_i) < 1e-6):
                    raise Unusable("an angle at a limit")
            wrapped.append(x)
            wl = wl and ok
        out.append({"theta": wrapped, "exact": True, "continuum": bool(cont), "within_limits": wl})
    if ref is not None:
        ds = [math.dist(o["theta"], ref) for o in out]
        order = sorted(range(len(out)), key=lambda k: ds[k])
        for a, b in zip(order, order[1:]):
            if ds[b] - ds[a] < 1e-6:
                raise Unusable("two solutions equally far from the reference")
        out = [out[k] for k in order]
    if within_only:
        out = [o for o in out if o["within_limits"]]
    return out, n_geo, len(seed_found), len(seeds)


# ---------------------------------------------------------------------------------------
# IKinAnalytic cases


def lim_json(x):
    return None if x is None else [None if not math.isfinite(v) else float(v) for v in x]


def mat(a):
    return [[float(v) for v in row] for row in np.asarray(a)]


def body_of(M, S):
    import modern_robotics as mr  # noqa: PLC0415
    return mr.Adjoint(mr.TransInv(M)) @ S


def ik_cases(t0):
    import modern_robotics as mr  # noqa: PLC0415
    from walk import robots_dir  # noqa: PLC0415
    rdir = robots_dir()
    robots = []
    M, S, lo, hi = pin_robot(rdir / "ur_description/urdf/ur5_robot.urdf", "tool0")
    robots.append(("UR5", "example-robot-data ur5_robot.urdf, world -> tool0", M, S, lo, hi,
                   "three_parallel_two_intersecting", 5, 30))
    M, S, lo, hi = pin_robot(rdir / "ur_description/urdf/ur10_robot.urdf", "tool0")
    robots.append(("UR10", "example-robot-data ur10_robot.urdf, world -> tool0", M, S, lo, hi,
                   "three_parallel_two_intersecting", 5, 15))
    M, S, lo, hi = pin_robot(rdir / "kinova_description/robots/kinova.urdf", "j2s6s200_end_effector")
    robots.append(("Kinova j2s6s200", "example-robot-data kinova.urdf (Jaco2, spherical wrist), "
                   "world -> j2s6s200_end_effector", M, S, lo, hi, "spherical_wrist_two_parallel", 3, 15))
    M, S, lo, hi = puma560()
    robots.append(("PUMA 560", "PUMA 560 from its standard DH table (Corke)", M, S, lo, hi,
                   "spherical_wrist_two_parallel", 3, 15))
    cases = []
    stats = {"kept": 0, "dropped": {}, "seed_found": 0, "seed_total": 0, "geo_total": 0}

    def drop(why):
        stats["dropped"][why] = stats["dropped"].get(why, 0) + 1

    def make(name, M, S, form, family, th, flags, comment, lo=None, hi=None, ref=None,
             within_only=False, singular=None, rng=None, T=None, strict=False):
        Sc = S if form == "space" else body_of(M, S)
        chain = Chain(form, M, Sc)
        if T is None:
            R, p, _ = chain.fk([mp.mpf(float(x)) for x in th])
            T = T_of(R, p)
        ikrob = ikgeo_robot(family, S, M)
        Mf = np.array(chain.Mf)
        S_space = np.array([[fl(chain.w[j][r]) for j in range(6)] for r in range(3)] +
                           [[fl(chain.v[j][r]) for j in range(6)] for r in range(3)])
        try:
            sols, n_geo, n_seed, n_conv = solution_set(chain, T, family, ikrob, S_space, Mf, rng, th,
                                                       lo, hi, ref, within_only, singular,
                                                       seeds_n=3 * SEEDS if strict else SEEDS,
                                                       strict=strict)
        except Unusable as e:
            drop(str(e))
            return False
        stats["seed_found"] += n_seed
        stats["seed_total"] += len(sols)
        stats["geo_total"] += n_geo
        n_all = n_geo
        inp = {"form": form, "M": mat(M), ("Slist" if form == "space" else "Blist"): mat(Sc),
               "T": T}
        if lo is not None:
            inp["lower"], inp["upper"] = lim_json(lo), lim_json(hi)
        if ref is not None:
            inp["reference"] = [float(x) for x in ref]
        if within_only:
            inp["within_limits_only"] = True
        # (the seeds' own counts go to stdout only: which seed converges where depends on
        # float64 LAPACK, and the files must not)
        how = (f"{n_all} exact solutions ({'continuum on the singular branch; ' if singular else ''}"
               f"ik_geo {n_geo} polished; no IKinSpace seed outside them"
               f"{'; ik_geo accurate on all' if strict else ''})")
        if within_only:
            how += f"; {len(sols)} within the limits"
        cases.append({"comment": f"{name}: {comment}; {how}", "flags": flags, "input": inp,
                      "expected": {"family": family, "solutions": sols}})
        stats["kept"] += 1
        return True

    def ur_sing(th):
        return abs(math.remainder(float(th[4]), PI)) < 1e-6

    def wrist_sing(th):
        return abs(math.remainder(float(th[4]), PI)) < 1e-6

    for name, src, M, S, lo, hi, family, _, n_gen in robots:
        print(f"  {name} ({time.time() - t0:.0f} s)", file=sys.stderr)
        rng = np.random.default_rng(zlib.crc32(f"analytic:{name}".encode()))
        flags = ["robot"]
        k = 0
        tries = 0
        while k < n_gen and tries < 4 * n_gen:
            tries += 1
            th = rng.uniform(-3, 3, 6)
            k += make(name, M, S, "space", family, th, flags + ["random"],
                      f"{src}, T = FK(θ*) of a random θ*", rng=rng)
        k = 0
        for _t in range(6 * 5):
            if k >= 5:
                break
            th = rng.uniform(-3, 3, 6)
            k += make(name, M, S, "body", family, th, flags + ["random", "body"],
                      f"{src}, body form (Blist = [Ad_M⁻¹]Slist)", rng=rng)
        # limits: the robot's own, then ±π-ish narrow ones with a reference
        k = 0
        for _t in range(6 * 6):
            if k >= 6:
                break
            th = rng.uniform(-3, 3, 6)
            rlo = lo if k % 2 == 0 else np.array([-PI / 2 - 0.3] * 6)
            rhi = hi if k % 2 == 0 else np.array([PI / 2 + 0.7] * 6)
            ref = rng.uniform(-2, 2, 6) if k >= 2 else None
            wo = k >= 4
            what = ("the URDF's limits" if k % 2 == 0 else "limits [−π/2 − 0.3, π/2 + 0.7]") + \
                   (", a reference (sorted by distance)" if ref is not None else "") + \
                   (", within_limits_only" if wo else "")
            k += make(name, M, S, "space", family, th, flags + ["random", "limits"],
                      f"{src}, {what}", lo=rlo, hi=rhi, ref=ref, within_only=wo, rng=rng)
        # the singular pose: θ₅ = 0 (UR: axes 4 and 6 parallel, θ₆ free; spherical wrist:
        # axes 4 and 6 on one line, θ₄ free)
        k = 0
        for _t in range(6 * 3):
            if k >= 3:
                break
            th = rng.uniform(-3, 3, 6)
            th[4] = 0.0
            ref = rng.uniform(-2, 2, 6) if k == 2 else None
            fj = 5 if family.startswith("three") else 3
            sing = (fj, lambda r, fj=fj: 0.0 if r is None else r[fj], ur_sing if fj == 5 else wrist_sing)
            k += make(name, M, S, "space", family, th, flags + ["singular"],
                      f"{src}, θ₅ = 0 (joint {fj + 1} free: " +
                      ("the reference's value" if ref is not None else "0") + ")",
                      ref=ref, singular=sing, rng=rng)
        # unreachable: a position 3–6 m away
        for j in range(2):
            th = rng.uniform(-3, 3, 6)
            chain = Chain("space", M, S)
            R, p, _ = chain.fk([mp.mpf(float(x)) for x in th])
            T = T_of(R, p)
            d = rng.normal(size=3)
            d /= np.linalg.norm(d)
            for i in range(3):
                T[i][3] = float(T[i][3] + (3 + 3 * rng.random()) * d[i])
            cases.append({"comment": f"{name}: {src}, the target 3–6 m beyond the workspace: "
                                     "at least one least-squares solution, none exact",
                          "flags": flags + ["unreachable"],
                          "input": {"form": "space", "M": mat(M), "Slist": mat(S), "T": T},
                          "expected": {"family": family, "unreachable": True}})
    # random chains in each family
    for family in ("spherical_wrist_two_parallel", "spherical_wrist_two_intersecting",
                   "three_parallel_two_intersecting"):
        rng = np.random.default_rng(zlib.crc32(f"analytic:random:{family}".encode()))
        for c in range(10):
            M, S = random_chain(rng, family)
            k = 0
            tries = 0
            while k < 3 and tries < 10:
                tries += 1
                th = rng.uniform(-3, 3, 6)
                form = "body" if k == 2 else "space"
                k += make("random chain", M, S, form, family, th,
                          ["random"] + (["body"] if form == "body" else []),
                          f"{family} chain {c + 1}" + (", body form" if form == "body" else ""),
                          rng=rng, strict=family.startswith("three"))
    # shoulder singularity: a two-intersecting chain whose wrist centre starts on axis 1
    rng = np.random.default_rng(zlib.crc32(b"analytic:shoulder"))
    k = 0
    for _t in range(12):
        if k >= 3:
            break
        M, S = random_chain(rng, "spherical_wrist_two_intersecting")
        w, q = axis_points(S)
        p12 = meet(w[0], q[0], w[1], q[1])
        pw = meet(w[3], q[3], w[4], q[4])
        # θ₁ is free when the wrist centre is on axis 1: rotate the arm (joints 3–6 and M)
        # about axis 2 ... simpler: choose θ₂, θ₃ = 0 and move axes 3–6 so pw is on axis 1
        shift = p12 + w[0] * np.linalg.norm(pw - p12) - pw
        S2 = S.copy()
        for i in range(2, 6):
            qi = q[i] + shift
            S2[3:, i] = -np.cross(w[i], qi)
        M2 = M.copy()
        M2[:3, 3] += shift
        # axis 3 must still not meet axis 2 in a way that breaks the family: it is random
        th = rng.uniform(-3, 3, 6)
        th[1] = th[2] = 0.0
        sing = (0, lambda r: 0.0 if r is None else r[0],
                lambda t, S2=S2, M2=M2: _wrist_on_axis1(S2, M2, t))
        k += make("random chain", M2, S2, "space", "spherical_wrist_two_intersecting", th,
                  ["random", "singular"],
                  "shoulder singularity: the wrist centre on axis 1 (θ₁ free: 0)",
                  singular=sing, rng=rng)
    return cases, stats


def _wrist_on_axis1(S, M, th):
    import modern_robotics as mr  # noqa: PLC0415
    w, q = axis_points(S)
    pw = meet(w[3], q[3], w[4], q[4])
    T = mr.FKinSpace(np.eye(4), S[:, :3], np.asarray(th[:3], float))
    x = T[:3, :3] @ pw + T[:3, 3] - q[0]
    return np.linalg.norm(np.cross(w[0], x)) < 1e-6


def error_cases():
    import modern_robotics as mr  # noqa: PLC0415
    M, S, lo, hi = puma560()
    T = mat(mr.FKinSpace(M, S, np.array([0.1, -0.5, 0.4, 0.3, 0.6, -0.2])))
    base = {"form": "space", "M": mat(M), "Slist": mat(S), "T": T}
    out = []

    def e(comment, change, cat, flags=("error",)):
        inp = json.loads(json.dumps(base))
        change(inp)
        out.append({"comment": f"PUMA 560: {comment}", "flags": list(flags), "input": inp,
                    "expected_error": cat})
    e("Slist with 5 rows", lambda i: i.__setitem__("Slist", i["Slist"][:5]), "dimension_mismatch")
    e("T 3×4", lambda i: i.__setitem__("T", i["T"][:3]), "dimension_mismatch")
    e("lower with 5 entries", lambda i: (i.__setitem__("lower", [-3.0] * 5), i.__setitem__("upper", [3.0] * 6)),
      "dimension_mismatch")
    e("reference with 7 entries", lambda i: i.__setitem__("reference", [0.0] * 7), "dimension_mismatch")
    e("5 joints (n ≠ 6)", lambda i: i.__setitem__("Slist", [r[:5] for r in i["Slist"]]), "invalid_argument")
    e("7 joints (n ≠ 6)", lambda i: i.__setitem__("Slist", [r + [r[5]] for r in i["Slist"]]), "invalid_argument")

    def prism(i):
        for r in range(6):
            i["Slist"][r][2] = [0.0, 0.0, 0.0, 0.0, 0.0, 1.0][r]
    e("joint 3 prismatic", prism, "invalid_argument")

    def pitch(i):
        i["Slist"][3][0] += 0.0  # v of joint 1 gets a component along ω (pitch 0.1)
        i["Slist"][5][0] += 0.1
    e("joint 1 with pitch 0.1", pitch, "invalid_argument")

    def nan(i):
        i["T"][0][3] = "NaN"
    e("NaN in T", nan, "invalid_argument", ("error", "non_finite"))

    def nanm(i):
        i["M"][1][1] = "Infinity"
    e("∞ in M", nanm, "invalid_argument", ("error", "non_finite"))
    e("lower > upper", lambda i: (i.__setitem__("lower", [1.0] * 6), i.__setitem__("upper", [-1.0] * 6)),
      "invalid_argument")

    def notrigid(i):
        i["T"][0][0] *= 2
    e("T not rigid (a column scaled by 2)", notrigid, "invalid_argument")
    e("tolerance 0.1 (outside (0, 1e-2])", lambda i: i.__setitem__("tolerance", 0.1), "invalid_argument")
    e("tolerance 0", lambda i: i.__setitem__("tolerance", 0.0), "invalid_argument")

    # uncovered chains
    def shift_wrist(i):
        w, q = axis_points(np.array(S))
        q5 = q[5] + 0.1 * np.array([0.0, 1.0, 0.0]) + 0.1 * np.cross(w[5], [0.0, 1.0, 0.0])
        v = -np.cross(w[5], q5)
        for r in range(3):
            i["Slist"][3 + r][5] = float(v[r])
    e("joint 6 moved 0.1 off the wrist centre: uncovered", shift_wrist, "invalid_argument")

    def generic(i):
        rng = np.random.default_rng(zlib.crc32(b"analytic:uncovered"))
        Sn = np.zeros((6, 6))
        for j in range(6):
            w = rng.normal(size=3)
            w /= np.linalg.norm(w)
            Sn[:3, j], Sn[3:, j] = w, -np.cross(w, rng.uniform(-0.5, 0.5, 3))
        i["Slist"] = mat(Sn)
    e("six random axes (no family): uncovered", generic, "invalid_argument")
    return out


# ---------------------------------------------------------------------------------------


def source_block():
    import ik_geo  # noqa: F401, PLC0415
    return {"name": "analytic-ik oracle", "mpmath": mp.__version__, "numpy": np.__version__,
            "ik_geo": importlib.metadata.version("ik-geo"),
            "modern_robotics": importlib.metadata.version("modern_robotics"),
            "pinocchio": importlib.metadata.version("pin"),
            "example-robot-data": importlib.metadata.version("example-robot-data"),
            "generator": "conformance/ik/generate_analytic.py",
            "generator_sha256": hashlib.sha256(Path(__file__).read_bytes()).hexdigest()}


def render(head, cases):
    lines = ["{"]
    for k, v in head.items():
        lines.append(f" {json.dumps(k)}: {json.dumps(v, allow_nan=False, ensure_ascii=False)},")
    lines.append(' "cases": [')
    lines.append(",\n".join("  " + json.dumps(c, allow_nan=False, separators=(",", ":"), ensure_ascii=False)
                            for c in cases))
    lines.append(" ]")
    lines.append("}")
    return "\n".join(lines) + "\n"


def main():
    # The fixed arithmetic of the fixture generator (conformance/gen/kernels.py): OpenBLAS's
    # Prescott kernel on one thread, numpy's baseline loops, libm's SSE2 code, for every
    # variable the caller has not set. Only which candidates the float64 IKinSpace seeds and
    # ik_geo find depends on it (every written number is an mpmath value), but which cases
    # are kept does, so the file must not depend on the CPU.
    sys.path.insert(0, str(ROOT))
    from conformance.gen.kernels import pin_process  # noqa: PLC0415
    pin_process([str(Path(__file__).resolve())] + sys.argv[1:])
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", type=Path, default=ROOT / "fixtures" / "ik")
    ap.add_argument("--only", choices=["subproblems", "ik"], help="write one of the two files")
    args = ap.parse_args()
    args.out.mkdir(parents=True, exist_ok=True)
    t0 = time.time()
    src = source_block()
    mp.mp.dps = 50
    sc = sub_cases() if args.only != "ik" else []
    sc = [{"id": k, **c} for k, c in enumerate(sc, start=1)]
    head = {"format": 1, "kind": "subproblem_solutions", "function": "Subproblems",
            "oracle": "mpmath_roots", "source": src,
            "notes": {"oracle": "the scalar equation of each subproblem solved at 50 digits "
                                "(sign changes + findroot; least squares by minimising the "
                                "residual), rounded to double",
                      "compare": "angles as sets modulo 2π within 1e-9, flags exactly"}}
    if args.only != "ik":
        (args.out / "Subproblems.json").write_text(render(head, sc))
    t1 = time.time()
    if args.only != "ik":
        print(f"wrote {args.out / 'Subproblems.json'} ({len(sc)} cases, {t1 - t0:.1f} s)")
    if args.only == "subproblems":
        return
    mp.mp.dps = 32
    ic, stats = ik_cases(t1)
    ic += error_cases()
    ic = [{"id": k, **c} for k, c in enumerate(ic, start=1)]
    head = {"format": 1, "kind": "ik_all_solutions", "function": "IKinAnalytic",
            "oracle": "ik_geo+multiseed+mpmath_newton", "source": src,
            "notes": {"oracle": "candidates from ik_geo and from IKinSpace at "
                                f"{SEEDS} fixed seeds, polished by Newton in mpmath "
                                "(32 digits, residual < 1e-25), deduplicated modulo 2π; kept "
                                "only if no seed solution lies outside ik_geo's set",
                      "compare": "the same count; each expected solution matched by a distinct "
                                 "returned one, angles modulo 2π within 1e-6, equal flags",
                      "counts": {"kept": stats["kept"]}}}
    (args.out / "IKinAnalytic.json").write_text(render(head, ic))
    print(f"wrote {args.out / 'IKinAnalytic.json'} ({len(ic)} cases, {time.time() - t1:.1f} s); "
          f"dropped {stats['dropped']}; seeds confirmed {stats['seed_found']} of "
          f"{stats['seed_total']} solutions")


if __name__ == "__main__":
    main()
