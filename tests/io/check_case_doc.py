#!/usr/bin/env python3
"""The key tables of docs/case-file.md and the schema of `ascendo schema` against the
key table the case reader uses (`ascendo schema --keys`).

    check_case_doc.py --ascendo PATH --doc docs/case-file.md [--write]

The document marks each section's table with a line `<!-- keys: SECTION -->` (`-`
for the top level) followed by a Markdown table. Every row of the reader's table
must appear in its section's table with the same type, unit, default, required flag,
range, example and description, and the document must list no key the reader
does not accept, in its tables or in its TOML examples. --write rewrites the marked tables from the reader's table (the prose around
them stays). The schema is checked to have one property per row, of the row's type,
with its bounds and required flag, whose example (if any) validates against it
(jsonschema), and no other property.
"""
import argparse
import json
import re
import subprocess
import sys
import tomllib

try:
    import jsonschema
except ImportError:  # the examples are then checked by test_io_case_keys alone
    jsonschema = None

MARK = re.compile(r"^<!-- keys: (\S+) -->$")
HEADER = "| key | type | unit | default | required | range | example | description |"


def cell(text):
    return (text or "—").replace("|", "\\|")


def render(rows):
    out = [HEADER, "|---|---|---|---|---|---|---|---|"]
    for r in rows:
        out.append("| `{}` | {} | {} | {} | {} | {} | {} | {} |".format(
            r["key"], r["type"], cell(r["unit"]), cell(r["default"] and "`" + r["default"] + "`"),
            "yes" if r["required"] else "no", cell(r["range"]), cell(r["example"] and "`" + r["example"] + "`"),
            cell(r["description"])))
    return out


def by_section(rows):
    sections = {}
    for r in rows:
        sections.setdefault(r["section"] or "-", []).append(r)
    return sections


def rewrite(doc_lines, sections, problems):
    """The document with every marked table replaced by the rendering of its rows."""
    out, seen, i = [], set(), 0
    while i < len(doc_lines):
        line = doc_lines[i]
        out.append(line)
        i += 1
        m = MARK.match(line)
        if not m:
            continue
        name = m.group(1)
        if name in seen:
            problems.append(f"section {name} is marked twice")
        seen.add(name)
        old = []
        while i < len(doc_lines) and doc_lines[i].startswith("|"):
            old.append(doc_lines[i])
            i += 1
        if name not in sections:
            keys = [re.match(r"\| `([^`]*)`", r).group(1) for r in old[2:] if re.match(r"\| `([^`]*)`", r)]
            problems.append(f"section {name}: the reader has no such section (keys listed: {', '.join(keys)})")
            out.extend(old)
            continue
        new = render(sections[name])
        doc_keys = {re.match(r"\| `([^`]*)`", r).group(1) for r in old[2:] if re.match(r"\| `([^`]*)`", r)}
        want_keys = {r["key"] for r in sections[name]}
        for k in sorted(want_keys - doc_keys):
            problems.append(f"section {name}: key {k} is accepted by the reader but missing from the document")
        for k in sorted(doc_keys - want_keys):
            problems.append(f"section {name}: key {k} is in the document but the reader does not accept it")
        if old != new and doc_keys == want_keys:
            for a, b in zip(old, new):
                if a != b:
                    problems.append(f"section {name}: the document has\n    {a}\n  the key table gives\n    {b}")
                    break
        out.extend(new)
    for name in sections:
        if name not in seen:
            problems.append(f"section {name}: no table in the document (add a line '<!-- keys: {name} -->')")
    return out


def check_examples(text, rows, problems):
    """Every ```toml block of the document parses and uses only keys of the reader."""
    known = {(r["section"], r["key"]) for r in rows}

    def walk(section, table, block):
        for name, value in table.items():
            if (section, name) not in known:
                problems.append(f"example {block}: key {section + '.' if section else ''}{name} is not a key of the reader")
                continue
            sub = name if not section else section + "." + name
            if isinstance(value, dict):
                walk(sub, value, block)
            elif isinstance(value, list) and value and all(isinstance(v, dict) for v in value):
                for v in value:
                    walk(sub, v, block)

    for n, block in enumerate(re.findall(r"```toml\n(.*?)```", text, re.S), 1):
        try:
            walk("", tomllib.loads(block), n)
        except tomllib.TOMLDecodeError as e:
            problems.append(f"example {n}: not valid TOML ({e})")


SCHEMA_TYPES = {"table": "object", "array of tables": "array", "number": "number", "integer": "integer",
                "boolean": "boolean", "string": "string", "array of numbers": "array"}


def check_schema(schema, rows, problems):
    if schema.get("$schema") != "https://json-schema.org/draft/2020-12/schema":
        problems.append("schema: $schema is not draft 2020-12")
    objects = {"": schema}  # section -> its object schema

    def visit(section, obj):
        if obj.get("additionalProperties") is not False:
            problems.append(f"schema: section '{section}' allows additional properties")
        for name, sub in obj.get("properties", {}).items():
            dotted = name if not section else section + "." + name
            if sub.get("type") == "object":
                objects[dotted] = sub
                visit(dotted, sub)
            elif sub.get("type") == "array" and sub.get("items", {}).get("type") == "object":
                objects[dotted] = sub["items"]
                visit(dotted, sub["items"])

    visit("", schema)
    listed = set()
    for r in rows:
        obj = objects.get(r["section"])
        where = (r["section"] + "." if r["section"] else "") + r["key"]
        if obj is None or r["key"] not in obj.get("properties", {}):
            problems.append(f"schema: key {where} is accepted by the reader but missing from the schema")
            continue
        listed.add((r["section"], r["key"]))
        prop = obj["properties"][r["key"]]
        if prop.get("type") != SCHEMA_TYPES[r["type"]]:
            problems.append(f"schema: {where} has type {prop.get('type')}, the reader reads a {r['type']}")
        if r["required"] != (r["key"] in obj.get("required", [])):
            problems.append(f"schema: {where} required={not r['required']}, the reader says {r['required']}")
        if r["unit"] and "[" + r["unit"] + "]" not in prop.get("description", ""):
            problems.append(f"schema: {where}: the description does not state the unit {r['unit']}")
        bounds = prop.get("items", prop) if r["type"] == "array of numbers" else prop
        for word in ("minimum", "exclusiveMinimum", "maximum", "exclusiveMaximum"):
            if word in bounds and not isinstance(bounds[word], (int, float)):
                problems.append(f"schema: {where}: {word} is not a number")
        for example in prop.get("examples", []):
            if jsonschema is not None:
                errors = list(jsonschema.Draft202012Validator(prop).iter_errors(example))
                if errors:
                    problems.append(f"schema: {where}: the example {example!r} does not validate: {errors[0].message}")
        has_bounds = any(w in bounds for w in ("minimum", "exclusiveMinimum", "maximum", "exclusiveMaximum"))
        if has_bounds != bool(re.match(r"^[\[(<>]", r["range"])):
            problems.append(f"schema: {where}: bounds {bounds} do not match the range '{r['range']}'")
    for section, obj in objects.items():
        for name in obj.get("properties", {}):
            if (section, name) not in listed:
                problems.append(f"schema: {section + '.' if section else ''}{name} is not a key of the reader")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--ascendo", required=True)
    ap.add_argument("--doc", required=True)
    ap.add_argument("--write", action="store_true")
    a = ap.parse_args()
    rows = json.loads(subprocess.run([a.ascendo, "schema", "--keys"], check=True, capture_output=True, text=True).stdout)
    schema = json.loads(subprocess.run([a.ascendo, "schema"], check=True, capture_output=True, text=True).stdout)
    with open(a.doc, encoding="utf-8") as f:
        lines = f.read().split("\n")
    problems = []
    new = rewrite(lines, by_section(rows), problems)
    if a.write:
        with open(a.doc, "w", encoding="utf-8") as f:
            f.write("\n".join(new))
        print(f"wrote the key tables of {a.doc} ({len(rows)} keys)")
        return 0
    check_schema(schema, rows, problems)
    check_examples("\n".join(lines), rows, problems)
    for p in problems:
        print("FAIL:", p)
    if problems:
        print(f"{a.doc}: rewrite the tables with {sys.argv[0]} --ascendo {a.ascendo} --doc {a.doc} --write")
        return 1
    print(f"{a.doc} and the schema list the {len(rows)} keys of the reader")
    return 0


if __name__ == "__main__":
    sys.exit(main())
