"""make aik-bench-profile: where the time of each native all-solutions call goes, counted in
instructions (valgrind's callgrind), since this VM exposes no hardware counters to perf.

For each robot and native contestant, the worker (the same binaries as make bench-aik) runs
under callgrind twice: one pass and 1 + PASSES passes over the first N poses. The
difference of the two programs' instruction totals over PASSES·N is the instructions per
call (start-up, reading the poses and the first pass cancel). The larger run's functions,
by exclusive instruction count (libm's included), give the breakdown per call. Writes
build/bench/aik-profile.md (and prints it).
"""
import argparse
import os
import re
import subprocess
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
WORKERS = {"rust_aik": "target/release/mr_bench_aik", "rust_ikgeo": "target/release/mr_bench_aik",
           "cpp_aik": "build/bench/aik/bench_aik", "capi_aik": "build/bench/aik/bench_aik_capi"}


def callgrind(binary, targets, contestant, passes, n, out):
    cmds = "".join(f"run {contestant} 0 {n} -\n" for _ in range(passes)) + "quit\n"
    env = dict(os.environ, MR_AIK_CONTESTANTS=contestant)
    subprocess.run(["valgrind", "--tool=callgrind", f"--callgrind-out-file={out}",
                    os.path.join(ROOT, binary), "--worker", targets], input=cmds, text=True,
                   env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=True)
    text = subprocess.run(["callgrind_annotate", "--threshold=99", out], capture_output=True,
                          text=True, check=True).stdout
    total = int(re.search(r"([\d,]+) \(100.0%\)\s+PROGRAM TOTALS", text).group(1).replace(",", ""))
    funcs = {}
    for m in re.finditer(r"^\s*([\d,]+) \(\s*[\d.]+%\)\s+(\S.*)$", text, re.M):
        name = m.group(2)
        if "PROGRAM TOTALS" in name:
            continue
        name = re.sub(r"\s*\[.*\]$", "", name).split(":", 1)[-1]
        funcs[name] = funcs.get(name, 0) + int(m.group(1).replace(",", ""))
    return total, funcs


def short(name, width=70):
    name = name.replace("(anonymous namespace)", "{anon}")
    name = re.sub(r"\(.*\)", "()", name)
    return name if len(name) <= width else name[:width - 1] + "…"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--dir", default=os.path.join(ROOT, "build", "bench", "aik"),
                    help="where targets_<robot>.txt are")
    ap.add_argument("--robots", nargs="+", default=["UR5", "PUMA560"])
    ap.add_argument("--poses", type=int, default=200)
    ap.add_argument("--passes", type=int, default=5)
    ap.add_argument("--top", type=int, default=14)
    ap.add_argument("--out", default=os.path.join(ROOT, "build", "bench", "aik-profile.md"))
    args = ap.parse_args()
    md = ["# Where the all-solutions call spends its instructions (make aik-bench-profile)", "",
          f"callgrind, {args.poses} poses × {args.passes} passes per contestant (the difference "
          "to a one-pass run, per call); the functions by exclusive instructions per call in "
          "the difference of the two runs (inlined code counts in its caller; libm's sincos "
          "appears twice, its two source files). The binaries are make "
          "bench-aik's.", ""]
    with tempfile.TemporaryDirectory() as tmp:
        for robot in args.robots:
            targets = os.path.join(args.dir, f"targets_{robot}.txt")
            md += [f"## {robot}", "", "| contestant | instructions per call |", "|---|---:|"]
            details = []
            for c, binary in WORKERS.items():
                if not os.path.exists(os.path.join(ROOT, binary)):
                    continue
                t1, f1 = callgrind(binary, targets, c, 1, args.poses, os.path.join(tmp, "a"))
                t2, funcs = callgrind(binary, targets, c, 1 + args.passes, args.poses,
                                      os.path.join(tmp, "b"))
                per = (t2 - t1) / (args.passes * args.poses)
                md.append(f"| `{c}` | {per:,.0f} |")
                calls = args.passes * args.poses
                diff = sorted(((ir - f1.get(name, 0), name) for name, ir in funcs.items()),
                              reverse=True)
                rows = [f"| {short(name)} | {ir / calls:,.0f} |" for ir, name in diff[:args.top]]
                details += [f"`{c}` on the {robot}, top functions:", "",
                            "| function | instructions per call |", "|---|---:|"] + rows + [""]
            md += [""] + details
    text = "\n".join(md) + "\n"
    os.makedirs(os.path.dirname(args.out), exist_ok=True)
    with open(args.out, "w") as f:
        f.write(text)
    print(text)


if __name__ == "__main__":
    main()
