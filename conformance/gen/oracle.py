"""The reference evaluated under every kernel of ``kernels.kernel_envs()`` at once.

Each kernel is a worker process (``python -m conformance.gen.oracle``) started with that
kernel's environment; the parent sends it (function, JSON inputs) and reads back what the
pinned reference returned or raised. :func:`evaluate` asks every worker and returns their
answers, canonical first; answers are cached per (function, inputs), since a case is often
looked at more than once (classified, then recorded).

Protocol on the worker's stdin/stdout: a 4-byte little-endian length, then a pickle; the
request is ``(fn, inputs)``, the answer ``("ok", outputs)`` or ``("raised", "Type: msg")``.
"""

import atexit
import json
import os
import pickle
import struct
import subprocess
import sys

from .common import ROOT


def _write(stream, obj):
    data = pickle.dumps(obj, protocol=pickle.HIGHEST_PROTOCOL)
    stream.write(struct.pack("<I", len(data)) + data)
    stream.flush()


def _read(stream):
    head = stream.read(4)
    if len(head) < 4:
        raise EOFError("the reference worker stopped")
    (size,) = struct.unpack("<I", head)
    return pickle.loads(stream.read(size))


class _Worker:
    def __init__(self, name, env):
        self.name = name
        full = dict(os.environ)
        full.update(env)
        self.proc = subprocess.Popen([sys.executable, "-m", "conformance.gen.oracle"],
                                     cwd=str(ROOT), env=full, stdin=subprocess.PIPE,
                                     stdout=subprocess.PIPE)

    def send(self, request):
        _write(self.proc.stdin, request)

    def receive(self):
        return _read(self.proc.stdout)

    def close(self):
        if self.proc.poll() is None:
            self.proc.stdin.close()
            self.proc.wait(timeout=30)


_WORKERS = []
_CACHE = {}


def workers():
    if not _WORKERS:
        from .kernels import kernel_envs  # noqa: PLC0415
        _WORKERS.extend(_Worker(name, env) for name, env in kernel_envs())
        atexit.register(lambda: [w.close() for w in _WORKERS])
    return _WORKERS


def kernel_names():
    return [w.name for w in workers()]


def evaluate(fn, inputs):
    """[(status, value)] of the reference on inputs under every kernel, canonical first."""
    key = (fn, json.dumps(inputs, sort_keys=True))
    if key not in _CACHE:
        ws = workers()
        for w in ws:
            w.send((fn, inputs))
        _CACHE[key] = [w.receive() for w in ws]
    return _CACHE[key]


def _serve():
    from .reference import call_ref_here  # noqa: PLC0415
    out = sys.stdout.buffer
    sys.stdout = sys.stderr  # nothing but answers on the protocol stream
    while True:
        try:
            fn, inputs = _read(sys.stdin.buffer)
        except EOFError:
            return
        try:
            answer = ("ok", call_ref_here(fn, inputs))
        except Exception as e:  # noqa: BLE001 - whatever the reference raises is an answer
            answer = ("raised", f"{type(e).__name__}: {e}")
        _write(out, answer)


if __name__ == "__main__":
    _serve()
