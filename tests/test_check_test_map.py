#!/usr/bin/env python3
"""check_test_map.py on small trees: a header without a row, a row for a header that does
not exist, a second row for one header, a row naming a missing test file and a row naming
no test at all must each fail; a tree where every header maps to existing tests passes."""
import os
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
CHECKER = os.path.join(HERE, "check_test_map.py")


class CheckTestMap(unittest.TestCase):
    def run_on(self, headers, tests, rows):
        with tempfile.TemporaryDirectory() as root:
            for rel in headers:
                path = os.path.join(root, "include", "ascendo", rel)
                os.makedirs(os.path.dirname(path), exist_ok=True)
                open(path, "w", encoding="utf-8").close()
            for rel in tests:
                path = os.path.join(root, rel)
                os.makedirs(os.path.dirname(path), exist_ok=True)
                open(path, "w", encoding="utf-8").close()
            os.makedirs(os.path.join(root, "tests"), exist_ok=True)
            with open(os.path.join(root, "tests", "README.md"), "w", encoding="utf-8") as f:
                f.write("# tests\n\n<!-- test-map begin -->\n| header | tests |\n|---|---|\n")
                f.writelines(f"| {h} | {t} |\n" for h, t in rows)
                f.write("<!-- test-map end -->\n")
            r = subprocess.run([sys.executable, CHECKER, root], capture_output=True, text=True)
            return r.returncode, r.stdout

    def expect_failure(self, headers, tests, rows, message):
        rc, out = self.run_on(headers, tests, rows)
        self.assertEqual(rc, 1, out)
        self.assertIn(message, out)

    def test_complete_map_passes(self):
        rc, out = self.run_on(["core/a.hpp", "sim/b.hpp"], ["tests/core/test_a.cpp"],
                              [("`core/a.hpp`", "`tests/core/test_a.cpp`"),
                               ("`sim/b.hpp`", "declarations only: `tests/core/test_a.cpp`")])
        self.assertEqual(rc, 0, out)
        self.assertIn("2 public headers", out)

    def test_header_without_row(self):
        self.expect_failure(["core/a.hpp", "core/b.hpp"], ["tests/t.cpp"],
                            [("`core/a.hpp`", "`tests/t.cpp`")],
                            "include/ascendo/core/b.hpp: no row")

    def test_row_for_missing_header(self):
        self.expect_failure(["core/a.hpp"], ["tests/t.cpp"],
                            [("`core/a.hpp`", "`tests/t.cpp`"), ("`core/gone.hpp`", "`tests/t.cpp`")],
                            "include/ascendo/core/gone.hpp does not exist")

    def test_second_row(self):
        self.expect_failure(["core/a.hpp"], ["tests/t.cpp"],
                            [("`core/a.hpp`", "`tests/t.cpp`"), ("`core/a.hpp`", "`tests/t.cpp`")],
                            "core/a.hpp has a second row")

    def test_missing_test_file(self):
        self.expect_failure(["core/a.hpp"], [], [("`core/a.hpp`", "`tests/core/test_a.cpp`")],
                            "test file tests/core/test_a.cpp does not exist")

    def test_row_naming_no_test(self):
        self.expect_failure(["core/a.hpp"], [], [("`core/a.hpp`", "covered elsewhere")],
                            "core/a.hpp names no test file")


if __name__ == "__main__":
    unittest.main()
