#!/usr/bin/env python3
"""The conformance kit and `pillowref diff`, end to end (issue 18).

Usage (Debian's /usr/bin/python3 with python3-meshio): conformance_kit.py PILLOWREF OUTDIR

1. `pillowref suite --level smoke` twice: the two kits are byte-identical.
2. Every case: the answers agree with the case's own files (cells.txt holds
   the selected cells, elements_per_cell.txt sums to the element count, each
   selected cell holds 2^D elements, the histogram of the other cells' counts
   above one is the transition zone's), the refine command of input.json run
   in the case folder rewrites reference.vtu byte for byte, and
   `diff reference.vtu --case .` says identical topology with status 0.
3. A copy written by meshio as legacy .vtk, with nodes and elements permuted
   and the cell data dropped: identical topology, status 0.
4. Another Alternative on the cube: "cells differ", status 3; other pass
   axes on the cube: "same counts, different patterns", status 3.
5. The reference with one hex removed: check violations (volume) reported,
   "cells differ", status 3; --json carries the verdict.
6. Bad input: a missing case, a malformed input.json, a kit into a folder
   that is not a kit: status 1, one line naming the file, nothing changed.
"""
import filecmp
import json
import os
import shutil
import subprocess
import sys

import numpy as np
import meshio

PR, OUT = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
failures = []


def fail(msg):
    failures.append(msg)
    print("FAIL:", msg)


def run(*args, cwd=None):
    p = subprocess.run([PR, *args], capture_output=True, text=True, cwd=cwd)
    return p.returncode, p.stdout, p.stderr


def same_tree(a, b):
    c = filecmp.dircmp(a, b)
    if c.left_only or c.right_only or c.diff_files or c.funny_files:
        return False
    # dircmp compares by os.stat signature first; compare contents explicitly.
    for f in c.common_files:
        if not filecmp.cmp(os.path.join(a, f), os.path.join(b, f), shallow=False):
            return False
    return all(same_tree(os.path.join(a, d), os.path.join(b, d)) for d in c.common_dirs)


shutil.rmtree(OUT, ignore_errors=True)
os.makedirs(OUT)
kit1, kit2 = os.path.join(OUT, "kit1"), os.path.join(OUT, "kit2")
for k in (kit1, kit2):
    rc, out, err = run("suite", "-o", k, "--level", "smoke")
    if rc != 0:
        fail(f"suite -o {k}: status {rc}: {err.strip()}")
        sys.exit(1)
if not same_tree(kit1, kit2):
    fail("two smoke kits differ")
else:
    print("PASS: two smoke kits are byte-identical")

kit = json.load(open(os.path.join(kit1, "kit.json")))
cases = [c["name"] for c in kit["cases"]]
if len(cases) < 8 or not any(c.startswith("table-3-1-") for c in cases) or not any(c.startswith("2d-") for c in cases):
    fail(f"the smoke kit's cases: {cases}")

for name in cases:
    d = os.path.join(kit1, name)
    inp = json.load(open(os.path.join(d, "input.json")))
    ans = json.load(open(os.path.join(d, "answers.json")))
    dim = inp["dimension"]
    cells = [tuple(map(int, l.split())) for l in open(os.path.join(d, "cells.txt")) if not l.startswith("#")]
    per = [l.split() for l in open(os.path.join(d, "elements_per_cell.txt")) if not l.startswith("#")]
    selected = {tuple(map(int, p[:dim])) for p in per if p[dim] == "1"}
    counts = [int(p[dim + 1]) for p in per]
    parents = [int(p[dim + 2]) for p in per]
    hist = {}
    for p in per:
        if p[dim] == "0" and int(p[dim + 2]) > 1:
            hist[p[dim + 2]] = hist.get(p[dim + 2], 0) + 1
    if len(cells) != inp["selected_cells"] or set(cells) != selected or len(cells) != ans["urz_cells"]:
        fail(f"{name}: cells.txt, input.json and elements_per_cell.txt disagree on the selection")
    if sum(counts) != ans["elements"] or sum(parents) != ans["elements"]:
        fail(f"{name}: elements_per_cell.txt sums to {sum(counts)} and {sum(parents)}, answers.json says {ans['elements']}")
    r = inp["refinement"]
    if any(int(p[dim + 1]) != r ** dim or int(p[dim + 2]) != r ** dim for p in per if p[dim] == "1"):
        fail(f"{name}: a selected cell does not hold {r}^D elements")
    # The summary's histogram also counts transition cells that stayed one element (INTERPRETATIONS I8).
    if hist != {k: v for k, v in ans["tz_histogram"].items() if k != "1"}:
        fail(f"{name}: the transition zone's histogram {ans['tz_histogram']} is not the cells' {hist}")
    if len(counts) != np.prod(inp["grid"]):
        fail(f"{name}: elements_per_cell.txt has {len(counts)} cells, the grid {np.prod(inp['grid'])}")
    command = inp["commands"]["refine"].split()[1:]
    command[command.index("-o") + 1] = "again.vtu"
    rc, out, err = run(*command, "-q", cwd=d)
    if rc != 0 or not filecmp.cmp(os.path.join(d, "again.vtu"), os.path.join(d, "reference.vtu"), shallow=False):
        fail(f"{name}: input.json's refine command does not reproduce reference.vtu (status {rc}) {err.strip()}")
    os.remove(os.path.join(d, "again.vtu")) if os.path.exists(os.path.join(d, "again.vtu")) else None
    rc, out, err = run("diff", "reference.vtu", "--case", ".", cwd=d)
    if rc != 0 or "verdict: identical topology" not in out:
        fail(f"{name}: diff of the reference with itself: status {rc}\n{out}{err}")
print(f"PASS: {len(cases)} cases: answers consistent, commands reproduce the references, self-diffs identical")

# 3. Renumbered through meshio.
rng = np.random.default_rng(18)
for name in ("table-3-1-cube-D", "example-2d-D"):
    d = os.path.join(kit1, name)
    m = meshio.read(os.path.join(d, "reference.vtu"))
    block = m.cells[0]
    perm = rng.permutation(len(m.points))
    inverse = np.empty_like(perm)
    inverse[perm] = np.arange(len(perm))
    conn = inverse[block.data][rng.permutation(len(block.data))]
    # The same element read from another starting corner (a rotation within meshio's vertex order).
    if block.type == "quad":
        conn = np.roll(conn, 1, axis=1)
    points = m.points[perm]
    out_file = os.path.join(OUT, name + "-renumbered.vtk")
    meshio.write(out_file, meshio.Mesh(points, [(block.type, conn)]), binary=False)
    rc, out, err = run("diff", out_file, "--case", d)
    if rc != 0 or "verdict: identical topology" not in out or "passes not compared" not in out:
        fail(f"{name}: renumbered copy: status {rc}\n{out}{err}")
    else:
        print(f"PASS: {name}: a renumbered meshio copy is identical topology")

# 4. Other refinements of the cube.
cube = os.path.join(kit1, "table-3-1-cube-D")
grid = "x".join(map(str, json.load(open(os.path.join(cube, "input.json")))["grid"]))
cells = os.path.join(cube, "cells.txt")
for extra, want in ((["--alternative", "B"], "cells differ"), (["--axes", "2,1,3"], "same counts, different patterns in")):
    other = os.path.join(OUT, "cube-" + "-".join(extra).replace(",", "") + ".vtu")
    rc, out, err = run("refine", "--grid", grid, "--select-file", cells, "--smooth", "none", "-q", "-o", other, *extra)
    rc, out, err = run("diff", other, "--case", cube, "--json", other + ".json")
    report = json.load(open(other + ".json")) if os.path.exists(other + ".json") else {}
    if rc != 3 or ("verdict: " + "") not in out or want not in out or want not in report.get("verdict", ""):
        fail(f"cube with {extra}: status {rc}, expected '{want}'\n{out}{err}")
    elif not report["differences"] or (extra[0] == "--alternative") != (report["first_pass_that_differs"] is not None):
        # Other pass axes keep every cell's count per created_pass: which pass differs is then unknown.
        fail(f"cube with {extra}: the JSON report's differing cells or first pass")
    else:
        print(f"PASS: cube with {' '.join(extra)}: {report['verdict']}, first pass {report['first_pass_that_differs']}")

# 5. A hex removed.
m = meshio.read(os.path.join(cube, "reference.vtu"))
block = m.cells[0]
broken = os.path.join(OUT, "cube-broken.vtu")
meshio.write(broken, meshio.Mesh(m.points, [(block.type, block.data[1:])]))
rc, out, err = run("diff", broken, "--case", cube)
if rc != 3 or "check of theirs" not in out or "volume" not in out or "verdict: 4 cells differ" not in out:
    fail(f"broken cube: status {rc}\n{out}{err}")
else:
    print("PASS: a hex removed: check's violations, the emptied cell and its 3 neighbours' patterns, status 3")

# 5b. Smoothing moves nodes, and may carry a transition element's centroid
# into the next cell; by original_cell (both files carry it) the smoothed
# mesh is the reference's topology in every case.
for name in cases:
    d = os.path.join(kit1, name)
    inp = json.load(open(os.path.join(d, "input.json")))
    command = inp["commands"]["refine"].split()[1:]
    command[command.index("-o") + 1] = os.path.join(OUT, name + "-smoothed.vtu")
    command[command.index("--smooth") + 1] = "optimize"
    rc, out, err = run(*command, "-q", cwd=d)
    rc, out, err = run("diff", os.path.join(OUT, name + "-smoothed.vtu"), "--case", ".", "--by", "original_cell", cwd=d)
    if rc != 0 or "verdict: identical topology" not in out or "original_cell cell data" not in out:
        fail(f"{name}: smoothed, by original_cell: status {rc}\n{out}{err}")
print("PASS: every smoke case smoothed (optimize) is identical topology by original_cell")
rc, out, err = run("diff", os.path.join(OUT, "table-3-1-cube-D-renumbered.vtk"), "--case", cube, "--by", "original_cell")
if rc != 1 or "no original_cell cell data" not in err or err.count("\n") != 1:
    fail(f"--by original_cell on a file without it: status {rc}: {err!r}")

# 6. Bad input.
rc, out, err = run("diff", broken, "--case", os.path.join(OUT, "no-such-case"))
if rc != 1 or "no-such-case" not in err or err.count("\n") != 1:
    fail(f"missing case: status {rc}: {err!r}")
bad_case = os.path.join(OUT, "bad-case")
shutil.copytree(cube, bad_case)
with open(os.path.join(bad_case, "input.json"), "w") as f:
    f.write('{"format": "pillowref-conformance-case 1", "grid": "ten"')
rc, out, err = run("diff", broken, "--case", bad_case)
if rc != 1 or "input.json" not in err or err.count("\n") != 1:
    fail(f"malformed input.json: status {rc}: {err!r}")
not_kit = os.path.join(OUT, "not-a-kit")
os.makedirs(not_kit)
with open(os.path.join(not_kit, "precious.txt"), "w") as f:
    f.write("keep me\n")
rc, out, err = run("suite", "-o", not_kit, "--level", "smoke")
if rc != 1 or "refusing" not in err or os.listdir(not_kit) != ["precious.txt"]:
    fail(f"suite into a folder that is not a kit: status {rc}: {err!r}, {os.listdir(not_kit)}")
leftovers = [f for f in os.listdir(OUT) if ".partial-" in f]
if leftovers:
    fail(f"temporary kit folders left behind: {leftovers}")
print("PASS: bad input refused with one line" if not failures else f"{len(failures)} FAILURES")
sys.exit(1 if failures else 0)
