"""The Python module against the program's own outputs and against closed forms.

Run by CTest with the built module on PYTHONPATH and the program's path in VMBEAM_EXE.
"""
import json
import math
import os
import subprocess
import sys
import tempfile
import tomllib
import unittest

import numpy as np

import vmbeam

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
PAPER = os.path.join(ROOT, "meshes", "paper.toml")
EXE = os.environ["VMBEAM_EXE"]
SHORT = {"mesh.elements": 10, "solver.t_end": 0.002, "output.shape_times": [0.0, 0.001]}


def program(*args):
    r = subprocess.run([EXE, *args], capture_output=True, text=True, cwd=ROOT)
    return r


class Check(unittest.TestCase):
    def test_same_as_the_program(self):
        mine = vmbeam.check(PAPER)
        theirs = json.loads(program("check", "meshes/paper.toml", "--json").stdout)
        for key in ("mass_total", "thrust", "static_elongation", "wave_speed", "explicit_dt_limit"):
            self.assertEqual(mine[key], theirs[key], key)
        self.assertEqual(mine["modes"]["axial_rad_s"], theirs["modes"]["axial_rad_s"])

    def test_paper_numbers(self):
        c = vmbeam.check(PAPER)
        # M = m0 L (5.15) and the wave speed sqrt(EA / m0) of the paper's body.
        self.assertAlmostEqual(c["mass_total"], 0.011 * 100.0, delta=1e-12)
        self.assertAlmostEqual(c["wave_speed"], math.sqrt(30e6 * 7.53 / 0.011), delta=1e-6)

    def test_a_dict_deck_is_the_file(self):
        with open(PAPER, "rb") as f:
            deck = tomllib.load(f)
        self.assertEqual(vmbeam.check(deck), {**vmbeam.check(PAPER), "deck": "<dict>"})

    def test_set_overrides(self):
        c = vmbeam.check(PAPER, set={"mesh.elements": 20, "solver.method": "hht"})
        self.assertEqual(c["elements"], 20)


class Errors(unittest.TestCase):
    def test_bad_value_names_key_and_value(self):
        with self.assertRaises(vmbeam.InputError) as e:
            vmbeam.check(PAPER, set={"body.E": -1.0})
        self.assertEqual(e.exception.key, "body.E")
        self.assertEqual(e.exception.value, "-1")
        self.assertIn("positive", e.exception.reason)
        self.assertIsInstance(e.exception, ValueError)

    def test_same_message_as_the_program(self):
        with self.assertRaises(vmbeam.InputError) as e:
            vmbeam.run(PAPER, set={"solver.method": "rk4"})
        r = program("run", "meshes/paper.toml", "--set", 'solver.method="rk4"', "-o", tempfile.mkdtemp() + "/x")
        self.assertEqual(r.returncode, 2)
        self.assertEqual(r.stderr.strip(), "vmbeam: error: " + str(e.exception))

    def test_unknown_key_in_a_dict(self):
        with open(PAPER, "rb") as f:
            deck = tomllib.load(f)
        deck["body"]["lenght"] = 3.0
        with self.assertRaises(vmbeam.InputError) as e:
            vmbeam.check(deck)
        self.assertEqual(e.exception.key, "body.lenght")

    def test_value_toml_cannot_hold(self):
        with self.assertRaises(vmbeam.InputError) as e:
            vmbeam.check(PAPER, set={"body.E": object()})
        self.assertEqual(e.exception.key, "body.E")

    def test_missing_file(self):
        with self.assertRaises(vmbeam.InputError) as e:
            vmbeam.check("/nonexistent/deck.toml")
        self.assertEqual(e.exception.key, "DECK")


class Modes(unittest.TestCase):
    def test_free_free_bar(self):
        m = vmbeam.modes(PAPER, set={"mesh.elements": 200}, count=3)
        L, c = 100.0, math.sqrt(30e6 * 7.53 / 0.011)
        # w_k = k pi c / L, and on a uniform mesh the shapes are the sampled cosines.
        for k, w in enumerate(m["axial_rad_s"], start=1):
            self.assertAlmostEqual(w / (k * math.pi * c / L), 1.0, delta=1e-4)
        x, phi = m["x"], m["axial_shapes"][:, 0]
        exact = np.cos(math.pi * (x + L / 2) / L)
        scale = phi @ exact / (exact @ exact)
        self.assertLess(np.max(np.abs(phi - scale * exact)) / np.max(np.abs(phi)), 1e-9)
        self.assertEqual(m["lateral_shapes"].shape, (201, 3))

    def test_same_as_the_program(self):
        mine = vmbeam.modes(PAPER, count=2)
        theirs = json.loads(program("modes", "meshes/paper.toml", "--json", "--count", "2").stdout)
        self.assertEqual(mine["lateral_rad_s"], theirs["lateral_rad_s"])

    def test_bad_count(self):
        with self.assertRaises(vmbeam.InputError) as e:
            vmbeam.modes(PAPER, set={"mesh.elements": 4}, count=10)
        self.assertEqual(e.exception.key, "count")


class Run(unittest.TestCase):
    def test_same_as_the_program(self):
        r = vmbeam.run(PAPER, set=SHORT)
        with tempfile.TemporaryDirectory() as d:
            sets = ["--set", "mesh.elements=10", "--set", "solver.t_end=0.002", "--set", "output.shape_times=[0.0, 0.001]"]
            self.assertEqual(program("run", "meshes/paper.toml", *sets, "-o", d + "/o").returncode, 0)
            csv = np.genfromtxt(d + "/o/history.csv", delimiter=",", names=True)
            shapes = np.genfromtxt(d + "/o/shapes.csv", delimiter=",", names=True)
            with open(d + "/o/summary.json") as f:
                summary = json.load(f)
        self.assertEqual(set(r["history"]), set(csv.dtype.names))
        for name in csv.dtype.names:
            np.testing.assert_allclose(r["history"][name], csv[name], rtol=1e-11, atol=1e-300, err_msg=name)
        for name in shapes.dtype.names:
            np.testing.assert_allclose(r["shapes"][name], shapes[name], rtol=1e-11, atol=1e-300, err_msg=name)
        self.assertEqual(r["summary"]["steps"], summary["steps"])
        self.assertEqual(r["summary"]["elongation"]["max"], summary["elongation"]["max"])

    def test_mass_follows_the_burn(self):
        h = vmbeam.run(PAPER, set=SHORT)["history"]
        # M(t) = (m0 - mdot t) L (5.15).
        np.testing.assert_allclose(h["mass_total"], (0.011 - 0.004 * h["t"]) * 100.0, rtol=1e-12)


if __name__ == "__main__":
    unittest.main(verbosity=2)
