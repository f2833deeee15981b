#!/usr/bin/env python3
"""Reruns every table of docs/performance.md in one session and records the conditions.

    tools/bench/run.py [--build DIR] [--quick] [--peers] [--cpu N|none] [--out FILE]
                       [--no-build] [--cmake-arg ARG ...]

Builds where the README's test command builds (build-tests/, benchmarks ON, as
scripts/run-tests.sh configures it; only the benchmark programs and `ascendo` are
built), then runs, pinned to one core (`taskset -c 1` unless --cpu none):

  1. bench_dynamics, bench_atmosphere        (docs: "Models and dynamics")
  2. bench_sim                               ("Simulator")
  3. bench_opt, whole solves                 ("Optimiser: the paper's ascent")
  4. bench_opt --benchmark_filter=RateHessian ("Hessian by forward-over-reverse")
  5. ascendo optimize --segments N --hessian H --json --fits data/fits ("On the case's models")
  6. ascendo optimize --hessian H --json     ("Quiet machine")
  7. (--peers, needs casadi) bench/peers/run_comparison.py ("Peer comparison: CasADi")

Between every two of them, and after the last, it runs a fixed reference workload:
bench_dynamics's BM_CartesianDerivative (one Cartesian ECI equations-of-motion
evaluation, forces given, double). Each figure is also given as a ratio to the mean
of the reference measured just before and just after it, so a figure taken on a
loaded or slower machine can still be compared ("the full simulation costs 53 000
reference evaluations").

Recorded with every figure: UTC date, git commit (and whether the tree was dirty),
CPU model (/proc/cpuinfo), the 1-minute load average before and after, and the CPU
steal fraction over the run (/proc/stat). Results: a JSON file (default
BUILD/bench-results.json) and a Markdown summary on stdout.

--quick: 3 repetitions (benchmarks) and 3 runs (optimize) instead of the documents'
7/5/9/5/9 repetitions and 7/5 runs; the figures are the same kind, noisier.
Do not run it under `nice`: that is what is being measured.
"""
import argparse
import datetime
import json
import os
import shutil
import statistics
import subprocess
import sys
import time

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
REF_FILTER = "^BM_CartesianDerivative$"


def now():
    return datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds")


def loadavg():
    with open("/proc/loadavg") as f:
        return float(f.read().split()[0])


def cpu_times():
    with open("/proc/stat") as f:
        v = [int(x) for x in f.readline().split()[1:9]]
    return v  # user nice system idle iowait irq softirq steal


def steal_fraction(t0, t1):
    d = [b - a for a, b in zip(t0, t1)]
    total = sum(d)
    return d[7] / total if total > 0 else 0.0


def busy_fraction(t0, t1):
    d = [b - a for a, b in zip(t0, t1)]
    total = sum(d)
    return (total - d[3] - d[4]) / total if total > 0 else 0.0


def cpu_model():
    with open("/proc/cpuinfo") as f:
        for line in f:
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    return "unknown"


def git(*a):
    return subprocess.run(["git", "-C", ROOT, *a], capture_output=True, text=True).stdout.strip()


class Session:
    def __init__(self, args):
        self.args = args
        self.bench = os.path.join(args.build, "bench")
        self.cli = os.path.join(args.build, "bin", "ascendo")
        self.pin = [] if args.cpu == "none" or not shutil.which("taskset") else ["taskset", "-c", args.cpu]
        self.records = []      # one per job
        self.references = []   # reference measurements in order
        self.q = args.quick

    def run(self, cmd, **kw):
        p = subprocess.run(self.pin + cmd, cwd=ROOT, capture_output=True, text=True, **kw)
        if p.returncode != 0:
            raise RuntimeError("%s failed (%d):\n%s%s" % (" ".join(cmd), p.returncode, p.stdout[-2000:], p.stderr[-2000:]))
        return p.stdout

    def gbench(self, exe, extra):
        out = self.run([os.path.join(self.bench, exe), "--benchmark_format=json",
                        "--benchmark_report_aggregates_only=true", *extra])
        data = json.loads(out)
        res = {}
        for b in data["benchmarks"]:
            if b.get("run_type") != "aggregate":
                continue
            name = b["run_name"]
            unit = b.get("time_unit", "ns")
            scale = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}[unit]
            r = res.setdefault(name, {})
            r[b["aggregate_name"] + "_cpu_s"] = b["cpu_time"] * scale
            r[b["aggregate_name"] + "_real_s"] = b["real_time"] * scale
            # bench_opt's counters (its "iterations" counter shadows the field of the
            # same name, which for other aggregates is the repetition count).
            if "solved" in b and b["aggregate_name"] == "median":
                r["iterations"] = b["iterations"]
                r["solved"] = b["solved"]
        return res, data.get("context", {})

    def reference(self):
        t0 = time.time()
        res, _ = self.gbench("bench_dynamics", ["--benchmark_filter=" + REF_FILTER,
                                                "--benchmark_repetitions=5", "--benchmark_min_time=0.2"])
        ref = res["BM_CartesianDerivative"]["median_cpu_s"]
        self.references.append({"at": now(), "cpu_s": ref, "load1": loadavg(), "seconds": time.time() - t0})
        return ref

    def job(self, section, command, fn):
        """Runs fn() between two reference measurements; fn returns {figure: {...}}."""
        ref_before = self.references[-1]["cpu_s"] if self.references else self.reference()
        l0, c0, t0 = loadavg(), cpu_times(), time.time()
        started = now()
        print("== %s\n   %s" % (section, command), flush=True)
        figures = fn()
        l1, c1 = loadavg(), cpu_times()
        seconds = time.time() - t0
        ref_after = self.reference()
        ref = 0.5 * (ref_before + ref_after)
        for f in figures.values():
            for key in ("median_cpu_s", "cpu_s_median"):
                if key in f:
                    f["ratio_to_reference"] = f[key] / ref
        rec = {"section": section, "command": command, "started": started, "seconds": round(seconds, 1),
               "load1_before": l0, "load1_after": l1, "steal_fraction": steal_fraction(c0, c1),
               "busy_fraction": busy_fraction(c0, c1),
               "reference_cpu_s": [ref_before, ref_after], "figures": figures}
        self.records.append(rec)
        print("   %.0f s, load %.2f -> %.2f, steal %.1f %%, reference %.1f / %.1f ns" %
              (seconds, l0, l1, 100 * rec["steal_fraction"], 1e9 * ref_before, 1e9 * ref_after), flush=True)
        return rec

    def optimize_runs(self, extra, runs):
        it, cpu, wall, status = [], [], [], set()
        for _ in range(runs):
            j = json.loads(self.run([self.cli, "optimize", "--json", *extra]))
            it.append(j["iterations"])
            cpu.append(j["build_and_solve_cpu_s"])
            wall.append(j["solve_time_s"])
            status.add(j["status"])
        return {"iterations": sorted(set(it)), "status": sorted(status), "runs": runs,
                "cpu_s_median": statistics.median(cpu), "cpu_s_min": min(cpu), "cpu_s_max": max(cpu),
                "solve_wall_s_median": statistics.median(wall), "solve_wall_s_min": min(wall),
                "solve_wall_s_max": max(wall)}


def build(args):
    if args.no_build:
        return
    cache = os.path.join(args.build, "CMakeCache.txt")
    configured = os.path.isfile(cache) and "ASCENDO_BUILD_BENCHMARKS:BOOL=ON" in open(cache).read()
    if not configured or args.cmake_arg:
        # The configuration of scripts/run-tests.sh.
        subprocess.run(["cmake", "-S", ROOT, "-B", args.build, "-G", "Ninja", "-DCMAKE_BUILD_TYPE=Release",
                        "-DASCENDO_BUILD_TESTS=ON", "-DASCENDO_BUILD_BENCHMARKS=ON", *args.cmake_arg],
                       check=True, stdout=subprocess.DEVNULL)
    subprocess.run(["cmake", "--build", args.build, "--target", "bench_dynamics", "bench_atmosphere",
                    "bench_sim", "bench_opt", "ascendo_cli"], check=True)


def markdown(meta, records):
    out = ["# Benchmarks, %s, commit %s%s" % (meta["date"], meta["commit"][:7], " (dirty tree)" if meta["dirty"] else ""),
           "", "CPU: %s, %d logical CPUs; pinned: %s; mode: %s" %
           (meta["cpu_model"], meta["nproc"], meta["pinned"], "quick" if meta["quick"] else "full"),
           "Load average (1 min) %.2f at the start, %.2f at the end; steal %.1f %% over the run."
           % (meta["load1_start"], meta["load1_end"], 100 * meta["steal_fraction"]),
           "Reference (BM_CartesianDerivative, CPU median): %s ns." %
           ", ".join("%.1f" % (1e9 * r["cpu_s"]) for r in meta["references"]), ""]
    for r in records:
        out += ["## " + r["section"], "", "    " + r["command"], "",
                "load %.2f -> %.2f, steal %.1f %%, %s" % (r["load1_before"], r["load1_after"],
                                                          100 * r["steal_fraction"], r["started"]), ""]
        if "text" in r:
            out += ["```", r["text"].rstrip(), "```", ""]
            continue
        out += ["| figure | CPU median | CPU min | wall median | / reference | iterations |", "|---|---|---|---|---|---|"]
        for name, f in r["figures"].items():
            med = f.get("median_cpu_s", f.get("cpu_s_median"))
            mn = f.get("min_cpu_s", f.get("cpu_s_min"))
            wall = f.get("median_real_s", f.get("solve_wall_s_median"))
            its = f.get("iterations", "")
            out.append("| %s | %s | %s | %s | %s | %s |" % (
                name, fmt_t(med), fmt_t(mn), fmt_t(wall),
                "%.4g" % f["ratio_to_reference"] if "ratio_to_reference" in f else "",
                its if not isinstance(its, float) else "%g" % its))
        out.append("")
    return "\n".join(out)


def fmt_t(s):
    if s is None:
        return ""
    if s < 1e-6:
        return "%.1f ns" % (s * 1e9)
    if s < 1e-3:
        return "%.2f µs" % (s * 1e6)
    if s < 1.0:
        return "%.3g ms" % (s * 1e3)
    return "%.3g s" % s


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build", default=os.path.join(ROOT, "build-tests"))
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--peers", action="store_true", help="also run the CasADi comparison (needs casadi)")
    ap.add_argument("--cpu", default="1", help="core to pin to with taskset, or none")
    ap.add_argument("--out", default=None, help="JSON results (default BUILD/bench-results.json)")
    ap.add_argument("--no-build", action="store_true")
    ap.add_argument("--cmake-arg", action="append", default=[], help="extra configure argument")
    args = ap.parse_args()
    args.build = os.path.abspath(args.build)
    if args.cpu != "none" and (os.cpu_count() or 1) <= int(args.cpu):
        args.cpu = "none"
    build(args)

    s = Session(args)
    q = args.quick
    start_load, start_cpu = loadavg(), cpu_times()
    meta = {"date": now(), "commit": git("rev-parse", "HEAD"), "dirty": bool(git("status", "--porcelain", "--untracked-files=no")),
            "cpu_model": cpu_model(), "nproc": os.cpu_count(), "pinned": " ".join(s.pin) or "no",
            "quick": q, "build": args.build, "load1_start": start_load}
    reps = lambda full: "--benchmark_repetitions=%d" % (3 if q else full)
    rep_n = lambda full: 3 if q else full

    def gb(exe, full_reps, *extra):
        return lambda: s.gbench(exe, [reps(full_reps), *extra])[0]

    pin = " ".join(s.pin) + " " if s.pin else ""
    b = os.path.relpath(args.build, ROOT)
    s.job("Models and dynamics: bench_dynamics",
          "%s%s/bench/bench_dynamics --benchmark_repetitions=%s --benchmark_report_aggregates_only=true" % (pin, b, rep_n(7)),
          gb("bench_dynamics", 7))
    s.job("Models and dynamics: bench_atmosphere",
          "%s%s/bench/bench_atmosphere --benchmark_repetitions=%s --benchmark_report_aggregates_only=true" % (pin, b, rep_n(5)),
          gb("bench_atmosphere", 5))
    s.job("Simulator: bench_sim",
          "%s%s/bench/bench_sim --benchmark_repetitions=%s --benchmark_report_aggregates_only=true" % (pin, b, rep_n(9)),
          gb("bench_sim", 9))
    s.job("Optimiser: the paper's ascent (bench_opt, whole solves)",
          "%s%s/bench/bench_opt --benchmark_filter=PaperAscent --benchmark_repetitions=%s" % (pin, b, rep_n(5)),
          gb("bench_opt", 5, "--benchmark_filter=PaperAscent"))
    s.job("Hessian by forward-over-reverse (bench_opt RateHessian)",
          "%s%s/bench/bench_opt --benchmark_filter=RateHessian --benchmark_repetitions=%s" % (pin, b, rep_n(9)),
          gb("bench_opt", 9, "--benchmark_filter=RateHessian"))
    runs = 3 if q else 7
    for h in ("exact", "lbfgs"):
        for n in (10, 20, 40):
            s.job("On the case's models: optimize --segments %d --hessian %s" % (n, h),
                  "%s%s/bin/ascendo optimize --segments %d --hessian %s --json --fits data/fits  (x %d)" % (pin, b, n, h, runs),
                  lambda n=n, h=h: {"segments %d, %s" % (n, h): s.optimize_runs(
                      ["--segments", str(n), "--hessian", h, "--fits", "data/fits"], runs)})
    runs = 3 if q else 5
    for h in ("exact", "lbfgs"):
        s.job("Quiet machine: optimize --hessian %s" % h,
              "%s%s/bin/ascendo optimize --hessian %s --json  (x %d)" % (pin, b, h, runs),
              lambda h=h: {"default case, %s" % h: s.optimize_runs(["--hessian", h], runs)})
    if args.peers:
        try:
            import casadi  # noqa: F401
            have = True
        except ImportError:
            have = False
        if have:
            def peers():
                return {"_text": s.run([sys.executable, "bench/peers/run_comparison.py", "--ascendo", s.cli,
                                        "--runs", "3" if q else "5", "--timing"])}
            rec = s.job("Peer comparison: CasADi",
                        "python3 bench/peers/run_comparison.py --ascendo %s/bin/ascendo --runs %d --timing" % (b, 3 if q else 5),
                        peers)
            rec["text"] = rec["figures"].pop("_text")
        else:
            print("== Peer comparison: skipped, casadi is not installed (pip install -r bench/peers/requirements.txt)")
            s.records.append({"section": "Peer comparison: CasADi", "command": "skipped", "started": now(),
                              "load1_before": loadavg(), "load1_after": loadavg(), "steal_fraction": 0.0,
                              "figures": {}, "text": "skipped: casadi is not installed"})

    meta["load1_end"] = loadavg()
    meta["steal_fraction"] = steal_fraction(start_cpu, cpu_times())
    meta["references"] = s.references
    out = args.out or os.path.join(args.build, "bench-results.json")
    with open(out, "w") as f:
        json.dump({"meta": meta, "jobs": s.records}, f, indent=2)
    print()
    print(markdown(meta, s.records))
    print("\nresults:", out)


if __name__ == "__main__":
    sys.exit(main())
