#!/usr/bin/env python3
"""Robustness matrix of the optimiser's initial guess.

    tools/bench/guess_matrix.py [--ascendo EXE] [--out DIR] [--only CASE-START ...] [--jobs N]
                                [--extra "ARGS"]

For the paper case (Table 3 injection state, minimum steering) and the boosters case
(maximum payload into the five-element 250 x 800 km orbit of tests/golden), each
steered from lift-off and after the case's own pitch kick, it solves
`ascendo optimize --json` from guesses made by every generator (--guess-from
gravity-turn, auto, interpolate), the gravity turns of the guesses flown with pitch
kicks of 0.05-5 deg and vertical rises of 1-10 s (--guess-kick-deg, --guess-rise-s;
the start after the kick stays the case's, so every run of one case, start and mesh
solves the same problem), on 10-80 segments per burn.

A run counts as converged only when ascendo says "solved" (Ipopt converged and the
CVODE re-flight met the target); anything else, including "no guess" (the gravity
turn did not reach the end of the last burn, exit 2), is a failure and is reported
as one. Converged objectives are compared within each (case, start, segments)
group: the spread is max - min relative to the group's median.

Writes DIR/guess_matrix.json (every run), DIR/guess_matrix.md (the summary tables
that docs/performance.md quotes) and DIR/guess_matrix_iterations.png (Ipopt
iterations per run, by generator). Default DIR: build-tests/guess-matrix.
"""
import argparse
import itertools
import json
import os
import shlex
import statistics
import subprocess
import sys
import time
from concurrent.futures import ThreadPoolExecutor

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

CASES = {
    "paper": {"args": [], "label": "paper (Table 3, min. steering)"},
    "boosters": {
        "args": [os.path.join(ROOT, "data/cases/boosters_andoya.toml"), "--maximize", "payload", "--allow-yaw",
                 "--target", "perigee_km=250", "--target", "apogee_km=800", "--target", "inclination_deg=89.8",
                 "--target", "raan_deg=15.2", "--target", "arg_perigee_deg=120"],
        "label": "boosters (five elements, max. payload)",
    },
}
STARTS = ["liftoff", "kick"]
KICKS_DEG = [0.05, 0.5, 2.0, 5.0]
RISES_S = [1.0, 5.0, 10.0]
SEGMENTS = [10, 20, 40, 80]
TURN_GENERATORS = ["gravity-turn", "auto"]


def combinations():
    """Per case and start: for each segment count, four (kick, rise) pairs for each
    generator that flies a gravity turn (the twelve pairs of KICKS_DEG x RISES_S
    cycled over the segment counts, so that each pair meets every generator), and
    one interpolated guess (it does not depend on the kick): 36 runs."""
    pairs = list(itertools.product(KICKS_DEG, RISES_S))
    out = []
    for case, start in itertools.product(CASES, STARTS):
        for i, seg in enumerate(SEGMENTS):
            chosen = [pairs[(4 * i + j) % len(pairs)] for j in range(4)]
            for gen in TURN_GENERATORS:
                for kick, rise in chosen:
                    out.append({"case": case, "start": start, "segments": seg, "generator": gen, "kick_deg": kick,
                                "rise_s": rise})
            out.append({"case": case, "start": start, "segments": seg, "generator": "interpolate", "kick_deg": None,
                        "rise_s": None})
    return out


def run_one(exe, c, extra=()):
    args = [exe, "optimize"] + CASES[c["case"]]["args"] + list(extra) + [
        "--json", "--fits", os.path.join(ROOT, "data/fits"), "--steer-from", c["start"], "--segments",
        str(c["segments"]), "--guess-from", c["generator"], "--no-progress"]
    if c["kick_deg"] is not None:
        args += ["--guess-kick-deg", str(c["kick_deg"]), "--guess-rise-s", str(c["rise_s"])]
    t0 = time.perf_counter()
    p = subprocess.run(args, capture_output=True, text=True)
    r = dict(c)
    r["wall_s"] = time.perf_counter() - t0
    r["exit"] = p.returncode
    try:
        j = json.loads(p.stdout)
    except json.JSONDecodeError:
        j = None
    if j is None:
        r["status"] = "no_guess" if p.returncode == 2 else "error"
        r["message"] = p.stderr.strip().splitlines()[-1] if p.stderr.strip() else ""
        return r
    r["status"] = j["status"]
    r["iterations"] = j["iterations"]
    r["iterations_total"] = j.get("iterations_total", j["iterations"])
    r["solves"] = j["solves"]
    r["objective"] = j["objective"]
    r["made_by"] = j.get("guess", {}).get("generator")
    return r


def summarise(runs):
    lines = ["| case | start | generator | runs | converged | median / max iterations | objective spread |",
             "|---|---|---|---|---|---|---|"]
    groups = {}
    for r in runs:
        if r["status"] == "solved":
            groups.setdefault((r["case"], r["start"], r["segments"]), []).append(r["objective"])
    spread = {}
    for k, v in groups.items():
        med = statistics.median(v)
        spread[k] = (max(v) - min(v)) / max(abs(med), 1e-300)
    for case, start in itertools.product(CASES, STARTS):
        for gen in TURN_GENERATORS + ["interpolate", "all but gravity-turn"]:
            sel = [r for r in runs if r["case"] == case and r["start"] == start and
                   (r["generator"] == gen or (gen == "all but gravity-turn" and r["generator"] != "gravity-turn"))]
            if not sel:
                continue
            ok = [r for r in sel if r["status"] == "solved"]
            its = [r["iterations_total"] for r in ok]
            sp = max((spread[(case, start, r["segments"])] for r in ok), default=float("nan"))
            lines.append("| %s | %s | %s | %d | %d (%.0f %%) | %s | %.1e |" % (
                case, start, gen, len(sel), len(ok), 100.0 * len(ok) / len(sel),
                "%g / %d" % (statistics.median(its), max(its)) if its else "-", sp))
    fails = [r for r in runs if r["status"] != "solved"]
    lines.append("")
    lines.append("Failures (%d):" % len(fails))
    for r in fails:
        lines.append("- %s %s %s, %d segments, kick %s deg, rise %s s: %s%s" % (
            r["case"], r["start"], r["generator"], r["segments"], r["kick_deg"], r["rise_s"], r["status"],
            (" (" + r["message"] + ")") if r.get("message") else ""))
    return "\n".join(lines) + "\n"


def figure(runs, path):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("matplotlib missing: no figure", file=sys.stderr)
        return
    fig, axes = plt.subplots(1, len(CASES) * len(STARTS), figsize=(14, 4), sharey=True)
    gens = TURN_GENERATORS + ["interpolate"]
    colours = {"gravity-turn": "tab:red", "auto": "tab:blue", "interpolate": "tab:green"}
    for ax, (case, start) in zip(axes, itertools.product(CASES, STARTS)):
        for gi, gen in enumerate(gens):
            sel = [r for r in runs if r["case"] == case and r["start"] == start and r["generator"] == gen]
            for r in sel:
                x = SEGMENTS.index(r["segments"]) + (gi - 1) * 0.22
                if r["status"] == "solved":
                    ax.plot(x, r["iterations_total"], "o", color=colours[gen], ms=4)
                else:
                    ax.plot(x, 1, "x", color=colours[gen], ms=7)
        ax.set_xticks(range(len(SEGMENTS)))
        ax.set_xticklabels([str(s) for s in SEGMENTS])
        ax.set_xlabel("segments per burn")
        ax.set_yscale("log")
        ax.set_title("%s, from %s" % (case, start), fontsize=9)
        ax.axhline(25, color="grey", lw=0.8, ls="--")
    axes[0].set_ylabel("Ipopt iterations (x at 1: failed)")
    for gen in gens:
        axes[-1].plot([], [], "o", color=colours[gen], label=gen)
    axes[-1].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=120)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--ascendo", default=os.path.join(ROOT, "build-tests/bin/ascendo"))
    ap.add_argument("--out", default=os.path.join(ROOT, "build-tests/guess-matrix"))
    ap.add_argument("--only", nargs="*", help="CASE-START groups, e.g. paper-liftoff")
    ap.add_argument("--jobs", type=int, default=1)
    ap.add_argument("--extra", default="", help='arguments added to every run, e.g. "--transcription compressed"')
    a = ap.parse_args()
    combos = combinations()
    if a.only:
        combos = [c for c in combos if "%s-%s" % (c["case"], c["start"]) in a.only]
    os.makedirs(a.out, exist_ok=True)
    t0 = time.perf_counter()
    with ThreadPoolExecutor(max_workers=a.jobs) as ex:
        runs = list(ex.map(lambda c: run_one(a.ascendo, c, shlex.split(a.extra)), combos))
    doc = {"runs": runs, "extra": a.extra, "wall_s": time.perf_counter() - t0, "load_after": os.getloadavg()[0],
           "commit": subprocess.run(["git", "-C", ROOT, "rev-parse", "--short", "HEAD"], capture_output=True,
                                    text=True).stdout.strip()}
    with open(os.path.join(a.out, "guess_matrix.json"), "w") as f:
        json.dump(doc, f, indent=1)
    md = summarise(runs)
    with open(os.path.join(a.out, "guess_matrix.md"), "w") as f:
        f.write(md)
    figure(runs, os.path.join(a.out, "guess_matrix_iterations.png"))
    sys.stdout.write(md)


if __name__ == "__main__":
    main()
