"""What the interleaved benchmark drivers share (bench/driver.py, bench/ik/driver.py).

* `LineWorker`: a persistent worker process pinned to one CPU that speaks a line protocol on
  stdin/stdout; a reader thread turns its stdout into a queue of lines, so that every wait
  for a line times out instead of hanging;
* `machine`: the CPU model and reported frequency of the pinned CPU, the load, the kernel
  and compiler versions;
* `cpu_times` / `others_busy`: how busy the CPUs other than the pinned one were while timing
  (work there shares the caches and memory bandwidth; the load average does not show it);
* `wait_for_quiet`: wait for the 1-minute load average to settle under a threshold.
"""
import os
import platform
import queue
import shlex
import subprocess
import sys
import threading
import time


class WorkerError(RuntimeError):
    """A worker failed its checks, died, or answered out of protocol."""


class LineWorker:
    """One persistent worker process `cmd`, pinned to `cpu` (None: not pinned)."""

    def __init__(self, family, cmd, cpu, env):
        self.family = family
        self.cmd = cmd
        pin = (lambda: os.sched_setaffinity(0, {cpu})) if cpu is not None else None
        try:
            self.proc = subprocess.Popen(cmd, stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                                         text=True, bufsize=1, env=env, preexec_fn=pin)
        except OSError as e:
            raise WorkerError(f"{family} worker ({shlex.join(cmd)}): {e}") from None
        self.lines = queue.Queue()
        threading.Thread(target=self._read, daemon=True).start()

    def _read(self):
        for line in self.proc.stdout:
            self.lines.put(line)
        self.lines.put("")

    def line(self, timeout, what):
        """The next line ("" at the end of the output); stops the worker after `timeout` s."""
        try:
            return self.lines.get(timeout=timeout)
        except queue.Empty:
            self.proc.kill()
            raise WorkerError(f"{self.family} worker did not answer within {timeout} s "
                              f"({what}); stopped it") from None

    def request(self, line, timeout):
        """Sends `line`, returns the stripped reply; a dead worker is a WorkerError."""
        try:
            self.proc.stdin.write(line + "\n")
            self.proc.stdin.flush()
        except OSError as e:
            raise WorkerError(f"{self.family} worker: cannot send '{line}': {e}") from None
        reply = self.line(timeout, f"on '{line}'").strip()
        if not reply:
            raise WorkerError(f"{self.family} worker died on '{line}'")
        return reply

    def close(self):
        try:
            self.proc.stdin.write("quit\n")
            self.proc.stdin.flush()
        except OSError:
            pass
        try:
            self.proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            self.proc.wait()


def first_line(cmd):
    """The first line a command prints (its version), or None."""
    try:
        out = subprocess.run(cmd, capture_output=True, text=True, timeout=20)
        return (out.stdout or out.stderr).strip().splitlines()[0]
    except (OSError, IndexError, subprocess.TimeoutExpired):
        return None


def machine(cpu):
    """The CPU model and reported frequency of CPU `cpu`, the load, kernel, rustc and g++."""
    info = {"cpu_model": None, "cpu_mhz": None, "cpus": os.cpu_count(), "pinned_cpu": cpu,
            "kernel": platform.release(), "load_1min_start": os.getloadavg()[0]}
    try:
        with open("/proc/cpuinfo") as f:
            blocks = f.read().strip().split("\n\n")
        for b in blocks:
            kv = {k.strip(): v.strip() for k, _, v in (ln.partition(":") for ln in b.splitlines())}
            if cpu is None or kv.get("processor") == str(cpu):
                info["cpu_model"] = kv.get("model name")
                info["cpu_mhz"] = float(kv["cpu MHz"]) if "cpu MHz" in kv else None
                break
    except OSError:
        pass
    freq = f"/sys/devices/system/cpu/cpu{cpu if cpu is not None else 0}/cpufreq/scaling_cur_freq"
    if os.path.exists(freq):
        with open(freq) as f:
            info["cpu_scaling_cur_khz"] = int(f.read().strip())
    info["rustc"] = first_line(["rustc", "--version"])
    info["cxx"] = first_line([os.environ.get("CXX", "g++"), "--version"])
    return info


def cpu_times():
    """{cpu: (busy, total)} jiffies of every CPU, from /proc/stat (None where unreadable)."""
    try:
        with open("/proc/stat") as f:
            lines = [ln.split() for ln in f if ln.startswith("cpu") and ln[3].isdigit()]
    except OSError:
        return None
    out = {}
    for f in lines:
        v = [int(x) for x in f[1:]]
        idle = v[3] + (v[4] if len(v) > 4 else 0)  # idle + iowait
        out[int(f[0][3:])] = (sum(v[:8]) - idle, sum(v[:8]))
    return out


def others_busy(before, after, pinned):
    """Percent busy of the CPUs other than the pinned one between two cpu_times() readings."""
    if not before or not after:
        return None
    busy = total = 0
    for cpu, (b1, t1) in after.items():
        if cpu == pinned or cpu not in before:
            continue
        b0, t0 = before[cpu]
        busy += b1 - b0
        total += t1 - t0
    return round(100.0 * busy / total, 1) if total else None


def wait_for_quiet(name, max_load, settle):
    """True when the 1-minute load average is (or falls within `settle` s) under max_load;
    else says why on stderr and returns False. `name` prefixes the messages."""
    t0 = time.monotonic()
    load = os.getloadavg()[0]
    while load > max_load and time.monotonic() - t0 < settle:
        print(f"{name}: the 1-minute load average is {load:.2f}, above {max_load:g}; "
              f"waiting for it to settle (up to {settle:.0f} s)", flush=True)
        time.sleep(min(15.0, max(1.0, settle - (time.monotonic() - t0))))
        load = os.getloadavg()[0]
    if load > max_load:
        print(f"{name}: refusing to time: the 1-minute load average is {load:.2f}, above "
              f"{max_load:g}; other work would be measured too. Wait for a quiet machine, or "
              "set MR_BENCH_MAX_LOAD higher (the numbers will then be noisy).", file=sys.stderr)
        return False
    return True
