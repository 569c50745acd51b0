#!/usr/bin/env python3
"""Turn the interleaved driver's results into build/bench/compare.{json,md,svg}.

Input: bench/driver.py's results JSON (every block of every contestant, per row the column
medians and the statistics of the per-round ratios, the machine and the method).

Outputs (in --out-dir):
  compare.json        {"robot": "UR5", "machine": {..}, "method": {..}, "functions":
                       {"<Function>": {"rust_ns", "cpp_ns", "capi_ns", "python_ns",
                       "pinocchio_ns", ["python_rs_ns"], "spread", "cycles",
                       "instructions", "ratios"}}} (null where not applicable or not
                       measured; python_rs_ns only when modern_robotics_rs was timed)
  compare-panda.json  the same for the Panda
  compare-model-<robot>.json  the reusable models ({"rust_model_ns", "cpp_model_ns",
                      "capi_model_ns", "pinocchio_ns", "spread", "cycles", "ratios"})
  compare.md          the machine first, then per robot the table and the targets, each
                      judged on the median of the interleaved per-round ratios
  compare.svg         time per call per function and backend, one panel per robot, log
                      scale (needs matplotlib; skipped with a note without it)
"""
import argparse
import json
import math
import os
import sys

FUNCTIONS = ("MatrixExp6", "MatrixLog6", "FKinSpace", "JacobianSpace", "IKinSpace",
             "InverseDynamics", "MassMatrix", "ForwardDynamics")
# The derivative rows (docs/SPEC.md section 10): their own table, with every column.
DERIVATIVES = ("InverseDynamicsDerivatives", "ForwardDynamicsDerivatives")
DERIV_COLUMNS = ("rust", "rust_model", "capi", "capi_model", "cpp", "cpp_model", "pinocchio",
                 "python", "python_rs", "rust_model_fd")
DERIV_RATIOS = ("rust_model/pinocchio", "rust/pinocchio", "cpp/rust", "cpp_model/rust_model",
                "capi/rust", "capi_model/rust_model", "python/python_rs",
                "rust_model_fd/rust_model")
COLUMNS = ("rust", "cpp", "capi", "python", "pinocchio")  # the keys compare.json always has
OPTIONAL = ("python_rs",)                                 # present when measured
MODEL_COLUMNS = ("rust_model", "cpp_model", "capi_model")
MODEL_FUNCTIONS = ("FKinSpace", "JacobianSpace", "InverseDynamics", "MassMatrix",
                   "ForwardDynamics")
PIN_EQUIV = {
    "MatrixExp6": "exp6",
    "MatrixLog6": "log6",
    "FKinSpace": "forwardKinematics + updateFramePlacement",
    "JacobianSpace": "computeJointJacobians",
    "IKinSpace": None,
    "InverseDynamics": "rnea",
    "MassMatrix": "crba",
    "ForwardDynamics": "aba",
    "InverseDynamicsDerivatives": "computeRNEADerivatives",
    "ForwardDynamicsDerivatives": "computeABADerivatives",
}
# Targets: (functions, ratio, limit[, ">=" for a floor, robots it holds on (default every
# robot)]). Judged on the median of the per-round ratios of one interleaved run.
_DYN = ("FKinSpace", "JacobianSpace", "InverseDynamics", "MassMatrix", "ForwardDynamics")
TARGETS = (
    (("FKinSpace", "JacobianSpace"), "rust_model/pinocchio", 0.7),
    (("InverseDynamics",), "rust_model/pinocchio", 0.8),
    (("MassMatrix", "ForwardDynamics"), "rust_model/pinocchio", 0.9),
    (("FKinSpace", "JacobianSpace"), "cpp_model/pinocchio", 0.7),
    (("InverseDynamics",), "cpp_model/pinocchio", 0.8),
    (("MassMatrix", "ForwardDynamics"), "cpp_model/pinocchio", 0.9),
    (_DYN, "rust/pinocchio", 1.2),
    (FUNCTIONS, "cpp/rust", 1.25),
    (MODEL_FUNCTIONS, "cpp_model/rust_model", 1.25),
    (FUNCTIONS, "capi/rust", 1.1),
    (MODEL_FUNCTIONS, "capi_model/rust_model", 1.1),
    (DERIVATIVES, "rust_model/pinocchio", 0.8),
    (DERIVATIVES, "rust/pinocchio", 1.2),
    (DERIVATIVES, "cpp/rust", 1.25),
    (DERIVATIVES, "cpp_model/rust_model", 1.25),
    (DERIVATIVES, "capi/rust", 1.1),
    (DERIVATIVES, "capi_model/rust_model", 1.1),
    (DERIVATIVES, "python/python_rs", 100, ">="),
    (DERIVATIVES, "rust_model_fd/rust_model", 3, ">=", ("Panda",)),
)
# Backends in the picture, in order, with their labels.
PLOT = (("rust", "Rust"), ("rust_model", "Rust Model"), ("capi", "C ABI"),
        ("capi_model", "C ABI model"), ("cpp", "C++"), ("cpp_model", "C++ Model"),
        ("pinocchio", "Pinocchio"), ("python", "Python reference"),
        ("python_rs", "Python (Rust)"), ("rust_model_fd", "Rust Model, own FD"))


def fmt_ns(ns):
    if ns is None:
        return "—"
    if ns < 1e3:
        return f"{ns:.0f} ns"
    if ns < 1e6:
        return f"{ns / 1e3:.2f} µs"
    if ns < 1e9:
        return f"{ns / 1e6:.2f} ms"
    return f"{ns / 1e9:.2f} s"


def fmt_ratio(st, spread=True):
    if not st or st.get("median") is None:
        return "—"
    m = st["median"]
    if m >= 100:
        return f"{m:,.0f}×"
    digits = ".2f" if m >= 0.1 else ".3g"
    text = f"{m:{digits}}×"
    if spread and st.get("q1") is not None:
        text += f" ({st['q1']:{digits}}–{st['q3']:{digits}})"
    return text


def robots_of(results):
    names = []
    for row in results["rows"]:
        r = row.split("/", 1)[0]
        if r not in names:
            names.append(r)
    return names


def function_entry(row, cols):
    """The compare.json entry of one row for the given columns."""
    c = row["columns"] if row else {}
    out = {f"{k}_ns": c.get(k, {}).get("ns") for k in cols}
    out["spread"] = {k: {"q1_ns": c[k]["q1_ns"], "q3_ns": c[k]["q3_ns"]} for k in cols if k in c}
    out["cycles"] = {k: c[k]["cycles"] for k in cols if k in c}
    out["instructions"] = {k: c[k]["instructions"] for k in cols if k in c}
    out["ratios"] = {}
    for name, st in (row or {}).get("ratios", {}).items():
        a, b = name.split("/")
        if a in cols and b in cols:
            out["ratios"][name] = {k: st[k] for k in ("median", "q1", "q3", "iqr_rel", "rounds")}
    if row and "cycle_ratios" in row:
        out["cycle_ratios"] = row["cycle_ratios"]
    return out


def machine_lines(res):
    m, meth = res["machine"], res["method"]
    w = m.get("workers", {})
    pin = w.get("pinocchio", {}).get("pinocchio")
    py = w.get("python", {})
    freq = f"{m['cpu_mhz']:.0f} MHz reported" if m.get("cpu_mhz") else "frequency not reported"
    lines = [
        f"**CPU: {m.get('cpu_model') or 'unknown'}** ({freq}; {m.get('cpus')} CPUs, every "
        f"worker pinned to CPU {m.get('pinned_cpu')}); kernel {m.get('kernel')}; 1-minute load "
        f"{m.get('load_1min_start', 0):.2f} at the start, {m.get('load_1min_end', 0):.2f} at the end "
        f"(threshold {meth.get('max_load')}); the other CPUs "
        + (f"{m['other_cpus_busy_pct']:.1f} % busy while timing."
           if m.get("other_cpus_busy_pct") is not None else "not read."),
        "",
        f"Toolchain: {m.get('rustc')}; {m.get('cxx')}; Python {m.get('python')}, numpy "
        f"{py.get('numpy', m.get('numpy'))}, modern_robotics {py.get('modern_robotics', '?')}; "
        f"Pinocchio {pin or '?'}; modern_robotics_rs {py.get('modern_robotics_rs', 'absent')}.",
        "",
        f"Method: {meth['schedule']}, {meth['rounds']} rounds{' (quick)' if meth.get('quick') else ''} "
        f"in {meth.get('segments', 1)} segment(s) of fresh worker processes, "
        f"blocks of about {meth['block_ms']:g} ms per contestant, {meth['timed_seconds']:.0f} s "
        f"timed. Clock: {meth['clock']}. Hardware counters: {meth['counters']}.",
        "",
        f"**Targets are judged on {meth['judged_on']}.** A time below is the median of a "
        "column's blocks; a ratio a/b is the median over the rounds of (a's block)/(b's block) "
        "in the same round, with its quartiles in brackets. Below 1, a is faster.",
        "",
    ]
    return lines


def table(robot, res):
    rows = res["rows"]
    have_rs = any("python_rs" in r["columns"] for r in rows.values())
    ratio_cols = ["rust/pinocchio", "cpp/rust", "capi/rust", "python/rust"]
    if have_rs:
        ratio_cols += ["python_rs/rust", "python/python_rs"]
    cols = ["rust", "cpp", "capi", "pinocchio", "python"] + (["python_rs"] if have_rs else [])
    lines = [f"### {robot}: reference-shaped functions", "",
             "| function | " + " | ".join(cols) + " | " + " | ".join(ratio_cols) + " |",
             "|---|" + "---:|" * (len(cols) + len(ratio_cols))]
    for f in FUNCTIONS:
        r = rows.get(f"{robot}/{f}")
        if r is None:
            continue
        c, q = r["columns"], r["ratios"]
        lines.append("| " + " | ".join([f] + [fmt_ns(c.get(k, {}).get("ns")) for k in cols] +
                                        [fmt_ratio(q.get(k)) for k in ratio_cols]) + " |")
    lines += ["", f"### {robot}: reusable models", ""]
    mcols = ["rust_model", "cpp_model", "capi_model", "pinocchio"]
    mratio = ["rust_model/pinocchio", "cpp_model/pinocchio", "cpp_model/rust_model",
              "capi_model/rust_model"]
    lines += ["| function | " + " | ".join(mcols) + " | " + " | ".join(mratio) + " |",
              "|---|" + "---:|" * (len(mcols) + len(mratio))]
    for f in MODEL_FUNCTIONS:
        r = rows.get(f"{robot}/{f}")
        if r is None:
            continue
        c, q = r["columns"], r["ratios"]
        lines.append("| " + " | ".join([f] + [fmt_ns(c.get(k, {}).get("ns")) for k in mcols] +
                                        [fmt_ratio(q.get(k)) for k in mratio]) + " |")
    drows = [(f, rows[f"{robot}/{f}"]) for f in DERIVATIVES if f"{robot}/{f}" in rows]
    if drows:
        dcols = [k for k in DERIV_COLUMNS if any(k in r["columns"] for _, r in drows)]
        lines += ["", f"### {robot}: derivatives of the dynamics", "",
                  "InverseDynamicsDerivatives: ∂τ/∂θ, ∂τ/∂θ̇; ForwardDynamicsDerivatives: ∂θ̈/∂θ, "
                  "∂θ̈/∂θ̇, M⁻¹. `python` is the reference's own central differences (2n calls "
                  "of InverseDynamics / ForwardDynamics per differentiated input, M⁻¹ as "
                  "inv(MassMatrix)); `rust_model_fd` is ours over the Rust Model, the same "
                  "recipe (rust_model_fd/rust_model = own FD / analytic).", "",
                  "| function | " + " | ".join(dcols) + " |", "|---|" + "---:|" * len(dcols)]
        for f, r in drows:
            c = r["columns"]
            lines.append("| " + " | ".join([f] + [fmt_ns(c.get(k, {}).get("ns")) for k in dcols]) + " |")
        dratios = [k for k in DERIV_RATIOS if any(k in r["ratios"] for _, r in drows)]
        lines += ["", "| function | " + " | ".join(dratios) + " |", "|---|" + "---:|" * len(dratios)]
        for f, r in drows:
            lines.append("| " + " | ".join([f] + [fmt_ratio(r["ratios"].get(k)) for k in dratios]) + " |")
    cyc = [(f, r["columns"]) for f in FUNCTIONS + DERIVATIVES if (r := rows.get(f"{robot}/{f}"))
           and any(v.get("cycles") is not None for v in r["columns"].values())]
    if cyc:
        lines += ["", f"Cycles / instructions per call ({robot}):", "",
                  "| function | " + " | ".join(k for k, _ in PLOT) + " |",
                  "|---|" + "---:|" * len(PLOT)]
        for f, c in cyc:
            cell = lambda k: (f"{c[k]['cycles']:.0f} / {c[k]['instructions']:.0f}"  # noqa: E731
                              if k in c and c[k].get("cycles") is not None else "—")
            lines.append("| " + " | ".join([f] + [cell(k) for k, _ in PLOT]) + " |")
    wins = {f: r["variant_wins"] for f in FUNCTIONS
            if (r := rows.get(f"{robot}/{f}")) and "variant_wins" in r}
    lines += ["", "Pinocchio equivalents: " + "; ".join(
        f"{f} ↔ {PIN_EQUIV[f] or 'none'}" for f in FUNCTIONS + DERIVATIVES) + ". " +
        ("crba and aba take a convention: each round counts the faster of LOCAL and WORLD "
         "(rounds won: " + "; ".join(f"{f} " + ", ".join(f"{k.split('.')[-1]} {v}"
                                                          for k, v in sorted(w.items()))
                                     for f, w in wins.items()) + ")." if wins else ""), ""]
    return lines


def targets(robot, res):
    rows = res["rows"]
    out = [f"### {robot}: targets", "", "| target | median (quartiles) | verdict |",
           "|---|---:|---|"]
    met = total = 0
    for target in TARGETS:
        funcs, name, limit = target[:3]
        floor = len(target) > 3 and target[3] == ">="
        if len(target) > 4 and robot not in target[4]:
            continue
        sign = "≥" if floor else "≤"
        for f in funcs:
            st = rows.get(f"{robot}/{f}", {}).get("ratios", {}).get(name)
            total += 1
            if st is None:
                out.append(f"| {f}: {name} {sign} {limit}× | — | not measured |")
                continue
            ok = st["median"] >= limit if floor else st["median"] <= limit
            met += ok
            verdict = "met" if ok else "**missed**"
            if st.get("q1") is not None and st["q1"] <= limit <= st["q3"]:
                verdict += " (limit inside the quartiles)"
            out.append(f"| {f}: {name} {sign} {limit}× | {fmt_ratio(st)} | {verdict} |")
    out += ["", f"{met} of {total} targets met on the {robot}.", ""]
    return out


def stability_notes(res):
    notes = []
    for row, r in res["rows"].items():
        for name, st in r["ratios"].items():
            need = st.get("rounds_for_10pct")
            if need is not None and need > st["rounds"]:
                notes.append(f"{row} {name}: quartiles {st['q1']:.3g}–{st['q3']:.3g} "
                             f"(IQR {100 * st['iqr_rel']:.0f} % of the median); about {need} "
                             f"rounds would bring its median's standard error to 3 %")
    if not notes:
        return ["Every ratio's spread is small enough, at this number of rounds, for its median "
                "to repeat within ±10 % (standard error under 3 %).", ""]
    return (["Ratios too spread, at this number of rounds, to repeat within ±10 % "
             "(estimated from the quartiles, assuming independent rounds):", ""] +
            [f"- {n}" for n in notes] + [""])


def plot(res, path):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return "matplotlib is not installed: compare.svg not drawn"
    robots = robots_of(res)
    fig, axes = plt.subplots(len(robots), 1, figsize=(13, 4.8 * len(robots)), squeeze=False)
    present = [(k, lab) for k, lab in PLOT
               if any(k in r["columns"] for r in res["rows"].values())]
    width = 0.85 / max(1, len(present))
    cmap = plt.get_cmap("tab10")
    shown = FUNCTIONS + tuple(f for f in DERIVATIVES
                              if any(r.endswith("/" + f) for r in res["rows"]))
    for ax, robot in zip(axes[:, 0], robots):
        top = 1.0
        for j, (k, lab) in enumerate(present):
            xs, ys, lo, hi = [], [], [], []
            for i, f in enumerate(shown):
                c = res["rows"].get(f"{robot}/{f}", {}).get("columns", {}).get(k)
                if c is None:
                    continue
                xs.append(i - 0.425 + width * (j + 0.5))
                ys.append(c["ns"])
                lo.append(c["ns"] - c["q1_ns"])
                hi.append(c["q3_ns"] - c["ns"])
            if xs:
                top = max(top, max(y + h for y, h in zip(ys, hi)))
                ax.bar(xs, ys, width, label=lab, color=cmap(j % 10), yerr=[lo, hi],
                       error_kw={"elinewidth": 0.8, "capsize": 1.5})
        ax.set_yscale("log")
        ax.set_ylim(top=top * 40)  # room for the legend above the tallest bar
        ax.set_xticks(range(len(shown)))
        ax.set_xticklabels([f.replace("Derivatives", "\nDerivatives") for f in shown], fontsize=8)
        ax.set_ylabel("time per call (ns, log scale)")
        ax.set_title(f"{robot}: median thread CPU time per call (bars: quartiles over rounds)")
        ax.grid(axis="y", which="both", alpha=0.3)
        ax.legend(fontsize=8, ncol=5, loc="upper left")
    m = res["machine"]
    fig.suptitle(f"{m.get('cpu_model')} — {res['method']['schedule']}, "
                 f"{res['method']['rounds']} rounds", fontsize=11)
    fig.tight_layout()
    fig.savefig(path, format="svg")
    plt.close(fig)
    return None


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    bench = os.path.join(os.path.dirname(here), "build", "bench")
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--results", default=os.path.join(bench, "results.json"))
    ap.add_argument("--out-dir", default=bench)
    ap.add_argument("--quiet", action="store_true", help="do not print compare.md")
    args = ap.parse_args()
    with open(args.results) as f:
        res = json.load(f)
    os.makedirs(args.out_dir, exist_ok=True)
    have_rs = any("python_rs" in r["columns"] for r in res["rows"].values())
    cols = COLUMNS + (OPTIONAL if have_rs else ())
    md = ["# Benchmarks: Rust, C++, C ABI, Python, Pinocchio — interleaved", ""]
    md += machine_lines(res)
    bad = []
    for robot in robots_of(res):
        funcs, models = {}, {}
        for f in FUNCTIONS + DERIVATIVES:
            row = res["rows"].get(f"{robot}/{f}")
            if f in DERIVATIVES:
                if row is not None:
                    funcs[f] = function_entry(row, DERIV_COLUMNS)
            else:
                funcs[f] = function_entry(row, cols)
            if f in MODEL_FUNCTIONS:
                models[f] = function_entry(row, MODEL_COLUMNS + ("pinocchio",))
            for k, v in (row or {}).get("columns", {}).items():
                if not (math.isfinite(v["ns"]) and v["ns"] > 0):
                    bad.append((robot, f, k, v["ns"]))
        base = {"robot": robot, "machine": res["machine"], "method": res["method"]}
        name = "compare.json" if robot == "UR5" else f"compare-{robot.lower()}.json"
        with open(os.path.join(args.out_dir, name), "w") as f:
            json.dump(dict(base, functions=funcs), f, indent=2)
            f.write("\n")
        with open(os.path.join(args.out_dir, f"compare-model-{robot.lower()}.json"), "w") as f:
            json.dump(dict(base, functions=models), f, indent=2)
            f.write("\n")
        md += table(robot, res) + targets(robot, res)
    md += ["### Repeatability", ""] + stability_notes(res)
    why = plot(res, os.path.join(args.out_dir, "compare.svg"))
    md.append(f"Picture: {why}." if why else "Picture: `compare.svg` (time per call per function "
              "and backend, one panel per robot, log scale).")
    md.append("")
    text = "\n".join(md)
    with open(os.path.join(args.out_dir, "compare.md"), "w") as f:
        f.write(text)
    if not args.quiet:
        print(text)
    if bad:
        print(f"compare.py: non-positive or non-finite times: {bad}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
