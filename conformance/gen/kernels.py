"""The arithmetic the reference runs on, pinned: which OpenBLAS kernel, which numpy SIMD
loops and which glibc libm variant evaluate it, so that the fixtures come out the same on
every x86-64 processor.

The reference's answer for a given input depends on the machine through three libraries
that pick their code by CPU at load time: OpenBLAS (``np.dot``/``@``: a different GEMM/DOT
kernel sums in a different order, with or without FMA), numpy's dispatched SIMD loops
(reductions, ``sin``/``cos``/``exp``) and glibc's libm (FMA variants of ``sin``, ``cos``,
``acos``…). Each of them can be told which code to use through the environment, before the
process starts:

* ``OPENBLAS_CORETYPE``: the kernel (``OPENBLAS_NUM_THREADS=1``: one thread, one order);
* ``NPY_DISABLE_CPU_FEATURES``: numpy's dispatch targets to leave unused;
* ``GLIBC_TUNABLES=glibc.cpu.hwcaps=-AVX,-AVX2,-FMA,...``: libm's SSE2 code.

The generator evaluates the reference only in worker processes, one per entry of the fixed
list ``_X86_KERNELS`` (``kernel_envs``, ``oracle``): the first, the canonical one (the SSE3
kernel every x86-64 processor runs, numpy's baseline loops, libm's SSE2 code), gives every
value written to a file; the others are evaluated beside it, and a case is kept only if it is classified the
same under each of them (``suite``). The set is fixed, not "this machine's default", so the
decisions are the same on every processor that can run all of them (every x86-64 processor
since 2013: AVX2 and FMA). The generator's own process is pinned to the canonical settings
too (``pin_process``), for the inputs it computes with numpy.
"""

import functools
import json
import os
import platform
import subprocess
import sys

# libm's CPU-specific variants off (glibc >= 2.33 spelling; glibc ignores names it lacks).
_LIBM_SSE2 = "glibc.cpu.hwcaps=-AVX,-AVX2,-FMA,-FMA4,-AVX512F,-AVX512DQ,-AVX512VL,-AVX512BW"
_ONE_THREAD = {"OPENBLAS_NUM_THREADS": "1", "OMP_NUM_THREADS": "1", "MKL_NUM_THREADS": "1"}

# (name, OpenBLAS core type, numpy dispatch targets left on, libm's own choice?, CPU
# features the kernel needs). The first entry is the canonical one.
_X86_KERNELS = [
    ("prescott-baseline", "Prescott", (), False, ()),
    ("sandybridge-baseline", "Sandybridge", (), False, ("AVX",)),
    ("haswell-v3", "Haswell", ("X86_V3", "AVX", "F16C", "FMA3", "AVX2"), True,
     ("AVX2", "FMA3")),
]


def is_x86():
    return platform.machine().lower() in ("x86_64", "amd64")


@functools.lru_cache(maxsize=None)
def cpu():
    """(numpy dispatch targets this CPU supports, every CPU feature numpy sees), read in a
    child process with nothing disabled (in a pinned process numpy reports disabled
    features as absent)."""
    code = ("import json; from numpy._core import _multiarray_umath as m; "
            "f = m.__cpu_features__; "
            "print(json.dumps([[d for d in m.__cpu_dispatch__ if f.get(d)], "
            "[k for k, v in f.items() if v]]))")
    env = dict(os.environ, NPY_DISABLE_CPU_FEATURES="")
    out = subprocess.run([sys.executable, "-c", code], env=env, check=True,
                         capture_output=True, text=True).stdout
    dispatch, features = json.loads(out)
    return tuple(dispatch), frozenset(features)


def _npy_disable(keep=()):
    return " ".join(d for d in cpu()[0] if d not in keep)


def canonical_env():
    """The canonical settings: the SSE3 kernel, numpy's baseline loops, libm's SSE2 code."""
    if not is_x86():
        return dict(_ONE_THREAD)
    return {"OPENBLAS_CORETYPE": "Prescott", **_ONE_THREAD,
            "NPY_DISABLE_CPU_FEATURES": _npy_disable(), "GLIBC_TUNABLES": _LIBM_SSE2}


def kernel_envs():
    """[(name, environment)] of the worker processes, canonical first. A kernel this CPU
    cannot run is left out, with a note on stderr (the case set may then differ from the
    committed one). Off x86-64 there is one worker, with the architecture's defaults: the
    values agree with x86-64's to rounding; the case set is not checked there."""
    if not is_x86():
        return [("native", dict(_ONE_THREAD))]
    features = cpu()[1]
    out = []
    for name, core, keep, libm_own, needs in _X86_KERNELS:
        missing = [f for f in needs if f not in features]
        if missing:
            print(f"conformance.gen: this CPU lacks {', '.join(missing)}: the {name} kernel "
                  "is not evaluated, so the case set may differ from the committed one",
                  file=sys.stderr)
            continue
        out.append((name, {"OPENBLAS_CORETYPE": core, **_ONE_THREAD,
                           "NPY_DISABLE_CPU_FEATURES": _npy_disable(keep),
                           "GLIBC_TUNABLES": "" if libm_own else _LIBM_SSE2}))
    return out


PIN_MARK = "MR_GEN_PINNED"


def pin_process(argv):
    """Re-executes this process (``python -m conformance.gen ...``) with the canonical
    settings for every variable the caller has not set, once. A caller who sets one keeps
    it (``OPENBLAS_CORETYPE=Haswell``; ``NPY_DISABLE_CPU_FEATURES=`` for "disable none"):
    that is how ``make test-fixtures`` regenerates under other arithmetic. The reference
    itself always runs in the workers of kernel_envs(), whatever this process runs on."""
    if os.environ.get(PIN_MARK) == "1":
        return
    env = dict(os.environ)
    env[PIN_MARK] = "1"
    for k, v in canonical_env().items():
        env.setdefault(k, v)
    sys.stdout.flush()
    sys.stderr.flush()
    os.execve(sys.executable, [sys.executable] + argv, env)
