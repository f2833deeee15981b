#!/usr/bin/env python3
"""Mutation testing: apply each curated plausible bug of tools/mutation/mutants.toml to the
working tree, one at a time, rebuild, run the tests and report which mutants the suite
kills.

    tools/mutation/run.py [--build DIR] [--only ID[,ID...]] [--list] [--fast]
                          [--timeout S] [--jobs N] [--exclude-label L] [--json FILE]
                          [--no-baseline]

First the unmutated tree is built and tested the same way (the baseline must pass).

Modes:
  default   rebuild everything that depends on the mutated file (`cmake --build`), then
            run the whole ctest suite (-j N, --stop-on-failure, a per-test timeout).
  --fast    for each gtest executable the mutant lists (`tests`, cheapest first):
            build that target only, run it directly (--gtest_fail_fast), stop at the
            first failure; then, when `ctest` is given, build `ascendo` and run the
            ctest tests matching that regex. Much quicker (a mutant killed by its first
            test costs one target's build), but it sees only the tests listed.

Outcomes: killed (a test failed or timed out), survived (every test passed), stillborn
(the mutant does not compile; not counted in the kill rate). Kill rate = killed /
(total - stillborn).

The source file is always restored (try/finally, also on Ctrl-C and SIGTERM) and checked
clean with `git diff --quiet`; a mutant whose file has local changes is refused. Needs
python3 >= 3.11 (tomllib) and nothing else.
"""
import argparse
import datetime
import json
import os
import signal
import subprocess
import sys
import time
import tomllib

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
LIST = os.path.join(ROOT, "tools", "mutation", "mutants.toml")


class Interrupted(Exception):
    pass


def on_sigterm(signum, frame):
    raise Interrupted("signal %d" % signum)


def git(*args, check=True):
    return subprocess.run(["git", "-C", ROOT, *args], check=check, capture_output=True, text=True)


def load(path):
    with open(path, "rb") as f:
        data = tomllib.load(f)
    mutants = data["mutant"]
    seen = set()
    for m in mutants:
        for key in ("id", "file", "rationale"):
            if key not in m:
                raise SystemExit("mutant %r: missing %s" % (m.get("id"), key))
        if m["id"] in seen:
            raise SystemExit("duplicate mutant id " + m["id"])
        seen.add(m["id"])
        # One edit (original/replacement) or several applied together (edits = [...]).
        if "edits" not in m:
            m["edits"] = [{"original": m["original"], "replacement": m["replacement"]}]
    return mutants


def check_snippets(m):
    """The edited text of the mutated file; raises when a snippet is not found exactly once."""
    path = os.path.join(ROOT, m["file"])
    with open(path, encoding="utf-8") as f:
        text = f.read()
    out = text
    for e in m["edits"]:
        n = text.count(e["original"])
        if n != 1:
            raise ValueError("%s: snippet %r occurs %d times in %s" % (m["id"], e["original"], n, m["file"]))
        if e["original"] == e["replacement"]:
            raise ValueError("%s: replacement equals the original" % m["id"])
        out = out.replace(e["original"], e["replacement"])
    return text, out


def stop(p):
    """Stops the process group of p: SIGTERM first, so that ninja stops its compilers
    (each runs in a process group of its own) and removes their partial outputs; SIGKILL
    after 30 s."""
    try:
        os.killpg(p.pid, signal.SIGTERM)
        p.wait(timeout=30)
    except subprocess.TimeoutExpired:
        os.killpg(p.pid, signal.SIGKILL)
        p.wait()
    except ProcessLookupError:
        p.wait()


def run(cmd, timeout, log):
    """Runs cmd; returns (exit status or 'timeout', seconds)."""
    t0 = time.monotonic()
    with open(log, "a", encoding="utf-8") as f:
        f.write("$ " + " ".join(cmd) + "\n")
        f.flush()
        p = subprocess.Popen(cmd, stdout=f, stderr=subprocess.STDOUT, cwd=ROOT, start_new_session=True)
        try:
            rc = p.wait(timeout=timeout)
        except subprocess.TimeoutExpired:
            stop(p)
            rc = "timeout"
        except BaseException:
            stop(p)
            raise
    return rc, time.monotonic() - t0


def build(args, targets, log):
    cmd = ["cmake", "--build", args.build, "-j", str(args.jobs)]
    if targets:
        cmd += ["--target", *targets]
    rc, _ = run(cmd, args.build_timeout, log)
    return rc


def evaluate(args, m, log):
    """Builds and tests the tree as it is; returns (outcome, detail)."""
    if args.fast:
        # Target by target, in the listed order (cheapest first): a mutant killed by its
        # first test costs one build of that test only.
        tests = list(m.get("tests", []))
        if not tests and not m.get("ctest"):
            raise ValueError("%s: --fast needs `tests` or `ctest`" % m["id"])
        built = 0
        for exe in tests:
            rc = build(args, [exe], log)
            if rc != 0:
                return ("stillborn", "build of %s failed (%s)" % (exe, rc)) if built == 0 else \
                       ("killed", "build of %s failed (%s) after others built" % (exe, rc))
            built += 1
            rc, _ = run([os.path.join(args.build, "tests", exe), "--gtest_brief=1", "--gtest_fail_fast"],
                        args.timeout, log)
            if rc != 0:
                return "killed", exe + (" timed out" if rc == "timeout" else " failed")
        if m.get("ctest"):
            rc = build(args, ["ascendo_cli"], log)
            if rc != 0:
                return ("stillborn" if built == 0 else "killed"), "build of ascendo failed (%s)" % rc
            rc, _ = run(["ctest", "--test-dir", args.build, "-R", m["ctest"], "-j", str(args.jobs),
                         "--timeout", str(args.timeout), "--stop-on-failure", "--output-on-failure"],
                        args.timeout * 4, log)
            if rc != 0:
                return "killed", "ctest -R '%s' failed (%s)" % (m["ctest"], rc)
        return "survived", "listed tests passed"
    rc = build(args, [], log)
    if rc != 0:
        return "stillborn", "build failed (%s)" % rc
    cmd = ["ctest", "--test-dir", args.build, "-j", str(args.jobs), "--timeout", str(args.timeout),
           "--stop-on-failure", "--output-on-failure"]
    for label in args.exclude_label:
        cmd += ["-LE", label]
    rc, _ = run(cmd, args.suite_timeout, log)
    if rc != 0:
        return "killed", "ctest failed (%s)" % rc
    return "survived", "whole suite passed"


def mutate_and_test(args, m, log):
    path = os.path.join(ROOT, m["file"])
    if git("diff", "--quiet", "--", m["file"], check=False).returncode != 0:
        raise SystemExit("%s has local changes: commit or stash them first" % m["file"])
    original, mutated = check_snippets(m)
    try:
        with open(path, "w", encoding="utf-8") as f:
            f.write(mutated)
        return evaluate(args, m, log)
    finally:
        # No second Ctrl-C may cut the restore short.
        old = signal.pthread_sigmask(signal.SIG_BLOCK, {signal.SIGINT, signal.SIGTERM})
        try:
            with open(path, "w", encoding="utf-8") as f:
                f.write(original)
        finally:
            signal.pthread_sigmask(signal.SIG_SETMASK, old)
        if git("diff", "--quiet", "--", m["file"], check=False).returncode != 0:
            raise SystemExit("FATAL: %s was not restored; run `git checkout -- %s`" % (m["file"], m["file"]))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build", default=os.path.join(ROOT, "build"), help="configured build directory (default build/)")
    ap.add_argument("--list", action="store_true", help="list the mutants, check their snippets, and exit")
    ap.add_argument("--only", default="", help="comma-separated mutant ids")
    ap.add_argument("--fast", action="store_true", help="build and run only each mutant's listed tests")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--timeout", type=int, default=600, help="per-test (or per-executable) timeout, s")
    ap.add_argument("--build-timeout", type=int, default=3600)
    ap.add_argument("--suite-timeout", type=int, default=7200)
    ap.add_argument("--exclude-label", action="append", default=[], help="ctest label to skip (full mode)")
    ap.add_argument("--mutants", default=LIST)
    ap.add_argument("--no-baseline", action="store_true", help="skip the run on the unmutated tree")
    ap.add_argument("--resume", action="store_true",
                    help="keep the outcomes already in the result file (same commit and mode), run the rest")
    ap.add_argument("--json", default=None, help="result file (default BUILD/mutation-results.json)")
    args = ap.parse_args()
    args.build = os.path.abspath(args.build)

    mutants = load(args.mutants)
    if args.only:
        ids = set(args.only.split(","))
        unknown = ids - {m["id"] for m in mutants}
        if unknown:
            raise SystemExit("unknown mutant ids: " + ", ".join(sorted(unknown)))
        mutants = [m for m in mutants if m["id"] in ids]
    bad = []
    for m in mutants:
        try:
            check_snippets(m)
        except ValueError as e:
            bad.append(str(e))
    if args.list:
        for m in mutants:
            print("%-28s %-42s %s" % (m["id"], m["file"], m["rationale"]))
        print("%d mutants" % len(mutants))
        for b in bad:
            print("BAD:", b)
        return 1 if bad else 0
    if bad:
        raise SystemExit("\n".join(bad))
    if not os.path.isfile(os.path.join(args.build, "CMakeCache.txt")):
        raise SystemExit(args.build + " is not a configured build directory")

    signal.signal(signal.SIGTERM, on_sigterm)
    log = os.path.join(args.build, "mutation-log.txt")
    if not args.resume:
        open(log, "w").close()
    out_json = args.json or os.path.join(args.build, "mutation-results.json")
    commit = git("rev-parse", "HEAD").stdout.strip()
    started = datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds")
    results = []
    mode = "fast" if args.fast else "full"
    if args.resume and os.path.isfile(out_json):
        with open(out_json) as f:
            prev = json.load(f)
        if prev.get("commit") != commit or prev.get("mode") != mode:
            raise SystemExit("--resume: %s is from another commit or mode" % out_json)
        ids = {m["id"] for m in mutants}
        results = [r for r in prev["mutants"] if r["id"] in ids and r["outcome"] != "error"]
        done = {r["id"] for r in results}
        started = prev.get("started", started)
        print("resuming: %d outcomes kept" % len(results), flush=True)
        todo = [m for m in mutants if m["id"] not in done]
    else:
        todo = mutants

    print("mode %s, commit %s, %d mutants, build %s" % (mode, commit[:12], len(mutants), args.build), flush=True)
    if not args.no_baseline:
        # The unmutated tree must pass every test a mutant is measured against.
        base = {"id": "baseline", "tests": sorted({t for m in mutants for t in m.get("tests", [])}),
                "ctest": "|".join(sorted({m["ctest"] for m in mutants if m.get("ctest")}))}
        with open(log, "a") as f:
            f.write("\n==== baseline (no mutation)\n")
        outcome, detail = evaluate(args, base, log)
        print("baseline (no mutation): %s" % ("passes" if outcome == "survived" else detail), flush=True)
        if outcome != "survived":
            raise SystemExit("the unmutated tree does not pass its tests; see " + log)

    def write(done):
        killed = sum(r["outcome"] == "killed" for r in results)
        still = sum(r["outcome"] == "stillborn" for r in results)
        live = len(results) - still
        summary = {"commit": commit, "started": started, "mode": mode, "build": args.build,
                   "excluded_labels": args.exclude_label, "timeout_s": args.timeout,
                   "complete": done, "total": len(results), "killed": killed, "stillborn": still,
                   "survived": sum(r["outcome"] == "survived" for r in results),
                   "kill_rate": (killed / live) if live else None, "mutants": results}
        with open(out_json, "w", encoding="utf-8") as f:
            json.dump(summary, f, indent=2)
        return summary

    try:
        for i, m in enumerate(todo, len(results) + 1):
            with open(log, "a") as f:
                f.write("\n==== %s (%s)\n" % (m["id"], m["file"]))
            t0 = time.monotonic()
            outcome, detail = mutate_and_test(args, m, log)
            dt = time.monotonic() - t0
            results.append({"id": m["id"], "file": m["file"], "outcome": outcome, "detail": detail,
                            "seconds": round(dt, 1), "rationale": m["rationale"],
                            "edits": m["edits"], "tests": m.get("tests", []), "ctest": m.get("ctest", "")})
            print("[%2d/%d] %-28s %-9s %6.0f s  %s" % (i, len(mutants), m["id"], outcome, dt, detail), flush=True)
            write(False)
    except (KeyboardInterrupt, Interrupted):
        print("interrupted; the tree is restored", file=sys.stderr)
    s = write(len(results) == len(mutants))
    print()
    print("%-28s %-40s %-9s %s" % ("mutant", "file", "outcome", "detail"))
    for r in results:
        print("%-28s %-40s %-9s %s" % (r["id"], r["file"], r["outcome"], r["detail"]))
    rate = "n/a" if s["kill_rate"] is None else "%.1f %%" % (100 * s["kill_rate"])
    print("\n%s mode: %d mutants, %d killed, %d survived, %d stillborn; kill rate %s (killed / (total - stillborn))"
          % (mode, s["total"], s["killed"], s["survived"], s["stillborn"], rate))
    print("results:", out_json)
    return 0 if s["complete"] else 130


if __name__ == "__main__":
    sys.exit(main())
