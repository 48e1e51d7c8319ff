"""Per-step wall time and peak memory of this process (bpy-free), for reports and benchmarks.

    meter = StepMeter()
    with meter.step("import", scans=1) as s:
        cloud = read(...)
        s["points"] = len(cloud)          # add any JSON-ready keys while the step runs
    meter.steps   # [{"step": "import", "time_s": 1.2, "cpu_s": 2.1, "peak_rss_mb": 850.0, ...}]

Peak memory is the process's peak resident set size *during the step* (all threads: TBB work
counts). How it is measured (`meter.method`):
- "hwm" (Linux): the kernel's high-water mark VmHWM (/proc/self/status) is reset to the current
  RSS at the start of each step by writing 5 to /proc/self/clear_refs (Linux >= 4.0; harmless:
  it only resets the peak counter), then read at the end. Exact, no overhead.
- "sampling": a thread reads VmRSS every `interval` seconds (when the reset is refused, e.g. in a
  sandbox); a spike shorter than the interval may be missed.
- "lifetime" (no /proc, e.g. macOS, Windows): ru_maxrss, the peak since the process started, so
  a step only shows a peak above all earlier ones. Reported as such.

Nested steps are allowed (the outer peak includes the inner ones). One meter per process at a
time: the peak counter is process-wide. The reset also resets what the kernel reports as the
process's maximum RSS (getrusage ru_maxrss, `/usr/bin/time -v`): after a "hwm" meter ran, those
show only the peak since the last reset. The meter keeps the true one: `process_peak_mb()` and
report()["process_peak_rss_mb"] (the largest peak it saw since the process started).
"""
import contextlib
import os
import re
import threading
import time

_STATUS = "/proc/self/status"
_CLEAR_REFS = "/proc/self/clear_refs"
_MB = 1024.0 * 1024.0


def _status_kb(*keys):
    """{key: kB} from /proc/self/status (VmHWM, VmRSS), or None without /proc."""
    try:
        with open(_STATUS) as f:
            text = f.read()
    except OSError:
        return None
    out = {}
    for k in keys:
        m = re.search(r"^%s:\s+(\d+)\s+kB" % k, text, re.M)
        if m is None:
            return None
        out[k] = int(m.group(1))
    return out


def rss_mb():
    """Current resident set size in MB (None where /proc is unavailable)."""
    s = _status_kb("VmRSS")
    return None if s is None else s["VmRSS"] / 1024.0


def _reset_peak():
    try:
        with open(_CLEAR_REFS, "w") as f:
            f.write("5")
        return True
    except OSError:
        return False


def _lifetime_peak_mb():
    try:
        import resource
    except ImportError:  # Windows
        return None
    peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    return peak / (_MB if os.uname().sysname == "Darwin" else 1024.0)  # bytes on macOS, kB on Linux


def peak_reset_works():
    """True when VmHWM can be reset here (checked by a 64 MB allocation that is freed again)."""
    if _status_kb("VmHWM", "VmRSS") is None or not _reset_peak():
        return False
    import numpy as np

    a = np.ones(64 * 1024 * 1024 // 8)  # touched pages: RSS rises by 64 MB
    del a
    before = _status_kb("VmHWM", "VmRSS")
    if before["VmHWM"] - before["VmRSS"] < 32 * 1024:
        return False  # the allocation did not show in the peak: cannot tell, do not trust
    _reset_peak()
    after = _status_kb("VmHWM", "VmRSS")
    return after["VmHWM"] - after["VmRSS"] < 16 * 1024


class _Sampler:
    """Background thread keeping the largest VmRSS seen since the last reset()."""

    def __init__(self, interval):
        self.interval = interval
        self.peak_kb = 0
        self._lock = threading.Lock()
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._run, name="reliquary-rss-sampler", daemon=True)
        self._thread.start()

    def _read(self):
        s = _status_kb("VmRSS")
        return 0 if s is None else s["VmRSS"]

    def _run(self):
        while not self._stop.wait(self.interval):
            v = self._read()
            with self._lock:
                self.peak_kb = max(self.peak_kb, v)

    def read_peak_kb(self):
        v = self._read()
        with self._lock:
            self.peak_kb = max(self.peak_kb, v)
            return self.peak_kb

    def reset(self):
        with self._lock:
            self.peak_kb = self._read()

    def close(self):
        self._stop.set()
        self._thread.join()


class StepMeter:
    """Measures steps: wall time, process CPU time and peak RSS during each step.

    method: "auto" (hwm when the peak reset works, else sampling, else lifetime), or one of
    "hwm", "sampling", "lifetime". interval: seconds between samples for "sampling".
    """

    METHODS = ("auto", "hwm", "sampling", "lifetime")

    def __init__(self, method="auto", interval=0.005):
        if method not in self.METHODS:
            raise ValueError("StepMeter method: expected one of %s, got %r" % (", ".join(self.METHODS), method))
        if method == "auto":
            if peak_reset_works():
                method = "hwm"
            elif rss_mb() is not None:
                method = "sampling"
            else:
                method = "lifetime"
        if method == "hwm" and not (_status_kb("VmHWM") and _reset_peak()):
            raise ValueError("StepMeter: cannot reset the peak RSS here (/proc/self/clear_refs)")
        if method == "sampling" and rss_mb() is None:
            raise ValueError("StepMeter: sampling needs /proc/self/status")
        self.method = method
        self.interval = float(interval)
        self.steps = []
        self._open = []  # running peaks (kB) of the open steps, outermost first
        self._sampler = _Sampler(self.interval) if method == "sampling" else None
        self._process_peak_kb = 0
        self._t0 = time.perf_counter()

    # -- the process-wide peak counter ---------------------------------------------------------
    def _peak_kb(self):
        if self.method == "hwm":
            return _status_kb("VmHWM")["VmHWM"]
        if self.method == "sampling":
            if self._sampler is None:
                self._sampler = _Sampler(self.interval)
            return self._sampler.read_peak_kb()
        p = _lifetime_peak_mb()
        return 0 if p is None else p * 1024.0

    def _reset(self):
        if self.method == "hwm":
            _reset_peak()
        elif self.method == "sampling":
            if self._sampler is None:  # closed, then used again
                self._sampler = _Sampler(self.interval)
            self._sampler.reset()

    def _fold(self):
        """Carries the peak since the last reset into every open step, then resets it."""
        peak = self._peak_kb()
        self._process_peak_kb = max(self._process_peak_kb, peak)
        for i in range(len(self._open)):
            self._open[i] = max(self._open[i], peak)
        self._reset()

    # -- steps ---------------------------------------------------------------------------------
    @contextlib.contextmanager
    def step(self, name, **extra):
        """Context manager measuring one step; yields its entry dict (add keys to it freely).

        The entry is appended to `steps` when the step ends, also when it raises (then with
        "error": the exception's type name; the exception propagates).
        """
        self._fold()
        start_rss = rss_mb()
        start_kb = self._peak_kb() if self.method != "lifetime" else 0
        self._open.append(start_kb)
        entry = {"step": str(name)}
        entry.update(extra)
        t0, c0 = time.perf_counter(), time.process_time()
        try:
            yield entry
        except BaseException as exc:
            entry["error"] = type(exc).__name__
            raise
        finally:
            wall, cpu = time.perf_counter() - t0, time.process_time() - c0
            self._fold()
            peak_kb = self._open.pop()
            end_rss = rss_mb()
            entry.update(time_s=round(wall, 3), cpu_s=round(cpu, 3),
                         peak_rss_mb=round(peak_kb / 1024.0, 1))
            if start_rss is not None:
                entry.update(rss_start_mb=round(start_rss, 1), rss_end_mb=round(end_rss, 1),
                             peak_above_start_mb=round(peak_kb / 1024.0 - start_rss, 1))
            entry["memory"] = self.method
            self.steps.append(entry)

    def take(self):
        """{"peak_mb": peak RSS since the last take (or step boundary)}, then resets the peak: for
        callers that time their own steps (scripts/reconstruct.py)."""
        peak = self._peak_kb()
        self._fold()
        return {"peak_mb": round(peak / 1024.0, 1)} if peak else {}

    def run(self, name, fn, *args, **kwargs):
        """fn(*args, **kwargs) measured as step `name`; returns its result."""
        with self.step(name):
            return fn(*args, **kwargs)

    def process_peak_mb(self):
        """The process's peak RSS since it started, in MB (what ru_maxrss said before the resets)."""
        self._fold()
        return round(self._process_peak_kb / 1024.0, 1)

    def report(self):
        """JSON-ready summary: method, steps, total wall time since creation, largest step peak,
        and the process's peak since it started (also outside the steps)."""
        peaks = [s["peak_rss_mb"] for s in self.steps]
        return {"memory_method": self.method, "total_time_s": round(time.perf_counter() - self._t0, 3),
                "peak_rss_mb": max(peaks) if peaks else None, "process_peak_rss_mb": self.process_peak_mb(),
                "steps": list(self.steps)}

    def table(self):
        """The steps as a plain-text table (one line each)."""
        lines = ["%-24s %9s %9s %11s %11s" % ("step", "time s", "cpu s", "peak MB", "above MB")]
        for s in self.steps:
            lines.append("%-24s %9.2f %9.2f %11.1f %11s" % (
                s["step"][:24], s["time_s"], s["cpu_s"], s["peak_rss_mb"],
                "%.1f" % s["peak_above_start_mb"] if "peak_above_start_mb" in s else "-"))
        return "\n".join(lines)

    def close(self):
        if self._sampler is not None:
            self._sampler.close()
            self._sampler = None

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
        return False
