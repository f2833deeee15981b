#!/usr/bin/env python3
"""tests/README.md maps every public header to the tests that check it.

Usage: check_test_map.py SOURCE_ROOT

Fails (exit 1) when a header under include/ascendo/ has no row in the table of
tests/README.md (the rows between the "<!-- test-map begin -->" and
"<!-- test-map end -->" markers), when a row names a header that does not exist, when a
header has two rows, or when a row's test column names a file (a backticked path under
tests/ or tools/) that does not exist. The first column of a row is the header, relative
to include/ascendo/, in backticks; the second lists the test files, in backticks, or says
"declarations only" and then names in backticks the test files that exercise it.
"""
import os
import re
import sys

BEGIN = "<!-- test-map begin -->"
END = "<!-- test-map end -->"
PATH = re.compile(r"`((?:tests|tools)/[^`\s]+)`")


def public_headers(root):
    base = os.path.join(root, "include", "ascendo")
    found = set()
    for folder, _, files in os.walk(base):
        for name in files:
            if name.endswith(".hpp"):
                found.add(os.path.relpath(os.path.join(folder, name), base).replace(os.sep, "/"))
    return found


def table_rows(readme):
    """(line number, header cell, test cell) of every data row between the markers."""
    rows = []
    inside = False
    for number, line in enumerate(readme.splitlines(), 1):
        if line.strip() == BEGIN:
            inside = True
            continue
        if line.strip() == END:
            inside = False
            continue
        if not inside or not line.lstrip().startswith("|"):
            continue
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) < 2 or set(cells[0]) <= set("-: "):
            continue  # the separator row
        m = re.fullmatch(r"`([^`]+\.hpp)`", cells[0])
        if not m:
            if cells[0].lower() == "header":
                continue  # the heading row
            rows.append((number, None, line))
            continue
        rows.append((number, m.group(1), cells[1]))
    return rows


def check(root):
    problems = []
    readme_path = os.path.join(root, "tests", "README.md")
    try:
        with open(readme_path, encoding="utf-8") as f:
            readme = f.read()
    except OSError as e:
        return [f"tests/README.md: cannot read: {e.strerror}"]
    if BEGIN not in readme or END not in readme:
        return [f"tests/README.md: the table markers {BEGIN} and {END} are missing"]
    headers = public_headers(root)
    seen = {}
    for number, header, tests in table_rows(readme):
        where = f"tests/README.md:{number}"
        if header is None:
            problems.append(f"{where}: a row whose first cell is not a `folder/name.hpp` header")
            continue
        if header in seen:
            problems.append(f"{where}: {header} has a second row (first at line {seen[header]})")
            continue
        seen[header] = number
        if header not in headers:
            problems.append(f"{where}: include/ascendo/{header} does not exist")
        paths = PATH.findall(tests)
        if not paths:
            problems.append(f"{where}: {header} names no test file")
        for p in paths:
            if not os.path.isfile(os.path.join(root, p)):
                problems.append(f"{where}: {header}: test file {p} does not exist")
    for header in sorted(headers - set(seen)):
        problems.append(f"include/ascendo/{header}: no row in the table of tests/README.md")
    return problems


def main(argv):
    if len(argv) != 2:
        print(__doc__.strip().splitlines()[2], file=sys.stderr)
        return 2
    problems = check(argv[1])
    for p in problems:
        print(p)
    if problems:
        print(f"{len(problems)} problem(s) in the header-to-test map")
        return 1
    print(f"{len(public_headers(argv[1]))} public headers, each mapped to existing tests")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
