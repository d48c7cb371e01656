"""The Python module (issue 13), run by ctest (label python) with Debian's
/usr/bin/python3: refine, check and quality on numpy arrays agree with the
command line (same summary, same mesh, same messages), round-trip through
meshio, and refuse bad input with ValueError.

    PYTHONPATH=build/python PILLOWREF=build/pillowref /usr/bin/python3 -m unittest tests/python/test_pillowref.py
"""
import json
import os
import subprocess
import tempfile
import unittest

import meshio
import numpy as np

import pillowref

CLI = os.environ.get("PILLOWREF", "pillowref")
# SPEC §2 "these rules", Alternative D: the increase in transition-zone hexes (typed in from SPEC.md).
SPEC_D = {"cube": 264, "stair": 864, "tripod": 808, "chopped-odd": 1817, "chopped-even": 3072}


def cli(*args, check=True):
    return subprocess.run([CLI, *args], capture_output=True, text=True, check=check)


class Refine(unittest.TestCase):
    def test_a_box_is_the_mesh_and_summary_the_command_line_makes(self):
        m = pillowref.refine(shape=(12, 12, 12), select=["box:4:6,4:6,4:6"], alternative="D")
        self.assertTrue(m.ok)
        self.assertEqual(m.points.shape, (2523, 3))
        self.assertEqual(m.cells.shape, (2048, 8))
        with tempfile.TemporaryDirectory() as d:
            cli("refine", "--grid", "12x12x12", "--select", "box:4:6,4:6,4:6", "--smooth", "none", "-q",
                "-o", f"{d}/box.vtu", "--summary", f"{d}/box.json")
            with open(f"{d}/box.json") as f:
                self.assertEqual(json.load(f), m.summary)
            written = meshio.read(f"{d}/box.vtu")
        np.testing.assert_array_equal(written.points, m.points)
        np.testing.assert_array_equal(written.cells_dict["hexahedron"], m.cells)
        for name, values in m.cell_data.items():
            np.testing.assert_array_equal(written.cell_data[name][0], values)

    def test_table_3_1_agrees_with_the_command_line_and_spec(self):
        with tempfile.TemporaryDirectory() as d:
            for shape in SPEC_D:
                for alt in "ABCD":
                    m = pillowref.refine(shape=shape, alternative=alt)
                    cli("refine", "--shape", shape, "--alternative", alt, "--smooth", "none", "-q", "--summary", f"{d}/s.json",
                        check=False)
                    with open(f"{d}/s.json") as f:
                        s = json.load(f)
                    self.assertEqual(m.summary["tz_increase"], s["tz_increase"], (shape, alt))
                    self.assertEqual(m.summary["min_scaled_jacobian"], s["min_scaled_jacobian"], (shape, alt))
                self.assertEqual(pillowref.refine(shape=shape).summary["tz_increase"], SPEC_D[shape])

    def test_three_refinement_is_the_command_lines(self):
        m = pillowref.refine(shape=(6, 6, 6), select=["box:0:1,0:1,0:1"], refinement=3)
        self.assertTrue(m.ok)
        self.assertEqual(m.summary["refinement"], 3)
        self.assertEqual(m.summary["urz_elements"], 27)
        with tempfile.TemporaryDirectory() as d:
            cli("refine", "--grid", "6x6x6", "--select", "box:0:1,0:1,0:1", "--refinement", "3", "--smooth", "none",
                "-q", "--summary", f"{d}/r3.json")
            with open(f"{d}/r3.json") as f:
                self.assertEqual(json.load(f), m.summary)
        with self.assertRaisesRegex(ValueError, "expected 2 or 3"):
            pillowref.refine(shape=(4, 4), select=["box:1:2,1:2"], refinement=4)

    def test_a_2d_mask_and_node_coordinates(self):
        mask = np.zeros((6, 5), dtype=bool)
        mask[2:4, 1:3] = True
        m = pillowref.refine(shape=(6, 5), select=mask)
        self.assertEqual(m.cells.shape[1], 4)
        self.assertEqual(m.summary["urz_elements"], 16)
        nodes = np.array([[i * 1.5, j * 0.5] for j in range(6) for i in range(7)])
        graded = pillowref.refine(shape=(6, 5), select=mask, nodes=nodes)
        self.assertAlmostEqual(graded.points[:, 0].max(), 9.0)
        self.assertTrue(graded.ok)

    def test_bad_input_raises_the_command_lines_message(self):
        with self.assertRaises(ValueError) as e:
            pillowref.refine(shape=(4, 4, 4), select=["box:0:9,0:1,0:1"])
        message = cli("refine", "--grid", "4x4x4", "--select", "box:0:9,0:1,0:1", check=False).stderr.strip()
        self.assertEqual(message, "pillowref: error: " + str(e.exception))
        for bad in [dict(shape=(4, 4), select=[]), dict(shape=(4, 4), select=["box:0:1,0:1"], alternative="E"),
                    dict(shape=(4,), select=None), dict(shape="sphere"), dict(shape=(4, 4), select=np.ones((3, 3)))]:
            with self.assertRaises(ValueError):
                pillowref.refine(**bad)


class CheckAndQuality(unittest.TestCase):
    def test_meshio_round_trip_and_check(self):
        m = pillowref.refine(shape=(8, 8, 8), select=["sphere:4,4,4,2.5"], smooth="optimize")
        with tempfile.TemporaryDirectory() as d:
            m.to_meshio().write(f"{d}/m.vtu")
            back = meshio.read(f"{d}/m.vtu")
            np.testing.assert_array_equal(back.points, m.points)
            np.testing.assert_array_equal(back.cells_dict["hexahedron"], m.cells)
            report = pillowref.check(back.points, back.cells_dict["hexahedron"], original=(8, 8, 8), select=["sphere:4,4,4,2.5"])
            self.assertEqual(report["violations"], [])
            self.assertIn("every check passes", cli("check", f"{d}/m.vtu", "--grid", "8x8x8", "--select", "sphere:4,4,4,2.5").stdout)

    def test_every_thread_count_gives_the_same_mesh(self):
        one = pillowref.refine(shape=(8, 8, 8), select=["sphere:4,4,4,2.5"], smooth="optimize", threads=1)
        two = pillowref.refine(shape=(8, 8, 8), select=["sphere:4,4,4,2.5"], smooth="optimize", threads=2)
        np.testing.assert_array_equal(one.points, two.points)
        np.testing.assert_array_equal(one.cells, two.cells)
        with self.assertRaises(ValueError) as e:
            pillowref.refine(shape=(4, 4, 4), select=["box:0:1,0:1,0:1"], threads=-1)
        self.assertIn("--threads -1", str(e.exception))

    def test_check_names_what_is_wrong(self):
        m = pillowref.refine(shape=(6, 6, 6), select=["box:2:4,2:4,2:4"])
        broken = np.delete(m.cells, 0, axis=0)
        kinds = {v["kind"] for v in pillowref.check(m.points, broken, original=(6, 6, 6))["violations"]}
        self.assertIn("volume", kinds)
        three = pillowref.check(m.points, m.cells, original=(6, 6, 6), select=["box:2:4,2:4,2:4"], expect=3)
        self.assertIn("selected_cell_count", {v["kind"] for v in three["violations"]})
        with self.assertRaises(ValueError):
            pillowref.check(m.points, m.cells[:, :5])

    def test_quality_is_the_cell_data(self):
        m = pillowref.refine(shape=(10, 10), select=["sphere:5,5,3"])
        q = pillowref.quality(m.points, m.cells)
        np.testing.assert_allclose(q["scaled_jacobian"], m.cell_data["scaled_jacobian"], rtol=0, atol=1e-15)
        self.assertEqual(q["stats"]["scaled_jacobian"]["min"], m.summary["min_scaled_jacobian"])
        bad = m.points.copy()
        bad[0, 0] = np.nan
        with self.assertRaises(ValueError) as e:
            pillowref.quality(bad, m.cells)
        self.assertIn("not a finite number", str(e.exception))


if __name__ == "__main__":
    unittest.main()
