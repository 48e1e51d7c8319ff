"""StepMeter: per-step wall time and peak RSS (the memory meter of the headless pipeline)."""
import json
import sys
import time

import numpy as np
import pytest

from reliquary import measure

LINUX = sys.platform.startswith("linux")
BIG_MB = 300


def _allocate(mb, hold=0.0):
    a = np.ones(int(mb * 1024 * 1024 // 8))  # np.ones touches every page: resident, not just mapped
    if hold:
        time.sleep(hold)  # for the sampler (it sees only what lasts longer than its interval)
    total = float(a[::4096].sum())
    del a
    return total


@pytest.mark.skipif(not LINUX, reason="the peak reset is Linux-only")
def test_peak_reset_works_here():
    # The benchmark figures depend on it: fail loudly rather than fall back silently.
    assert measure.peak_reset_works()
    assert measure.StepMeter().method == "hwm"


@pytest.mark.skipif(not LINUX, reason="needs /proc")
@pytest.mark.parametrize("method,hold", [("hwm", 0.0), ("sampling", 0.1)])
def test_big_step_then_small_step(method, hold):
    with measure.StepMeter(method=method) as meter:
        with meter.step("big", points=7) as s:
            _allocate(BIG_MB, hold)
            s["note"] = "added inside"
        with meter.step("small"):
            _allocate(5, hold)
    big, small = meter.steps
    assert big["step"] == "big" and big["points"] == 7 and big["note"] == "added inside"
    assert big["memory"] == method
    # the 300 MB array was resident during the step, and freed after it
    assert big["peak_above_start_mb"] >= 0.97 * BIG_MB, big
    assert big["peak_rss_mb"] >= big["rss_start_mb"] + 0.97 * BIG_MB
    assert big["rss_end_mb"] < big["rss_start_mb"] + 50
    # after the reset the big step's peak is forgotten: the small step reports its own
    assert small["peak_above_start_mb"] < 40, small
    assert small["peak_rss_mb"] < big["peak_rss_mb"] - 0.8 * BIG_MB
    if method == "sampling":
        assert meter._sampler is None  # closed by the with block


@pytest.mark.skipif(not LINUX, reason="needs /proc")
def test_nested_steps_outer_peak_includes_inner():
    meter = measure.StepMeter(method="hwm")
    with meter.step("outer"):
        with meter.step("inner"):
            _allocate(200)
        with meter.step("after"):
            pass
    inner, after, outer = meter.steps
    assert [s["step"] for s in meter.steps] == ["inner", "after", "outer"]
    assert inner["peak_above_start_mb"] >= 190
    assert after["peak_above_start_mb"] < 30
    assert outer["peak_rss_mb"] >= inner["peak_rss_mb"]
    assert outer["peak_above_start_mb"] >= 190


@pytest.mark.skipif(not LINUX, reason="needs /proc")
def test_process_peak_survives_the_resets():
    import resource

    meter = measure.StepMeter(method="hwm")
    base = measure.rss_mb()
    _allocate(BIG_MB)  # outside any step, before the first reset
    with meter.step("small"):
        pass
    # the kernel's own lifetime peak was reset with the high-water mark...
    assert resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0 < base + 0.5 * BIG_MB
    # ...the meter kept it
    assert meter.steps[0]["peak_above_start_mb"] < 40
    assert meter.report()["process_peak_rss_mb"] >= base + 0.97 * BIG_MB
    with meter.step("big"):
        _allocate(BIG_MB + 100)
    assert meter.process_peak_mb() >= base + 0.97 * (BIG_MB + 100)


def test_time_and_cpu_and_json():
    meter = measure.StepMeter()
    with meter.step("sleep"):
        time.sleep(0.2)
    with meter.step("spin"):  # by CPU time: the machine may be loaded
        c = time.process_time()
        while time.process_time() - c < 0.15:
            pass
    sleep, spin = meter.steps
    assert 0.2 <= sleep["time_s"] < 1.5
    assert sleep["cpu_s"] < 0.1  # sleeping costs no CPU
    assert spin["cpu_s"] >= 0.15 and spin["time_s"] >= 0.9 * spin["cpu_s"]
    rep = meter.report()
    assert rep["steps"] == meter.steps and rep["total_time_s"] >= 0.35
    assert rep["peak_rss_mb"] == max(s["peak_rss_mb"] for s in meter.steps)
    assert json.loads(json.dumps(rep)) == rep
    assert rep["process_peak_rss_mb"] >= rep["peak_rss_mb"]
    assert "sleep" in meter.table() and "spin" in meter.table()
    meter.close()


def test_failed_step_is_recorded_and_raises():
    meter = measure.StepMeter()
    with pytest.raises(KeyError):
        with meter.step("bad"):
            raise KeyError("x")
    assert meter.steps[0]["step"] == "bad" and meter.steps[0]["error"] == "KeyError"
    assert meter.run("add", lambda a, b: a + b, 2, 3) == 5
    assert meter.steps[1]["step"] == "add" and "error" not in meter.steps[1]


def test_bad_method():
    with pytest.raises(ValueError, match="method"):
        measure.StepMeter(method="psutil")


def test_take_reports_the_peak_since_the_last_take():
    import numpy as np

    from reliquary.measure import StepMeter, peak_reset_works

    if not peak_reset_works():
        pytest.skip("the kernel refuses to reset the peak RSS here")
    meter = StepMeter()
    meter.take()
    big = np.ones(200 * 1024 * 1024 // 8)  # 200 MB touched
    first = meter.take()["peak_mb"]
    del big
    meter.take()  # the peak restarts from the resident size at the reset: big was still there
    second = meter.take()["peak_mb"]
    assert first - second > 150, (first, second)
    assert meter.process_peak_mb() >= first
