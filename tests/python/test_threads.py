"""simulate() releases the GIL: simulations in threads run at once, not one after another.

Wall-clock on a small shared machine is noisy, so the same work (the same flights) is
timed one after another on one thread and spread over four threads, up to three times,
and the best ratio must lie below 0.85 (about 0.5 on two free cores; 1.0 or more if
the GIL were held). The flights flown in threads are also the same flights.

A speed-up needs a second core that is free: the test is skipped, saying so, when the
process has one CPU, or when other processes leave it less than 0.8 of one core during
the sequential run (process CPU time over wall time), or when, during the threaded run,
the machine as a whole had less than half a core idle (/proc/stat) while the process
got no more than one core: then others held the second core (a parallel build or test),
whereas threads serialised by the GIL leave it idle, and that still fails."""
from __future__ import annotations

import os
import time
from concurrent.futures import ThreadPoolExecutor

import ascendo
import pytest

FLIGHTS = 48
THREADS = 4


def idle_seconds() -> float | None:
    """Idle and I/O-wait time summed over the machine's CPUs since boot, or None."""
    try:
        with open("/proc/stat") as f:
            fields = f.readline().split()
        return (int(fields[4]) + int(fields[5])) / os.sysconf("SC_CLK_TCK")
    except (OSError, ValueError, IndexError):
        return None


def cpus() -> int:
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:
        return os.cpu_count() or 1


@pytest.mark.skipif(cpus() < 2, reason="one CPU: threads cannot run at once, so there is no speed-up to measure")
def test_four_threads_beat_one_thread():
    case = ascendo.default_case()
    azimuths = [30.0 + 0.5 * k for k in range(FLIGHTS)]
    fly = lambda az: ascendo.simulate(case, azimuth_deg=az, rtol=1e-11)  # noqa: E731
    fly(45.0)  # warm up (first-use initialisation)
    ratios, shares, idle_cores, thread_cpus = [], [], [], []
    for _ in range(3):
        t0, c0 = time.perf_counter(), time.process_time()
        one = [fly(a) for a in azimuths]
        t1, c1 = time.perf_counter(), time.process_time()
        shares.append((c1 - c0) / (t1 - t0))
        i1 = idle_seconds()
        with ThreadPoolExecutor(max_workers=THREADS) as pool:
            many = list(pool.map(fly, azimuths))
        t2, c2, i2 = time.perf_counter(), time.process_time(), idle_seconds()
        ratios.append((t2 - t1) / (t1 - t0))
        thread_cpus.append((c2 - c1) / (t2 - t1))
        idle_cores.append((i2 - i1) / (t2 - t1) if i1 is not None and i2 is not None else 1.0)
        for a, b in zip(one, many):
            assert a.injection.r_km == b.injection.r_km and a.orbit.raan_deg == b.orbit.raan_deg
        if ratios[-1] < 0.85:
            break
    if min(ratios) >= 0.85 and max(shares) < 0.8:
        pytest.skip(f"the machine is busy: the sequential runs had {max(shares):.2f} of one CPU "
                    f"(threaded/sequential time ratios {[round(r, 2) for r in ratios]})")
    if min(ratios) >= 0.85 and max(idle_cores) < 0.5 and max(thread_cpus) < 1.2:
        pytest.skip(f"the machine is busy: during the threaded runs it had at most {max(idle_cores):.2f} of a "
                    f"core idle and the process {max(thread_cpus):.2f} cores "
                    f"(threaded/sequential time ratios {[round(r, 2) for r in ratios]})")
    assert min(ratios) < 0.85, f"{THREADS} threads took {min(ratios):.2f} of the sequential time (ratios {ratios})"
