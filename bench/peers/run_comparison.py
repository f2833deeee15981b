#!/usr/bin/env python3
"""ascendo vs CasADi on a minimum-steering ascent, in one session.

The problem is the paper's injection-state problem by default, or any case and options
that `ascendo optimize --export-guess` can describe (--problem-args, for example the
boosters case from lift-off to five orbital elements).

1. `ascendo optimize --export-guess` writes the problem and ascendo's initial guess.
2. The two solvers run alternately, --runs times each: `ascendo optimize --json` and
   `python3 casadi_ascent.py` on the exported problem (one process per run, so
   neither keeps warm caches from the other).
3. Medians of the solve times, iterations, objectives and injection states are
   printed side by side with the ratio CasADi / ascendo, and the two solutions are
   checked to agree (objective to --rtol relative, injection to a few digits).
4. With --timing, one more run of each with Ipopt's print_timing_statistics
   (ascendo reads it from an ipopt.opt in its working directory) prints where the
   time goes: Ipopt's own linear algebra against the function evaluations.
"""

import argparse
import json
import os
import shlex
import shutil
import statistics
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))


def run_json(cmd, cwd=None):
    p = subprocess.run(cmd, cwd=cwd, capture_output=True, text=True)
    text = p.stdout
    start = text.find("{\n")
    if start < 0:
        raise RuntimeError("no JSON from %s (exit %d):\n%s\n%s" % (cmd, p.returncode, text, p.stderr))
    return json.loads(text[start:]), text[:start]


def timing_block(text):
    """Ipopt's timing statistics and the function-evaluation counts of a log."""
    lines = text.splitlines()
    keep = [l for l in lines if l.startswith("Number of objective") or
            l.startswith("Number of equality constraint") or
            l.startswith("Number of inequality constraint evaluations") or
            l.startswith("Number of Lagrangian Hessian") or l.startswith("Total CPU secs")]
    try:
        i = next(k for k, l in enumerate(lines) if l.startswith("Timing Statistics"))
        keep += lines[i:i + 40]
    except StopIteration:
        keep.append("(no timing statistics in the log)")
    return "\n".join(keep)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--ascendo", action="append", default=None, metavar="[LABEL=]PATH",
                    help="an ascendo executable; repeat it to time several builds (for example "
                         "one linked against another Ipopt, see ASCENDO_IPOPT_DIR) in the same "
                         "session; ratios are against the first (default build/bin/ascendo)")
    ap.add_argument("--fits", default=os.path.join(ROOT, "data", "fits"))
    ap.add_argument("--segments", type=int, default=None,
                    help="segments per burn (default: ascendo's, 20)")
    ap.add_argument("--problem-args", default="",
                    help="case file and optimize options that define the problem, as one string, "
                         "e.g. \"data/cases/boosters_andoya.toml --steer-from liftoff --segments 40 "
                         "--allow-yaw --target perigee_km=250 ...\" (default: the embedded paper case)")
    ap.add_argument("--hessian", default="exact", choices=["exact", "lbfgs"])
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--rtol", type=float, default=1e-6, help="objective agreement required")
    ap.add_argument("--variants", default="mx,sx,sx+expand,sx+codegen",
                    help="CasADi forms to run, comma-separated: mx, sx, sx+expand, sx+codegen, "
                         "sx+expand+codegen (see casadi_ascent.py --graph/--expand/--codegen)")
    ap.add_argument("--codegen-dir", default=None,
                    help="where the generated C code and library go (default: the run's "
                         "temporary directory); a library for the same problem is reused")
    ap.add_argument("--keep", action="store_true",
                    help="keep the temporary directory (problem JSON, generated code)")
    ap.add_argument("--cpu", default="1",
                    help="pin every run to this core with taskset ('' for no pinning)")
    ap.add_argument("--timing", action="store_true",
                    help="one extra run of each with Ipopt's print_timing_statistics")
    args = ap.parse_args()
    builds = []
    for spec in args.ascendo or [os.path.join(ROOT, "build", "bin", "ascendo")]:
        label, sep, path = spec.partition("=")
        if not sep:
            label, path = "", spec
        builds.append((label or (str(len(builds) + 1) if args.ascendo and len(args.ascendo) > 1 else ""),
                       os.path.abspath(path)))
    asc = builds[0][1]
    fits = os.path.abspath(args.fits)
    work = tempfile.mkdtemp(prefix="ascendo-peer-")
    problem = os.path.join(work, "problem.json")
    # Relative paths in --problem-args are the caller's (a value, or the value of
    # --opt=VALUE); the runs happen in `work`.
    def absolute(a):
        key, eq, value = a.partition("=") if a.startswith("--") else ("", "", a)
        if os.path.exists(value) and not value.startswith("-"):
            return key + eq + os.path.abspath(value)
        return a
    extra = [absolute(a) for a in shlex.split(args.problem_args)]
    given = {a.split("=", 1)[0] for a in extra if a.startswith("--")}
    for opt, value in (("--segments", args.segments), ("--hessian", args.hessian), ("--fits", fits)):
        if opt in given:
            if opt == "--segments" and args.segments is not None:
                raise SystemExit("--segments given twice: in --problem-args and as an option")
            continue
        if value is not None:
            extra += [opt, str(value)]
    common = extra
    subprocess.run([asc, "optimize", *common, "--export-guess", problem], check=True, cwd=work)
    with open(problem) as f:
        spec = json.load(f)
    segments = sorted({b["segments"] for b in spec["burns"]})
    pin = ["taskset", "-c", args.cpu] if args.cpu else []
    asc_cmds = [[*pin, b, "optimize", *common, "--json"] for _, b in builds]
    cas_cmd = [*pin, sys.executable, os.path.join(HERE, "casadi_ascent.py"), problem, "--fits", fits]

    variants = [v for v in args.variants.split(",") if v]
    cas = {}
    for v in variants:
        graph, *extras = v.split("+")
        if graph not in ("mx", "sx") or any(e not in ("expand", "codegen") for e in extras):
            raise SystemExit("unknown variant '%s'" % v)
        cas[v] = cas_cmd + ["--graph", graph] + (["--expand"] if "expand" in extras else [])
        if "codegen" in extras:
            # Generate and compile the C code once, before the timed runs.
            cas[v] += ["--codegen", os.path.abspath(args.codegen_dir or os.path.join(work, "codegen"))]
            c, _ = run_json(cas[v], cwd=work)
            if c["codegen_compile_wall_s"] is not None:
                print("casadi %s: C code generated and compiled once in %.1f s (not timed below)" %
                      (v, c["codegen_compile_wall_s"]), flush=True)

    AA, C = [[] for _ in builds], {v: [] for v in variants}
    names = ["ascendo" + (" " + l if l else "") for l, _ in builds]
    for k in range(args.runs):
        line = "run %d:" % (k + 1)
        for b, cmd in enumerate(asc_cmds):
            a, _ = run_json(cmd, cwd=work)
            AA[b].append(a)
            line += "%s %s %.3f s (%d it)" % ("," if b else "", names[b], a["solve_time_s"],
                                             a["iterations"])
        for v in variants:
            c, _ = run_json(cas[v], cwd=work)
            C[v].append(c)
            line += ", casadi %s %.3f s (%d it)" % (v, c["solve_wall_s"], c["iterations"])
        print(line, flush=True)

    med = statistics.median
    A = AA[0]
    nb = len(builds)
    cols = names + ["casadi " + v for v in variants]
    last = [R[-1] for R in AA] + [C[v][-1] for v in variants]
    runs = AA + [C[v] for v in variants]
    wall = [med(a["solve_time_s"] for a in R) for R in AA] + \
        [med(c["solve_wall_s"] for c in C[v]) for v in variants]
    cpu = [med(a["build_and_solve_cpu_s"] for a in R) for R in AA] + \
        [med(c["solve_cpu_s"] for c in C[v]) for v in variants]
    total = [med(a["build_and_solve_wall_s"] for a in R) for R in AA] + \
        [med(c["build_wall_s"] + c["solve_wall_s"] for c in C[v]) for v in variants]
    rows = [
        ("solver", [c.get("solver", "Ipopt") for c in last[:nb]] +
         ["bundled Ipopt"] * len(variants)),
        ("status", [c["ipopt_status"] for c in last[:nb]] + [c["status"] for c in last[nb:]]),
        ("iterations (median)", ["%g" % med(r["iterations"] for r in R) for R in runs]),
        ("objective", ["%.12g" % c["objective"] for c in last]),
        ("payload [kg]", ["%.6f" % c["payload_kg"] for c in last]),
        ("max scaled violation", ["%.1e" % c["max_constraint_violation"] for c in last]),
        ("build wall [s] (median)", ["(in solve)"] * nb +
         ["%.3f" % med(c["build_wall_s"] for c in C[v]) for v in variants]),
        ("solve wall [s] (median)", ["%.3f" % x for x in wall]),
        ("solve CPU [s] (median)", ["%.3f" % x for x in cpu]),
        ("build+solve wall [s] (median)", ["%.3f" % x for x in total]),
        ("ratio solve wall / " + names[0], ["%.2f" % (x / wall[0]) for x in wall]),
        ("ratio solve CPU / " + names[0], ["%.2f" % (x / cpu[0]) for x in cpu]),
        ("solve wall min-max [s]", ["%.3f-%.3f" % (min(a["solve_time_s"] for a in R),
                                                   max(a["solve_time_s"] for a in R)) for R in AA] +
         ["%.3f-%.3f" % (min(c["solve_wall_s"] for c in C[v]), max(c["solve_wall_s"] for c in C[v]))
          for v in variants]),
    ]
    for key, fmt in (("r_km", "%.6f"), ("inertial_speed_mps", "%.6f"),
                     ("inertial_flight_angle_deg", "%.8f"), ("mass_kg", "%.6f")):
        rows.append(("injection " + key, [fmt % c["injection"][key] for c in last]))
    print("\n%s, %s segments per burn, %s Hessian, %d runs each (alternating)%s" %
          (args.problem_args or "paper case", "/".join(map(str, segments)), args.hessian, args.runs,
           ", pinned to core " + args.cpu if args.cpu else ""))
    width = 20
    print("  %-30s" % "" + "".join("%*s" % (width, c) for c in cols))
    for name, vals in rows:
        print("  %-30s" % name + "".join("%*s" % (width, x) for x in vals))
    for v in variants:
        cb = {k: med(c["callback_wall_s"].get(k, 0.0) for c in C[v]) for k in C[v][-1]["callback_wall_s"]}
        print("  casadi %s function evaluations, wall [s] (median): %s; sum %.3f of %.3f" %
              (v, ", ".join("%s %.3f" % kv for kv in sorted(cb.items())), sum(cb.values()),
               med(c["solve_wall_s"] for c in C[v])))

    def succeeded(c):
        return c.get("success", c.get("status") in ("solved", "solved to acceptable level"))
    ok = succeeded(A[-1])
    if not ok:
        print("  %s: did not solve (%s)" % (names[0], A[-1].get("ipopt_status")))
    others = [(names[b], AA[b][-1]) for b in range(1, nb)] + [("casadi " + v, C[v][-1]) for v in variants]
    for name, c in others:
        rel = abs(A[-1]["objective"] - c["objective"]) / abs(A[-1]["objective"])
        same = rel <= args.rtol and succeeded(c) and \
            abs(A[-1]["injection"]["r_km"] - c["injection"]["r_km"]) < 1e-6 and \
            abs(A[-1]["injection"]["inertial_speed_mps"] - c["injection"]["inertial_speed_mps"]) < 1e-3 and \
            abs(A[-1]["injection"]["mass_kg"] - c["injection"]["mass_kg"]) < 1e-3 and \
            abs(A[-1]["payload_kg"] - c["payload_kg"]) < 1e-3
        print("  %s: objective agrees to %.1e relative, same injection: %s" %
              (name, rel, "yes" if same else "NO"))
        ok = ok and same

    if args.timing:
        with open(os.path.join(work, "ipopt.opt"), "w") as f:
            f.write("print_timing_statistics yes\nprint_level 5\n")
        for name, (_, b) in zip(names, builds):
            p = subprocess.run([*pin, b, "optimize", *common], cwd=work, capture_output=True, text=True)
            print("\n--- %s, Ipopt timing statistics ---\n" % name + timing_block(p.stdout))
        os.remove(os.path.join(work, "ipopt.opt"))
        for v in variants:
            p = subprocess.run(cas[v] + ["--timing", "--print-level", "5"], cwd=work,
                               capture_output=True, text=True)
            print("\n--- casadi %s, Ipopt timing statistics ---\n" % v + timing_block(p.stdout))
    if args.keep:
        print("\nfiles kept in " + work)
    else:
        shutil.rmtree(work, ignore_errors=True)
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
