#!/usr/bin/env python3
"""Every file a public header names must exist in the source tree.

Scans include/ for references in comments and quoted includes:
  - headers, `x.hpp` / `dir/x.hpp` (ascendo's are all .hpp; resolved against the header's own directory,
    include/ascendo/ and include/);
  - documents, `docs/....md`, which must exist and be installed: CMakeLists.txt must
    install docs/ (the reader of an installed header finds them in share/doc/ascendo);
  - data, `data/...` (a pattern such as data/fits/*.json must match at least one file).
System includes (`#include <...>`) are skipped, and so are paths with a placeholder
part in capitals (`data/RELATIVE`, `docs/NAME.md`): they stand for any file. Exit status 1 lists every dangling
reference as file:line: reference.

    check_header_refs.py [--source DIR]      check the tree at DIR (default: the repo)
    check_header_refs.py --self-test         check the checker on a scratch tree
"""
import argparse
import glob
import os
import re
import sys
import tempfile

HEADER = re.compile(r"(?<![\w/.-])((?:[\w-]+/)*[\w-]+\.hpp)\b")
TREE = re.compile(r"(?<![\w.-])((?:docs|data)/[\w./*-]*[\w*])")
SYSTEM_INCLUDE = re.compile(r"^\s*#\s*include\s*<")
DOCS_INSTALL = re.compile(r"install\s*\(\s*DIRECTORY\s+docs/?\s")


PLACEHOLDER = re.compile(r"^[A-Z][A-Z_]*(\.\w+)?$")


def is_placeholder(ref):
    return any(PLACEHOLDER.match(part) and part.split(".")[0] != "README" for part in ref.split("/"))


def header_exists(ref, header_dir, include_dir):
    for base in (header_dir, os.path.join(include_dir, "ascendo"), include_dir):
        if os.path.isfile(os.path.join(base, ref)):
            return True
    return False


def tree_exists(ref, source):
    path = os.path.join(source, ref.rstrip("/."))
    if any(c in ref for c in "*?["):
        return bool(glob.glob(path))
    return os.path.exists(path)


def scan(source):
    """(problems, documents referenced) for the headers under source/include."""
    include_dir = os.path.join(source, "include")
    problems, docs = [], []
    for root, _, files in sorted(os.walk(include_dir)):
        for name in sorted(files):
            if not name.endswith(".hpp"):
                continue
            path = os.path.join(root, name)
            rel = os.path.relpath(path, source)
            with open(path, encoding="utf-8") as f:
                for number, line in enumerate(f, 1):
                    if SYSTEM_INCLUDE.match(line):
                        continue
                    for m in TREE.finditer(line):
                        ref = m.group(1)
                        if is_placeholder(ref):
                            continue
                        if ref.startswith("docs/"):
                            docs.append(ref)
                        if not tree_exists(ref, source):
                            problems.append(f"{rel}:{number}: {ref} does not exist")
                    for m in HEADER.finditer(line):
                        ref = m.group(1)
                        if not header_exists(ref, root, include_dir):
                            problems.append(f"{rel}:{number}: {ref} does not exist")
    return problems, docs


def check(source):
    problems, docs = scan(source)
    if docs:
        cmake = os.path.join(source, "CMakeLists.txt")
        text = open(cmake, encoding="utf-8").read() if os.path.isfile(cmake) else ""
        if not DOCS_INSTALL.search(text):
            problems.append(f"CMakeLists.txt: headers name {len(docs)} docs/ files (first {docs[0]}) "
                            "but docs/ is not installed")
    return problems


def self_test():
    """A tree with one reference of each kind resolving, then each one broken."""
    good = {
        "CMakeLists.txt": "install(DIRECTORY docs/ DESTINATION share/doc/x)\n",
        "docs/model.md": "",
        "data/fits/a.json": "",
        "include/ascendo/core/a.hpp": "#include <vector>\n#include \"ascendo/core/b.hpp\"\n"
                                      "/// see b.hpp, fit/c.hpp, docs/model.md and data/fits/*.json\n"
                                      "/// the file <embedded>/data/RELATIVE, docs/NAME.md\n",
        "include/ascendo/core/b.hpp": "",
        "include/ascendo/fit/c.hpp": "",
    }
    broken = [
        ("include/ascendo/core/a.hpp", "/// see fit/table_fit.hpp\n", "fit/table_fit.hpp"),
        ("include/ascendo/core/a.hpp", "/// see missing.hpp\n", "missing.hpp"),
        ("include/ascendo/core/a.hpp", "#include \"ascendo/core/gone.hpp\"\n", "ascendo/core/gone.hpp"),
        ("include/ascendo/core/a.hpp", "/// docs/none.md\n", "docs/none.md"),
        ("include/ascendo/core/a.hpp", "/// data/fits/*.csv\n", "data/fits/*.csv"),
        ("include/ascendo/core/a.hpp", "/// data/README.md\n", "data/README.md"),
        ("CMakeLists.txt", None, "docs/ is not installed"),
    ]
    failures = []
    with tempfile.TemporaryDirectory() as tmp:
        def write(files):
            for rel, text in files.items():
                path = os.path.join(tmp, rel)
                os.makedirs(os.path.dirname(path), exist_ok=True)
                with open(path, "w", encoding="utf-8") as f:
                    f.write(text)
        write(good)
        if check(tmp):
            failures.append(f"the good tree fails: {check(tmp)}")
        for rel, extra, expect in broken:
            write(good)
            if extra is None:
                write({rel: "# no install of the documents\n"})
            else:
                write({rel: good[rel] + extra})
            problems = check(tmp)
            if not any(expect in p for p in problems):
                failures.append(f"{expect!r} in {rel} not reported (got {problems})")
    for f in failures:
        print("self-test:", f)
    print("self-test:", "ok" if not failures else f"{len(failures)} failures")
    return 1 if failures else 0


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--source", default=os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
    ap.add_argument("--self-test", action="store_true")
    args = ap.parse_args()
    if args.self_test:
        return self_test()
    problems = check(os.path.abspath(args.source))
    for p in problems:
        print(p)
    print(f"{len(problems)} dangling references in include/" if problems else "every reference in include/ exists")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
