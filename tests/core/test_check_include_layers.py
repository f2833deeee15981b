#!/usr/bin/env python3
"""check_include_layers.py on small header trees: an include of a higher layer, of a
peer on the same layer, a cycle, an undeclared folder and a relative include must each
fail; a tree whose includes all go down the layers must pass."""
import os
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
CHECKER = os.path.join(HERE, "check_include_layers.py")


class CheckIncludeLayers(unittest.TestCase):
    def run_on(self, headers):
        with tempfile.TemporaryDirectory() as root:
            for rel, includes in headers.items():
                path = os.path.join(root, "include", "ascendo", rel)
                os.makedirs(os.path.dirname(path), exist_ok=True)
                with open(path, "w", encoding="utf-8") as f:
                    f.write("#pragma once\n/// #include \"ascendo/io/in_a_comment.hpp\"\n")
                    f.write("#include <vector>\n")
                    f.writelines(f"#include {inc}\n" for inc in includes)
            r = subprocess.run([sys.executable, CHECKER, root], capture_output=True, text=True)
            return r.returncode, r.stdout

    def expect_failure(self, headers, *messages):
        rc, out = self.run_on(headers)
        self.assertEqual(rc, 1, out)
        for m in messages:
            self.assertIn(m, out)

    def test_includes_down_the_layers_pass(self):
        rc, out = self.run_on({
            "core/a.hpp": [],
            "environment/b.hpp": ['"ascendo/core/a.hpp"'],
            "vehicle/c.hpp": ["<ascendo/core/a.hpp>"],
            "io/d.hpp": ['"ascendo/environment/b.hpp"', '"ascendo/io/e.hpp"'],
            "io/e.hpp": [],
            "ascendo.hpp": ['"ascendo/io/d.hpp"'],
        })
        self.assertEqual(rc, 0, out)
        self.assertIn("io -> environment: 1", out)

    def test_higher_layer_and_cycle_fail(self):
        self.expect_failure({
            "environment/a.hpp": ['"ascendo/fit/b.hpp"'],
            "fit/b.hpp": ['"ascendo/environment/a.hpp"'],
        }, "environment (layer 1) includes ascendo/fit/b.hpp, a higher layer",
           "folder include cycle: environment -> fit -> environment")

    def test_peer_on_the_same_layer_fails(self):
        self.expect_failure({"vehicle/a.hpp": ['"ascendo/environment/b.hpp"'],
                             "environment/b.hpp": []}, "a peer on the same layer")

    def test_undeclared_folder_fails(self):
        self.expect_failure({"mission/a.hpp": ['"ascendo/core/b.hpp"'], "core/b.hpp": []},
                            "folder 'mission' is not in the declared layer order")

    def test_relative_include_fails(self):
        self.expect_failure({"core/a.hpp": ['"../fit/b.hpp"']}, "its layer cannot be checked")

    def test_including_the_umbrella_fails(self):
        self.expect_failure({"ascendo.hpp": [], "sim/a.hpp": ['"ascendo/ascendo.hpp"']},
                            "includes the umbrella header")


if __name__ == "__main__":
    unittest.main()
