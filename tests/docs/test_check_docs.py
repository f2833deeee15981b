#!/usr/bin/env python3
"""check_docs.py on small documents, with a stand-in for ascendo that prints fixed JSON:
a number that the command does not produce, a number missing from its block, and a
block with numbers and no comment must each fail; a matching document must pass."""
import os
import subprocess
import sys
import tempfile
import textwrap
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
CHECKER = os.path.join(HERE, "check_docs.py")
OUTPUT = '{"injection": {"inertial_speed_mps": 8110.705543, "r_km": 6649.7000004}, "stages": [{"t_s": 130.455708}]}'


class CheckDocs(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.TemporaryDirectory()
        self.ascendo = os.path.join(self.dir.name, "fake_ascendo")
        with open(self.ascendo, "w") as f:
            f.write(f"#!/bin/sh\ncat <<'EOF'\n{OUTPUT}\nEOF\n")
        os.chmod(self.ascendo, 0o755)

    def tearDown(self):
        self.dir.cleanup()

    def run_on(self, text):
        path = os.path.join(self.dir.name, "doc.md")
        with open(path, "w", encoding="utf-8") as f:
            f.write(textwrap.dedent(text))
        r = subprocess.run([sys.executable, CHECKER, "--ascendo", self.ascendo, "--source", self.dir.name, path],
                           capture_output=True, text=True)
        return r.returncode, r.stdout

    def expect_failure(self, text, message):
        rc, out = self.run_on(text)
        self.assertEqual(rc, 1, out)
        self.assertIn(message, out)

    def test_matching_numbers_pass(self):
        rc, out = self.run_on("""\
            # Report
            <!-- check sim: injection.inertial_speed_mps=8110.71 injection.r_km=6649.700
            1000*({injection.r_km}-6649.7)=+0.0 {stages[0].t_s}-130=0.46 -->
            | V | r | t |
            |---|---|---|
            | 8110.71 m/s | 6649.700 km | +0.0 m, 0.46 s |

            <!-- unchecked: the paper's figure -->
            The paper prints 8041.57 m/s.
            """)
        self.assertEqual(rc, 0, out)
        self.assertIn("4 numbers checked", out)

    def test_a_number_the_command_does_not_produce_fails(self):
        self.expect_failure("<!-- check sim: injection.inertial_speed_mps=8110.72 -->\nV = 8110.72 m/s.\n",
                            "the document prints 8110.72")

    def test_a_number_edited_in_the_text_only_fails(self):
        self.expect_failure("<!-- check sim: injection.inertial_speed_mps=8110.71 -->\nV = 8110.72 m/s.\n",
                            "does not occur in the block")

    def test_a_longer_number_is_not_a_match(self):
        self.expect_failure("<!-- check sim: injection.inertial_speed_mps=8110.71 -->\nV = 8110.715 m/s.\n",
                            "does not occur in the block")

    def test_numbers_without_a_comment_fail_unless_the_section_says_why(self):
        self.expect_failure("## Results\nThe injection speed is 8110.71 m/s.\n",
                            "numbers without a check or unchecked comment")
        self.expect_failure("""\
            ## Timings
            <!-- unchecked-section: measured timings -->
            The solve takes 0.42 s.

            ## Results
            The injection speed is 8110.71 m/s.
            """, ":6: numbers without")  # the section's reason ends at the next heading

    def test_an_unknown_command_or_path_fails(self):
        self.expect_failure("<!-- check nosuch: injection.r_km=6649.700 -->\nr = 6649.700 km.\n",
                            "unknown command 'nosuch'")
        self.expect_failure("<!-- check sim: injection.radius_km=6649.700 -->\nr = 6649.700 km.\n",
                            "injection.radius_km")


if __name__ == "__main__":
    unittest.main()
