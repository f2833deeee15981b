#!/usr/bin/env python3
"""Check the numbers quoted in the Markdown reports against the commands that make them.

A report marks its numbers with HTML comments, invisible when rendered:

    <!-- check sim: injection.inertial_speed_mps=8110.71 orbit.a_km=7367.6 -->
    <!-- check
    opt20: objective=1.75557 1000*({resimulated.injection.r_km}-{injection.r_km})=−19.9
    size: stages[0].propellant_kg=59614.06
    -->
    <!-- check sim: orbit.a_km=7367.6 unchecked: what the block's other numbers are -->
    <!-- unchecked: why the numbers of the next block are not produced by a command -->
    <!-- unchecked-section: why, for the rest of this section -->

A check entry is EXPR=SHOWN. EXPR is a path into the JSON of the named command (see
COMMANDS; `name:` switches the command for the entries after it), or an expression with
the paths in braces, `{path}` or `{other:path}`. SHOWN is the number exactly as the next
block of the document prints it (a space inside it written `_`). Two things must hold:
the value rounds to SHOWN at SHOWN's last digit, and SHOWN occurs in the block after the
comment. (EXPR=SHOWN~U also accepts a value within U of a rounding boundary, for a value
that lies closer to one than its stated numerical uncertainty U.) (the next paragraph, list or table). So a changed answer and an edited number
both fail.

Every block of a checked document that contains a digit (outside code, indented command
blocks, links and headings) must be covered by one of these comments; a number that no command makes is
marked `unchecked` with its reason (the paper's figure, a measured timing, a study
printed by a benchmark program). Commands run once each, two at a time.
"""
import argparse
import concurrent.futures
import decimal
import json
import os
import re
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "apps"))
from cli_json_check import lookup, report  # noqa: E402  (the same JSON paths as the CLI tests)

FITS = "data/fits"
PAYLOAD = ["--maximize", "payload"]

# name -> ascendo arguments. Each runs once per check, from the source directory.
COMMANDS = {
    "sim": ["simulate", "--json"],
    "sweep": ["sweep", "--azimuths", "0:90:15", "--json"],
    "sim_fits": ["simulate", "tests/data/cases/good_paper_smooth.toml", "--json"],
    "size": ["size", "--json"],
    "size_g98": ["size", "--g0", "9.8", "--json"],
    "size_inferred": ["size", "--dv", "9500", "--ve", "2158.2", "--g0", "9.8", "--json"],
    "opt10": ["optimize", "--json", "--fits", FITS, "--segments", "10"],
    "opt20": ["optimize", "--json", "--fits", FITS],
    "opt20c": ["optimize", "--json", "--fits", FITS, "--transcription", "compressed", "--sparsity", "structural"],
    "opt20r": ["optimize", "--json", "--fits", FITS, "--collocation", "radau"],
    "opt10r": ["optimize", "--json", "--fits", FITS, "--collocation", "radau", "--segments", "10"],
    "opt10r_mesh8": ["optimize", "--json", "--fits", FITS, "--collocation", "radau", "--segments", "10", "--mesh-tol", "1e-8"],
    "liftoff": ["optimize", "--json", "--fits", FITS, "--steer-from", "liftoff"],
    "bfm_kick": ["optimize", "data/cases/boosters_andoya.toml", "--json", "--fits", FITS, "--target", "perigee_km=250",
                 "--target", "apogee_km=800", "--maximize", "final-mass", "--cutoff-min", "30"],
    "bfm_liftoff": ["optimize", "data/cases/boosters_andoya.toml", "--json", "--fits", FITS, "--target", "perigee_km=250",
                    "--target", "apogee_km=800", "--maximize", "final-mass", "--cutoff-min", "30", "--steer-from", "liftoff"],
    "opt40": ["optimize", "--json", "--fits", FITS, "--segments", "40"],
    "opt80": ["optimize", "--json", "--fits", FITS, "--segments", "80"],
    "inf1000": ["optimize", "--json", "--fits", FITS, "--target", "circular_km=1000"] + PAYLOAD,
    "circ271": ["optimize", "--json", "--fits", FITS, "--target", "circular_km=271.56"],
    "cutoff2": ["optimize", "--json", "--fits", FITS, "--target", "circular_km=271.56", "--cutoff", "2=20"],
    "cutoff_last": ["optimize", "--json", "--fits", FITS, "--target", "circular_km=271.56",
                    "--maximize", "final-mass", "--cutoff-min", "50"],
    "incl40": ["optimize", "--json", "--fits", FITS, "--target", "circular_km=400",
               "--target", "inclination_deg=40", "--allow-yaw"] + PAYLOAD,
    "pa250x1000": ["optimize", "--json", "--fits", FITS, "--target", "perigee_km=250",
                   "--target", "apogee_km=1000"] + PAYLOAD,
    "table4": ["optimize", "--json", "--fits", FITS, "--target", "perigee_km=259.4",
               "--target", "apogee_km=1421.5"],
    "qa300": ["optimize", "--json", "--fits", FITS, "--target", "circular_km=400", "--max-q-alpha", "300"] + PAYLOAD,
    "qa150": ["optimize", "--json", "--fits", FITS, "--target", "circular_km=400", "--max-q-alpha", "150"] + PAYLOAD,
    "q50aoa5": ["optimize", "--json", "--fits", FITS, "--target", "circular_km=400", "--max-q-kpa", "50",
                "--max-aoa-deg", "5", "--aoa-stages", "1"] + PAYLOAD,
    "aoa3": ["optimize", "--json", "--fits", FITS, "--target", "circular_km=400", "--max-aoa-deg", "3"] + PAYLOAD,
    "aoa3s1": ["optimize", "--json", "--fits", FITS, "--target", "circular_km=400", "--max-aoa-deg", "3",
               "--aoa-stages", "1"] + PAYLOAD,
    "rate06": ["optimize", "--json", "--fits", FITS, "--max-pitch-rate-dps", "0.6"],
    "rate06_first": ["optimize", "--json", "--fits", FITS, "--max-pitch-rate-dps", "0.6", "--limit-backoff", "0"],
    "boosters_inplane": ["optimize", "data/cases/boosters_andoya.toml", "--json", "--fits", FITS,
                         "--target", "perigee_km=250", "--target", "apogee_km=800"] + PAYLOAD,
    "boosters_five": ["optimize", "data/cases/boosters_andoya.toml", "--json", "--fits", FITS,
                      "--allow-yaw", "--target", "perigee_km=250", "--target", "apogee_km=800",
                      "--target", "inclination_deg=89.8", "--target", "raan_deg=15.2",
                      "--target", "arg_perigee_deg=120"] + PAYLOAD,
}
for _h in ["271.56", "300", "400", "500", "600", "700"]:
    _key = _h.replace(".", "_")
    COMMANDS[f"direct{_key}"] = ["optimize", "--json", "--fits", FITS, "--target", f"circular_km={_h}"] + PAYLOAD
    COMMANDS[f"coast{_key}"] = COMMANDS[f"direct{_key}"] + ["--coast-max", "1500"]

MARKER = re.compile(r"<!--\s*(check|unchecked-section|unchecked)\b(.*?)-->", re.S)
SPACE = "[ \u00a0\u2009\u202f]"


def number_of(shown):
    """The value and the half unit of the last digit of a number as printed."""
    text = shown.replace("\u2212", "-").replace("_", "").lstrip("+")
    d = decimal.Decimal(text)
    return float(d), 0.5 * 10.0 ** d.as_tuple().exponent


def shown_pattern(shown):
    body = "".join(SPACE if c == "_" else re.escape(c) for c in shown)
    return re.compile(r"(?<![\d.])" + body + r"(?![\d]|\.\d)")


# A CVODE re-flight's numbers are known to its integration error only: any change of the
# flown program in its last bits (another machine's BLAS kernels in the collocation solve)
# moves them within it. Twice the error of the paper case's flight at the cases' rtol 1e-9,
# measured against rtol 1e-12 (docs/reproduction.md, the tolerance study: r 1.31 m,
# V 3.9 mm/s, flight angle 4.7e-5 deg, a 5.4 m, i 1.9e-6 deg; e from a over r ~ 6650 km),
# is the slack of a plain `resimulated.` path unless the entry states its own.
REFLIGHT_SLACK = {
    "r_km": 0.0026, "inertial_speed_mps": 0.0078, "speed_mps": 0.0078,
    "inertial_flight_angle_deg": 9.4e-5, "flight_angle_deg": 9.4e-5,
    "a_km": 0.0108, "perigee_alt_km": 0.0108, "apogee_alt_km": 0.0108, "e": 1.6e-6,
    "inclination_deg": 3.8e-6,
}


def default_slack(expr):
    cmd, _, path = expr.rpartition(":")
    if "{" in expr or not path.startswith("resimulated."):
        return 0.0
    return REFLIGHT_SLACK.get(path.rsplit(".", 1)[-1], 0.0)


class Entry:
    def __init__(self, doc, line, command, expr, shown, slack=None):
        self.doc, self.line, self.command, self.expr, self.shown = doc, line, command, expr, shown
        # the value's own numerical uncertainty, when stated
        self.slack = default_slack(expr) if slack is None else slack
        self.paths = []  # (command, path) pairs the expression reads
        if "{" in expr:
            for ref in re.findall(r"\{([^}]+)\}", expr):
                cmd, _, path = ref.rpartition(":")
                self.paths.append((cmd or command, path))
        else:
            cmd, _, path = expr.rpartition(":")
            self.paths.append((cmd or command, path))

    def where(self):
        return f"{self.doc}:{self.line}"

    def value(self, outputs):
        if "{" not in self.expr:
            cmd, path = self.paths[0]
            return float(lookup(outputs[cmd], path))
        values = iter(float(lookup(outputs[c], p)) for c, p in self.paths)
        code = re.sub(r"\{[^}]+\}", lambda _: repr(next(values)), self.expr)
        return float(eval(code, {"__builtins__": {}}, {"abs": abs, "min": min, "max": max}))


def parse_check_body(doc, line, body):
    body = body.split("unchecked:", 1)[0]  # a note on the block's other numbers
    entries, command = [], None
    for offset, text in enumerate(body.split("\n")):
        for token in text.split():
            if token.endswith(":") and "=" not in token:
                command = token[:-1]
                continue
            if "=" not in token:
                raise ValueError(f"{doc}:{line + offset}: '{token}' is not EXPR=SHOWN")
            expr, shown = token.rsplit("=", 1)
            shown, _, slack = shown.partition("~")
            if command is None and ":" not in expr.split("{")[0]:
                raise ValueError(f"{doc}:{line + offset}: no command named before '{token}'")
            entries.append(Entry(doc, line + offset, command, expr, shown, float(slack) if slack else None))
    return entries


def content_has_number(text):
    text = re.sub(r"`[^`]*`", "", text)
    text = re.sub(r"\]\([^)]*\)", "]", text)
    text = re.sub(r"!\[[^\]]*\]", "", text)
    return re.search(r"\d", text) is not None


def parse_document(path):
    """The check entries of a document, and the blocks with numbers that nothing covers."""
    lines = open(path, encoding="utf-8").read().split("\n")
    entries, problems = [], []
    pending = None          # marker waiting for its block: (kind, entries)
    section = None          # (heading level, reason) of an unchecked-section
    fence = False
    last_heading = 1
    i = 0
    while i < len(lines):
        line = lines[i]
        if line.startswith("```"):
            fence = not fence
            i += 1
            continue
        if fence or not line.strip():
            i += 1
            continue
        heading = re.match(r"(#+)\s", line)
        if heading:
            level = len(heading.group(1))
            if section and level <= section[0]:
                section = None
            last_heading = level
            i += 1
            continue
        if line.lstrip().startswith("<!--"):
            start = i
            text = line
            while "-->" not in text and i + 1 < len(lines):
                i += 1
                text += "\n" + lines[i]
            m = MARKER.search(text)
            i += 1
            if not m:
                continue
            kind, body = m.group(1), m.group(2)
            if kind == "unchecked-section":  # the section whose heading came last
                section = (last_heading, body.strip(": \n"))
            elif kind == "unchecked":
                pending = ("unchecked", [])
            else:
                try:
                    found = parse_check_body(path, start + 1, body)
                except ValueError as e:
                    problems.append(str(e))
                    found = []
                pending = ("check", found)
            continue
        start = i
        block = []
        while i < len(lines) and lines[i].strip() and not lines[i].startswith("```") \
                and not lines[i].lstrip().startswith("<!--") and not re.match(r"#+\s", lines[i]):
            block.append(lines[i])
            i += 1
        text = "\n".join(block)
        if pending:
            kind, found = pending
            for e in found:
                e.block = text
            entries.extend(found)
            pending = None
        elif section is None and content_has_number(text) and \
                not all(b.startswith("    ") for b in block):  # indented: commands
            problems.append(f"{path}:{start + 1}: numbers without a check or unchecked comment: "
                            f"{block[0][:70]!r}")
    return entries, problems


def run_commands(ascendo, source_dir, names, jobs):
    def run(name):
        r = subprocess.run([ascendo] + COMMANDS[name], cwd=source_dir, capture_output=True, text=True)
        try:
            doc = json.loads(r.stdout)
        except json.JSONDecodeError:
            doc = None
        return name, r.returncode, doc, r.stderr
    outputs, problems = {}, []
    with concurrent.futures.ThreadPoolExecutor(max_workers=jobs) as pool:
        for name, rc, doc, err in pool.map(run, sorted(names)):
            if doc is None:
                problems.append(f"command {name} ({' '.join(COMMANDS[name])}) exit {rc}, no JSON: {err[-300:]}")
                continue
            if isinstance(doc, dict):
                doc["exit_status"] = rc
            outputs[name] = doc
    return outputs, problems


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--ascendo", required=True, help="the ascendo executable")
    parser.add_argument("--source", required=True, help="source directory (commands run there)")
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("docs", nargs="+")
    args = parser.parse_args()

    entries, problems = [], []
    for d in args.docs:
        e, p = parse_document(os.path.join(args.source, d) if not os.path.isabs(d) else d)
        entries += e
        problems += p
    unknown = sorted({c for e in entries for c, _ in e.paths if c not in COMMANDS})
    for c in unknown:
        problems.append(f"unknown command '{c}' (not in COMMANDS)")
    needed = {c for e in entries for c, _ in e.paths if c in COMMANDS}
    outputs, run_problems = run_commands(args.ascendo, args.source, needed, args.jobs)
    problems += run_problems

    checked = 0
    for e in entries:
        if any(c not in outputs for c, _ in e.paths):
            continue
        try:
            value = e.value(outputs)
            shown_value, half_unit = number_of(e.shown)
        except (KeyError, IndexError, TypeError, ValueError, decimal.InvalidOperation, SyntaxError) as ex:
            problems.append(f"{e.where()}: {e.expr}: {ex!r}")
            continue
        checked += 1
        if abs(value - shown_value) > half_unit * (1.0 + 1e-9) + e.slack:
            problems.append(f"{e.where()}: {e.expr} = {value!r}, the document prints {e.shown}")
        if not shown_pattern(e.shown).search(e.block):
            problems.append(f"{e.where()}: {e.shown} (for {e.expr}) does not occur in the block after the comment")

    return report(problems, f"{checked} numbers checked against {len(outputs)} commands; "
                            f"{len(problems)} problems")


if __name__ == "__main__":
    sys.exit(main())
