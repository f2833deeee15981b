#!/usr/bin/env python3
"""The folders of include/ascendo/ form layers; a header may include headers of its own
folder and of folders on lower layers only.

Layer order, lowest first (folders on one line are peers and may not include each other):

    0  core                  constants, units, frames, orbits, errors, the B-spline
    1  environment  vehicle  atmospheres and gravity; aerodynamics, stages, staging
    2  dynamics     fit      equations of motion; Ceres fits of tables to smooth models
    3  sim                   missions, the forward simulator, calibration
    4  opt                   direct collocation and its goals
    5  io                    case files and writers of results
    6  mpi                   samples over MPI processes (-DASCENDO_WITH_MPI=ON)

Headers directly under include/ascendo/ (umbrella headers) may include any folder and
may be included by none. The script parses every `#include` of include/ascendo/**,
builds the folder graph and fails (exit 1) on: an include of a folder on the same or a
higher layer, a cycle in the folder graph, a folder missing from the order above, or a
quoted include that is not written "ascendo/<folder>/<file>" (which could hide an edge).

Usage: check_include_layers.py [ROOT]   (ROOT: the directory holding include/ascendo;
default: the repository this script is in).
"""
import os
import re
import sys

LAYERS = [
    ("core",),
    ("environment", "vehicle"),
    ("dynamics", "fit"),
    ("sim",),
    ("opt",),
    ("io",),
    ("mpi",),
]
RANK = {folder: rank for rank, peers in enumerate(LAYERS) for folder in peers}
UMBRELLA = ""  # the folder name given to headers directly under include/ascendo/

INCLUDE = re.compile(r'^\s*#\s*include\s*([<"])([^>"]+)[>"]')


def read_edges(base):
    """(from_folder, to_folder, file, line) for every ascendo include, and the problems
    found while reading."""
    edges, problems = [], []
    for dirpath, dirnames, filenames in os.walk(base):
        dirnames.sort()
        for name in sorted(filenames):
            path = os.path.join(dirpath, name)
            rel = os.path.relpath(path, base).replace(os.sep, "/")
            folder = rel.split("/")[0] if "/" in rel else UMBRELLA
            with open(path, encoding="utf-8", errors="replace") as f:
                for lineno, line in enumerate(f, 1):
                    m = INCLUDE.match(line)
                    if not m:
                        continue
                    bracket, target = m.groups()
                    where = f"include/ascendo/{rel}:{lineno}"
                    if target.startswith("ascendo/"):
                        parts = target.split("/")
                        to = parts[1] if len(parts) > 2 else UMBRELLA
                        edges.append((folder, to, where, target))
                    elif bracket == '"':
                        problems.append(f"{where}: #include \"{target}\" is not written "
                                        "\"ascendo/<folder>/<file>\"; its layer cannot be checked")
    return edges, problems


def find_cycle(graph):
    """One cycle of the folder graph as a list of folders, or None."""
    state = {}  # 1: on the stack, 2: done
    stack = []

    def visit(node):
        state[node] = 1
        stack.append(node)
        for nxt in sorted(graph.get(node, ())):
            if state.get(nxt) == 1:
                return stack[stack.index(nxt):] + [nxt]
            if nxt not in state:
                found = visit(nxt)
                if found:
                    return found
        stack.pop()
        state[node] = 2
        return None

    for node in sorted(graph):
        if node not in state:
            found = visit(node)
            if found:
                return found
    return None


def label(folder):
    return folder if folder != UMBRELLA else "include/ascendo/ (umbrella)"


def check(root):
    base = os.path.join(root, "include", "ascendo")
    if not os.path.isdir(base):
        return [f"{base}: no such directory"], {}
    edges, problems = read_edges(base)
    graph = {}
    for frm, to, where, target in edges:
        if frm == to:
            continue
        graph.setdefault(frm, {}).setdefault(to, []).append(where)
        if to == UMBRELLA:
            problems.append(f"{where}: {label(frm)} includes the umbrella header {target}")
            continue
        unknown = [f for f in (frm, to) if f != UMBRELLA and f not in RANK]
        if unknown:
            problems.append(f"{where}: folder '{unknown[0]}' is not in the declared layer order "
                            "(add it to LAYERS in tests/core/check_include_layers.py)")
            continue
        if frm == UMBRELLA:
            continue
        if RANK[to] >= RANK[frm]:
            how = "a peer on the same layer" if RANK[to] == RANK[frm] else "a higher layer"
            problems.append(f"{where}: {frm} (layer {RANK[frm]}) includes {target}, "
                            f"{how} ({to}, layer {RANK[to]})")
    cycle = find_cycle({k: set(v) for k, v in graph.items()})
    if cycle:
        problems.append("folder include cycle: " + " -> ".join(label(f) for f in cycle))
    return problems, graph


def main(argv):
    root = argv[1] if len(argv) > 1 else os.path.dirname(os.path.dirname(os.path.dirname(
        os.path.abspath(__file__))))
    print("declared layers, lowest first (a folder may include only lower layers):")
    for rank, peers in enumerate(LAYERS):
        print(f"  {rank}  {'  '.join(peers)}")
    problems, graph = check(root)
    print("folder graph (includer -> included: number of includes):")
    for frm in sorted(graph, key=lambda f: (RANK.get(f, -1), f)):
        for to in sorted(graph[frm], key=lambda f: (RANK.get(f, -1), f)):
            print(f"  {label(frm)} -> {label(to)}: {len(graph[frm][to])}")
    if problems:
        print(f"FAILED: {len(problems)} problem(s)")
        for p in problems:
            print("  " + p)
        return 1
    print("OK: acyclic, every include goes to a lower layer")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
