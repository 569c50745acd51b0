#!/usr/bin/env python3
"""Generate the property cases of the robust IK solver (conformance/ik/README.md).

    .venv/bin/python conformance/ik/generate_ik.py [--out fixtures/ik/IKSolver.json]

Deterministic (numpy default_rng with fixed seeds, the pins of conformance/requirements.txt).
Every target is FK(q*) of a joint vector q* within the limits, computed by the pinned
reference (FKinSpace / FKinBody), so every reachable case is reachable by construction.
A "near" case's guess lies within 0.1 rad of q* and is kept only if the reference's own
Newton–Raphson (IKinSpace / IKinBody, eomg = ev = 1e-12) from that guess returns q* to 1e-9,
q* is at least 0.15 from every limit and the Jacobian at q* has its smallest singular value
above 0.05: then q* is the solution a local solver started there must return.
"""

import os

for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import argparse  # noqa: E402
import hashlib  # noqa: E402
import importlib.metadata  # noqa: E402
import json  # noqa: E402
import math  # noqa: E402
from pathlib import Path  # noqa: E402

import numpy as np  # noqa: E402

import modern_robotics as mr  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]
TOL = 1e-5
NEAR_TOL = 1e-6
ITER = 20000  # iteration cap of the reachable cases (no time budget: deterministic)
ITER_UNREACHABLE = 2000


def lim_json(x):
    """±∞ is written as null."""
    return [None if not math.isfinite(v) else float(v) for v in x]


def mat(a):
    return [[float(v) for v in row] for row in np.asarray(a)]


def vec(a):
    return [float(v) for v in np.ravel(a)]


def load_robots():
    limits = json.loads((ROOT / "conformance/ik/limits.json").read_text())
    robots = {}
    for name, lim in limits["robots"].items():
        r = json.loads((ROOT / "fixtures/robots" / lim["file"]).read_text())
        M = np.array(r["M"], dtype=float)
        S = np.array(r["Slist"], dtype=float)
        robots[name] = dict(M=M, S=S, lo=np.array(lim["lower"]), hi=np.array(lim["upper"]))
    return robots


def random_chain(rng, n):
    """A random open chain: revolute joints (zero pitch) about random unit axes through
    random points, now and then a prismatic joint; a random home pose; limits of random
    width, some revolute joints continuous (±∞)."""
    S = np.zeros((6, n))
    lo = np.zeros(n)
    hi = np.zeros(n)
    for i in range(n):
        if rng.random() < 0.15:
            v = rng.normal(size=3)
            S[3:, i] = v / np.linalg.norm(v)
            lo[i], hi[i] = -rng.uniform(0.3, 1.0), rng.uniform(0.3, 1.0)
        else:
            w = rng.normal(size=3)
            w /= np.linalg.norm(w)
            q = rng.uniform(-0.6, 0.6, size=3) + np.array([0.0, 0.0, 0.25 * i])
            S[:3, i] = w
            S[3:, i] = -np.cross(w, q)
            if rng.random() < 0.25:
                lo[i], hi[i] = -math.inf, math.inf
            else:
                a = rng.uniform(1.2, 3.1)
                c = rng.uniform(-0.3, 0.3)
                lo[i], hi[i] = c - a, c + a
    w = rng.normal(size=3)
    R = mr.MatrixExp3(mr.VecToso3(w / np.linalg.norm(w) * rng.uniform(0, math.pi)))
    M = mr.RpToTrans(R, np.array([0.1, 0.0, 0.25 * n + 0.2]))
    return dict(M=M, S=S, lo=lo, hi=hi)


def sample_q(rng, lo, hi, margin=0.0):
    a = np.where(np.isfinite(lo), lo + margin, -math.pi)
    b = np.where(np.isfinite(hi), hi - margin, math.pi)
    return a + (b - a) * rng.random(len(lo))


def mid(lo, hi):
    with np.errstate(invalid="ignore"):
        return _mid(lo, hi)


def _mid(lo, hi):
    return np.where(np.isfinite(lo) & np.isfinite(hi), (lo + hi) / 2,
                    np.where(np.isfinite(lo), lo, np.where(np.isfinite(hi), hi, 0.0)))


def fk(form, chain, q):
    if form == "space":
        return mr.FKinSpace(chain["M"], chain["S"], q)
    return mr.FKinBody(chain["M"], body_list(chain), q)


def body_list(chain):
    return mr.Adjoint(mr.TransInv(chain["M"])) @ chain["S"]


def screws(form, chain):
    return chain["S"] if form == "space" else body_list(chain)


def near_ok(form, chain, q, guess):
    """The reference's Newton–Raphson from the guess lands on q*; q* well inside the limits
    and well conditioned."""
    if np.any(q - chain["lo"] < 0.15) or np.any(chain["hi"] - q < 0.15):
        return False
    J = mr.JacobianSpace(chain["S"], q)
    if np.linalg.svd(J, compute_uv=False)[-1] < 0.05:
        return False
    T = fk(form, chain, q)
    if form == "space":
        th, ok = mr.IKinSpace(chain["S"], chain["M"], T, guess, 1e-12, 1e-12)
    else:
        th, ok = mr.IKinBody(body_list(chain), chain["M"], T, guess, 1e-12, 1e-12)
    return bool(np.max(np.abs(np.asarray(th) - q)) < 1e-9)


def options(max_iterations=ITER, seed=1, tolerance=None):
    return {"tolerance": tolerance or {"components": TOL}, "max_iterations": max_iterations,
            "seed": seed}


def case_input(form, chain, T, guess, opts, lo=None, hi=None):
    key = "Slist" if form == "space" else "Blist"
    return {"form": form, "M": mat(chain["M"]), key: mat(screws(form, chain)),
            "lower": lim_json(chain["lo"] if lo is None else lo),
            "upper": lim_json(chain["hi"] if hi is None else hi),
            "T": mat(T), "thetalist0": vec(guess), "options": opts}


def reachable_cases(rng, name, chain, form, n_near, n_mid, flags, seed0, near_allowed=True):
    out = []
    tries = 0
    while n_near and near_allowed:
        tries += 1
        assert tries < 5000, f"{name}: no near cases found"
        q = sample_q(rng, chain["lo"], chain["hi"], margin=0.15)
        guess = q + rng.uniform(-0.1, 0.1, size=len(q))
        if not near_ok(form, chain, q, guess):
            continue
        out.append((f"{name} {form}: guess within 0.1 rad of q*, answer q*", flags + ["near"],
                    case_input(form, chain, fk(form, chain, q), guess, options(seed=seed0 + len(out))),
                    {"success": True, "thetalist_near": vec(q), "near_tol": NEAR_TOL}))
        n_near -= 1
    for k in range(n_mid):
        q = sample_q(rng, chain["lo"], chain["hi"])
        out.append((f"{name} {form}: guess the middle of the limits", flags,
                    case_input(form, chain, fk(form, chain, q), mid(chain["lo"], chain["hi"]),
                               options(seed=seed0 + 100 + k)),
                    {"success": True}))
    return out


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--out", default=str(ROOT / "fixtures/ik/IKSolver.json"))
    args = ap.parse_args()
    rng = np.random.default_rng(20261216)
    robots = load_robots()
    ur5, panda = robots["UR5"], robots["Panda"]
    cases = []

    # --- reachable targets ---
    cases += reachable_cases(rng, "UR5", ur5, "space", 40, 20, ["robot"], 1000)
    cases += reachable_cases(rng, "UR5", ur5, "body", 15, 10, ["robot", "body"], 2000)
    # The Panda is redundant (7 joints): the solution set near q* is a curve, so only
    # success, FK and the limits are checked, not the nearby answer.
    for k in range(30):
        q = sample_q(rng, panda["lo"], panda["hi"], margin=0.15)
        guess = np.clip(q + rng.uniform(-0.1, 0.1, size=7), panda["lo"], panda["hi"])
        cases.append(("Panda space: guess within 0.1 rad of a solution", ["robot", "redundant"],
                      case_input("space", panda, fk("space", panda, q), guess, options(seed=3000 + k)),
                      {"success": True}))
    cases += reachable_cases(rng, "Panda", panda, "space", 0, 25, ["robot", "redundant"], 3100,
                             near_allowed=False)
    cases += reachable_cases(rng, "Panda", panda, "body", 0, 10, ["robot", "redundant", "body"],
                             3200, near_allowed=False)
    for c in range(8):
        chain = random_chain(rng, 6)
        cases += reachable_cases(rng, f"random chain {c}", chain, "space" if c % 3 else "body",
                                 5, 3, ["random"] + (["body"] if c % 3 == 0 else []) +
                                 (["continuous"] if np.any(~np.isfinite(chain["lo"])) else []),
                                 4000 + 100 * c)
    # The reference's tolerance: ‖ω‖ ≤ eomg, ‖p − p_d‖ ≤ ev.
    for k in range(10):
        q = sample_q(rng, ur5["lo"], ur5["hi"], margin=0.15)
        guess = q + rng.uniform(-0.1, 0.1, size=6)
        if not near_ok("space", ur5, q, guess):
            continue
        cases.append(("UR5 space, norm tolerance eomg = 1e-4, ev = 1e-5", ["robot", "norms", "near"],
                      case_input("space", ur5, fk("space", ur5, q), guess,
                                 options(seed=5000 + k, tolerance={"eomg": 1e-4, "ev": 1e-5})),
                      {"success": True, "thetalist_near": vec(q), "near_tol": NEAR_TOL}))
    # A narrow joint range and a guess on a limit.
    q = sample_q(rng, panda["lo"], panda["hi"])
    g = panda["lo"].copy()
    cases.append(("Panda: guess exactly on the lower limits", ["robot", "redundant", "edge"],
                  case_input("space", panda, fk("space", panda, q), g, options(seed=5100)),
                  {"success": True}))

    # --- unreachable targets ---
    for k in range(8):
        q = sample_q(rng, ur5["lo"], ur5["hi"])
        T = fk("space", ur5, q)
        T[:3, 3] = T[:3, 3] / np.linalg.norm(T[:3, 3]) * rng.uniform(2.0, 10.0)
        cases.append(("UR5: target beyond the reach (2–10 m)", ["robot", "unreachable"],
                      case_input("space", ur5, T, mid(ur5["lo"], ur5["hi"]),
                                 options(ITER_UNREACHABLE, seed=6000 + k)),
                      {"success": False}))
    for k in range(6):
        q = sample_q(rng, panda["lo"], panda["hi"])
        T = fk("space", panda, q)
        T[:3, 3] = np.array([1.5 + 0.3 * k, 0.0, 0.5])
        cases.append(("Panda: target beyond the reach", ["robot", "redundant", "unreachable"],
                      case_input("space", panda, T, mid(panda["lo"], panda["hi"]),
                                 options(ITER_UNREACHABLE, seed=6100 + k)),
                      {"success": False}))
    # A planar 3R arm cannot tilt its tool out of the plane.
    planar = dict(M=mr.RpToTrans(np.eye(3), np.array([3.0, 0.0, 0.0])),
                  S=np.array([[0, 0, 1, 0, 0, 0], [0, 0, 1, 0, -1, 0], [0, 0, 1, 0, -2, 0]],
                             dtype=float).T,
                  lo=np.full(3, -math.pi), hi=np.full(3, math.pi))
    for k in range(4):
        T = mr.RpToTrans(mr.MatrixExp3(mr.VecToso3(np.array([0.3 + 0.2 * k, 0.0, 0.0]))),
                         np.array([1.5, 0.5, 0.0]))
        cases.append(("planar 3R: tool tilted out of the plane", ["random", "unreachable"],
                      case_input("space", planar, T, np.zeros(3), options(ITER_UNREACHABLE, seed=6200 + k)),
                      {"success": False}))
    # Reachable only with a joint outside its (narrowed) limits.
    lo = ur5["lo"].copy()
    hi = ur5["hi"].copy()
    lo[1], hi[1] = -0.2, 0.2
    for k in range(4):
        q = sample_q(rng, ur5["lo"], ur5["hi"])
        q[1] = 1.2 + 0.3 * k
        cases.append(("UR5 with shoulder limited to ±0.2: target needs shoulder ≈ 1.2–2.1",
                      ["robot", "unreachable"],
                      case_input("space", ur5, fk("space", ur5, q), np.zeros(6),
                                 options(ITER_UNREACHABLE, seed=6300 + k), lo=lo, hi=hi),
                      {"success": False}))

    # --- bad input ---
    q = sample_q(rng, ur5["lo"], ur5["hi"])
    T = fk("space", ur5, q)
    g = np.zeros(6)

    def bad(comment, inp, cat):
        cases.append((comment, ["error"], inp, cat))

    base = lambda **kw: case_input("space", ur5, kw.get("T", T), kw.get("g", g),
                                   kw.get("opts", options(100)), kw.get("lo"), kw.get("hi"))
    lo2 = ur5["lo"].copy()
    lo2[2] = 4.0
    bad("lower > upper", base(lo=lo2), "invalid_argument")
    lo3 = list(lim_json(ur5["lo"]))
    lo3[0] = "NaN"
    inp = base()
    inp["lower"] = lo3
    bad("NaN lower limit", inp, "invalid_argument")
    inp = base()
    inp["T"][0][3] = "NaN"
    bad("NaN in the target", inp, "invalid_argument")
    inp = base()
    inp["T"][1][1] = "Infinity"
    bad("infinity in the target", inp, "invalid_argument")
    inp = base()
    inp["thetalist0"][3] = "NaN"
    bad("NaN in the guess", inp, "invalid_argument")
    Ts = T.copy()
    Ts[:3, :3] *= 1.01
    bad("target rotation scaled by 1.01 (not rigid)", base(T=Ts), "invalid_argument")
    Tm = T.copy()
    Tm[:3, 0] *= -1
    bad("target with a reflection (det R = -1)", base(T=Tm), "invalid_argument")
    Tb = T.copy()
    Tb[3, 3] = 2.0
    bad("target bottom row [0 0 0 2]", base(T=Tb), "invalid_argument")
    go = np.zeros(6)
    go[2] = 3.5
    bad("guess outside the limits (elbow 3.5 > π)", base(g=go), "invalid_argument")
    bad("tolerance 0", base(opts=options(100, tolerance={"components": 0.0})), "invalid_argument")
    bad("negative eomg", base(opts=options(100, tolerance={"eomg": -1e-3, "ev": 1e-3})),
        "invalid_argument")
    inp = base()
    del inp["options"]["max_iterations"]
    bad("neither an iteration cap nor a time budget", inp, "invalid_argument")
    inp = base()
    inp["lower"] = inp["lower"][:5]
    bad("lower has 5 entries for 6 joints", inp, "dimension_mismatch")
    inp = base()
    inp["thetalist0"] = inp["thetalist0"][:5]
    bad("guess has 5 entries for 6 joints", inp, "dimension_mismatch")
    inp = base()
    inp["Slist"] = inp["Slist"][:5]
    bad("Slist with 5 rows", inp, "dimension_mismatch")

    out_cases = []
    for i, (comment, flags, inp, exp) in enumerate(cases, start=1):
        c = {"id": i, "comment": comment, "flags": flags, "input": inp}
        if isinstance(exp, str):
            c["expected_error"] = exp
        else:
            c["expected"] = exp
        out_cases.append(c)
    doc_head = {
        "format": 1,
        "kind": "ik_properties",
        "function": "IKSolver",
        "source": {"name": "modern_robotics", "version": importlib.metadata.version("modern_robotics"),
                   "numpy": np.__version__, "generator": "conformance/ik/generate_ik.py",
                   "generator_sha256": hashlib.sha256(Path(__file__).read_bytes()).hexdigest()},
    }
    lines = ["{"]
    for k, v in doc_head.items():
        lines.append(f" {json.dumps(k)}: {json.dumps(v, allow_nan=False)},")
    body = [json.dumps(c, allow_nan=False, separators=(",", ":"), ensure_ascii=False)
            for c in out_cases]
    lines.append(' "cases": [\n  ' + ",\n  ".join(body) + "\n ]")
    lines.append("}")
    Path(args.out).parent.mkdir(parents=True, exist_ok=True)
    Path(args.out).write_text("\n".join(lines) + "\n", encoding="utf-8")
    counts = {}
    for c in out_cases:
        for f in c["flags"]:
            counts[f] = counts.get(f, 0) + 1
    print(f"{args.out}: {len(out_cases)} cases {counts}")


if __name__ == "__main__":
    main()
