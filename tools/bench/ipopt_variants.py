#!/usr/bin/env python3
"""Alternating runs of `ascendo optimize` variants with Ipopt's timing statistics.

Each variant is LABEL=BINARY[@IPOPT_OPTIONS][|EXTRA_ARGS]: an ascendo executable, Ipopt
options for an ipopt.opt in the run's working directory (';' between lines, e.g.
"mu_oracle probing;mumps_pivot_order 2") and extra command-line arguments (e.g.
"--sparsity structural"). Every round runs each variant once, in order, each a new
process pinned to one core; the medians of Ipopt's counts and CPU times (iterations,
OverallAlgorithm, PDSystemSolverTotal = KKT solves, function evaluations, Lagrangian
Hessian, non-zeros) are printed with the load average seen during the runs and the
ratio of Ipopt's CPU time to the first variant.

    python3 tools/bench/ipopt_variants.py --rounds 7 --args "--fits data/fits" \\
        old=OLD/bin/ascendo new=build-tests/bin/ascendo "dense=build-tests/bin/ascendo|--sparsity dense"
"""
import argparse
import os
import re
import shlex
import statistics
import subprocess
import tempfile

FIELDS = {
    "it": r"Number of Iterations\.+: (\d+)",
    "ipopt_cpu": r"^OverallAlgorithm\.+:\s+([\d.]+)",
    "kkt_cpu": r"^PDSystemSolverTotal\.+:\s+([\d.]+)",
    "eval_cpu": r"^Function Evaluations\.+:\s+([\d.]+)",
    "hessian_cpu": r"^ Lagrangian Hessian\.+:\s+([\d.]+)",
    "jacobian_nnz": r"^Number of nonzeros in equality constraint Jacobian\.+:\s+(\d+)",
    "hessian_nnz": r"^Number of nonzeros in Lagrangian Hessian\.+:\s+(\d+)",
}


def parse_variant(text):
    label, rest = text.split("=", 1)
    rest, _, extra = rest.partition("|")
    binary, _, opts = rest.partition("@")
    return label, os.path.abspath(binary), opts.replace(";", "\n"), shlex.split(extra)


def run_once(binary, opts, args, cpu):
    work = tempfile.mkdtemp(prefix="ipopt_variants_")
    with open(os.path.join(work, "ipopt.opt"), "w") as f:
        f.write("print_timing_statistics yes\noutput_file ipopt.out\nfile_print_level 5\n" + opts + "\n")
    load = float(open("/proc/loadavg").read().split()[0])
    pin = ["taskset", "-c", cpu] if cpu else []
    p = subprocess.run(pin + [binary, "optimize"] + args, cwd=work, capture_output=True, text=True)
    path = os.path.join(work, "ipopt.out")
    out = open(path).read() if os.path.exists(path) else ""
    row = {"rc": p.returncode, "load": load}
    for key, pat in FIELDS.items():
        m = re.search(pat, out, re.M)
        row[key] = float(m.group(1)) if m else float("nan")
    return row


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("variants", nargs="+", help="LABEL=BINARY[@IPOPT_OPTIONS][|EXTRA_ARGS]")
    ap.add_argument("--args", default="", help="arguments of `ascendo optimize` common to every variant")
    ap.add_argument("--rounds", type=int, default=5)
    ap.add_argument("--cpu", default="1", help="core to pin every run to ('' for none)")
    a = ap.parse_args()
    variants = [parse_variant(v) for v in a.variants]
    args = [os.path.abspath(x) if os.path.exists(x) else x for x in shlex.split(a.args)]
    rows = {v[0]: [] for v in variants}
    for r in range(a.rounds):
        for label, binary, opts, extra in variants:
            row = run_once(binary, opts, args + extra, a.cpu)
            rows[label].append(row)
            print(f"round {r + 1} {label}: " + ", ".join(f"{k} {v:g}" for k, v in row.items()), flush=True)
    print(f"\nmedians of {a.rounds} alternating rounds")
    base = None
    for label, *_ in variants:
        rs = rows[label]
        med = {k: statistics.median(x[k] for x in rs) for k in FIELDS}
        base = base or med
        status = sorted({x["rc"] for x in rs})
        print(f"{label:16s} exit {status} iterations {med['it']:g}  Ipopt CPU {med['ipopt_cpu']:.4f} s "
              f"(KKT {med['kkt_cpu']:.4f}, evaluations {med['eval_cpu']:.4f}, Hessian {med['hessian_cpu']:.4f})  "
              f"per iteration {1000 * med['ipopt_cpu'] / med['it']:.2f} ms  nnz J {med['jacobian_nnz']:g} "
              f"H {med['hessian_nnz']:g}  load {min(x['load'] for x in rs):.2f}-{max(x['load'] for x in rs):.2f}  "
              f"ratio {med['ipopt_cpu'] / base['ipopt_cpu']:.3f}")


if __name__ == "__main__":
    main()
