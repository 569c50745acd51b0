"""Calling the pinned reference (modern_robotics 1.1.1) on a case's JSON inputs."""

import contextlib
import inspect
import io

import numpy as np

import modern_robotics as mr
import modern_robotics.core as mrcore

from .common import FUNCTIONS, INT_PARAMS, OUTPUT_KEYS, SCALAR_PARAMS, TRAJ_PARAMS
from .jsonio import encode_nonfinite, jsonable
from .oracle import evaluate


SIGNATURES = {name: list(inspect.signature(getattr(mrcore, name)).parameters)
              for name in FUNCTIONS}


def to_ref(name, value, inputs):
    if name in INT_PARAMS:
        return int(value)
    if name in SCALAR_PARAMS:
        return float(value)
    if name in TRAJ_PARAMS and value == []:
        screws = inputs.get("Slist", inputs.get("Blist"))
        return np.zeros((0, len(screws[0])))
    if name == "Ftipmat" and value == []:
        return np.zeros((0, 6))
    return np.array(value, dtype=float)


def outputs(fn, out):
    keys = OUTPUT_KEYS.get(fn, ("result",))
    if len(keys) == 1:
        return {"result": jsonable(out)}
    return {k: jsonable(v) for k, v in zip(keys, out)}


def call_ref_here(fn, inputs):
    """Run the reference in this process on the JSON inputs; the expected-style dict. Only
    the oracle's workers call it: their arithmetic is pinned (kernels.py)."""
    args = [to_ref(p, inputs[p], inputs) for p in SIGNATURES[fn]]
    with contextlib.redirect_stdout(io.StringIO()), np.errstate(all="ignore"):
        out = getattr(mr, fn)(*args)
    return outputs(fn, out)


class ReferenceRaised(Exception):
    """The reference raised; the message is its "Type: message"."""


def call_ref(fn, inputs):
    """The reference on the JSON inputs under the canonical kernel (the values written to
    the files); raises ReferenceRaised where it raised."""
    status, value = evaluate(fn, inputs)[0]
    if status == "raised":
        raise ReferenceRaised(value)
    return value


def call_ref_all(fn, inputs):
    """The reference under every kernel, canonical first: a list of outputs, None where it
    raised."""
    return [value if status == "ok" else None for status, value in evaluate(fn, inputs)]


def call_ref_recorded(fn, inputs):
    """What the reference returns or raises under the canonical kernel, encoded for
    reference_output."""
    status, value = evaluate(fn, inputs)[0]
    if status == "raised":
        return {"raised": value}
    return encode_nonfinite(value)
