#!/usr/bin/env python3
"""check_layers.py finds what it is meant to find: planted violations in a temporary tree."""
import os
import subprocess
import sys
import tempfile
import unittest

CHECKER = os.path.join(os.path.dirname(os.path.abspath(__file__)), "check_layers.py")


def run_on(files):
    with tempfile.TemporaryDirectory() as root:
        for rel, text in files.items():
            path = os.path.join(root, rel)
            os.makedirs(os.path.dirname(path), exist_ok=True)
            with open(path, "w", encoding="utf-8") as f:
                f.write(text)
        p = subprocess.run([sys.executable, CHECKER, root], capture_output=True, text=True)
        return p.returncode, p.stdout


class CheckLayers(unittest.TestCase):
    def test_clean_tree_passes(self):
        code, out = run_on({
            "include/softgrasp/fem/contact/a.hpp": '#include <vector>\n#include <Eigen/Core>\n'
                                                  '#include "softgrasp/fem/mesh/m.hpp"\n',
            "include/softgrasp/fem/mesh/m.hpp": '#include "softgrasp/core/types.hpp"\n',
            "src/softgrasp_studies/s.cpp": '#include <fmt/format.h>\n'
                                           '#include "softgrasp/io/mesh_file.hpp"\n',
        })
        self.assertEqual(code, 0, out)
        self.assertIn("0 violations", out)

    def test_upward_include_in_fem_is_caught(self):
        code, out = run_on({"src/softgrasp/fem/mesh/m.cpp":
                            '#include "softgrasp/fem/contact/plane_contact.hpp"\n'})
        self.assertEqual(code, 1)
        self.assertIn("m.cpp:1: module fem/mesh may not include fem/contact", out)

    def test_core_including_io_or_studies_is_caught(self):
        code, out = run_on({"src/softgrasp/grasp/g.cpp": '#include "softgrasp/io/mesh_file.hpp"\n'
                                                         '#include "softgrasp/studies/x.hpp"\n'})
        self.assertEqual(code, 1)
        self.assertIn("g.cpp:1: module grasp may not include io", out)
        self.assertIn("g.cpp:2: module grasp may not include studies", out)

    def test_third_party_type_in_a_public_header_is_caught(self):
        code, out = run_on({"include/softgrasp/wrench/w.hpp": '#include <nlohmann/json.hpp>\n',
                            "include/softgrasp/studies/s.hpp": '#include "contact_command.hpp"\n'})
        self.assertEqual(code, 1)
        self.assertIn("w.hpp:1: public header of wrench includes <nlohmann/json.hpp>", out)
        self.assertIn("s.hpp:1: a public header includes \"contact_command.hpp\"", out)
        self.assertIn("2 violations", out)


if __name__ == "__main__":
    unittest.main()
