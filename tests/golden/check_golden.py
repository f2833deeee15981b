#!/usr/bin/env python3
"""Compares ascendo's JSON outputs with golden files recorded before a refactor.

    check_golden.py ASCENDO [--record]

Each run of manifest.json is executed with the given executable; its JSON output is
compared number by number with the golden file: |a - b| <= rel * max(|a|, |b|) + abs,
integers and strings exactly. `rel` is the run's, abs 1e-300, unless a `tolerances`
entry whose `prefix` starts the number's path gives its own `rel` and `abs`; paths
under an `exclude` prefix are not compared (ill-defined values, said why in the
manifest). A number that appears or disappears in a compared part is a
difference too. --record rewrites the golden files from the current executable: use it
only for a change of answers that its commit explains.
"""
import json
import math
import pathlib
import subprocess
import sys

HERE = pathlib.Path(__file__).resolve().parent
SRC = HERE.parent.parent


def run(exe, args):
    argv = [exe] + [a.replace("{src}", str(SRC)) for a in args]
    p = subprocess.run(argv, capture_output=True, text=True, timeout=300)
    if p.returncode != 0:
        raise SystemExit(f"{' '.join(argv)}: exit {p.returncode}\n{p.stderr}")
    return json.loads(p.stdout)


def leaves(node, prefix=""):
    """(dotted path, value) of every scalar below node."""
    if isinstance(node, dict):
        for k in sorted(node):
            yield from leaves(node[k], f"{prefix}.{k}" if prefix else k)
    elif isinstance(node, list):
        for i, v in enumerate(node):
            yield from leaves(v, f"{prefix}[{i}]")
    else:
        yield prefix, node


def select(doc, path):
    node = doc
    for part in path.split("."):
        if not isinstance(node, dict) or part not in node:
            return None
        node = node[part]
    return node


def compared(doc, spec):
    if spec["compare"] == "all":
        out = {}
        for p, v in leaves(doc):
            if not any(p == k or p.startswith(k + ".") for k in spec.get("ignore", [])):
                out[p] = v
        return out
    out = {}
    for path in spec["paths"]:
        node = select(doc, path)
        if node is None:
            out[path] = "<missing>"
            continue
        for p, v in leaves(node, path):
            out[p] = v
    return out


def tolerance(spec, path):
    for t in spec.get("tolerances", []):
        if path == t["prefix"] or path.startswith(t["prefix"] + ".") or path.startswith(t["prefix"] + "["):
            return t["rel"], t.get("abs", 1e-300)
    return spec["rel"], 1e-300


def excluded(spec, path):
    return any(path == e or path.startswith(e + ".") for e in spec.get("exclude", []))


def differences(got, want, spec):
    bad = []
    for p in sorted(set(got) | set(want)):
        if excluded(spec, p):
            continue
        rel, floor = tolerance(spec, p)
        if p not in got or p not in want:
            bad.append(f"{p}: {'missing now' if p not in got else 'new'}")
            continue
        a, b = got[p], want[p]
        if isinstance(a, bool) or isinstance(b, bool) or not isinstance(a, (int, float)) \
                or not isinstance(b, (int, float)):
            if a != b:
                bad.append(f"{p}: {a!r} (golden {b!r})")
        elif isinstance(a, int) and isinstance(b, int):
            if a != b:
                bad.append(f"{p}: {a} (golden {b})")
        elif not (math.isfinite(a) and math.isfinite(b)) or abs(a - b) > rel * max(abs(a), abs(b)) + floor:
            r = abs(a - b) / max(abs(a), abs(b), 1e-300)
            bad.append(f"{p}: {a!r} (golden {b!r}, relative difference {r:.2e} > {rel:g})")
    return bad


def main():
    if len(sys.argv) < 2:
        raise SystemExit(__doc__)
    exe, record = sys.argv[1], "--record" in sys.argv[2:]
    manifest = json.loads((HERE / "manifest.json").read_text())
    failures = 0
    for spec in manifest["runs"]:
        doc = run(exe, spec["args"])
        path = HERE / spec["file"]
        if record:
            kept = {p: v for p, v in compared(doc, spec).items() if not excluded(spec, p)}
            path.write_text(json.dumps(kept, indent=1, sort_keys=True) + "\n")
            print(f"recorded {spec['name']}")
            continue
        want = json.loads(path.read_text())
        bad = differences(compared(doc, spec), want, spec)
        print(f"{spec['name']}: {len(want)} values, {'OK' if not bad else f'{len(bad)} differ'}")
        for line in bad[:40]:
            print("  " + line)
        failures += bool(bad)
    passed = len(manifest["runs"]) - failures
    print(f"{passed} passed, {failures} failed")
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
