#!/usr/bin/env python3
"""Broken meshes for `pillowref check`, each with exactly one kind of defect.

Usage: broken_fixtures.py PILLOWREF OUTDIR

Refines a 6x6x6 grid on box 2:4,2:4,2:4 (pillowref's default smoothing),
checks that `pillowref check` passes it (exit 0) against the grid, and
against the same grid given as an original mesh file, then writes one copy
per defect into OUTDIR and checks that `pillowref check` fails it (exit 3)
with exactly the expected kinds of violation and the expected message:

  hanging-node   an element of a cell left whole split in two along axis 1:
                 its four new nodes hang on the neighbours' edges and faces
                 (kinds: hanging_node, and the non_conformal_face it makes)
  flipped        an element's bottom and top swapped (inverted_element)
  duplicated     an element listed twice (duplicate_element)
  missing        an interior element deleted (volume, and the hole's nodes:
                 boundary_node_off_domain)
  non-manifold   a third element on a face two elements share, its far face
                 inside one of them (non_manifold_face; its other faces lie
                 inside that element: non_conformal_face; the overlap: volume)
  wrong-count    a dual sheet through a selected cell split in two along its
                 whole length: conformal and positive, but the selected cells
                 it crosses hold 12 elements, not 8 (selected_cell_count)

Only the Python standard library: the meshes are legacy ASCII VTK, read and
written here independently of pillowref's own reader and writer.
"""
import json
import os
import subprocess
import sys

GRID, SELECT = "6x6x6", "box:2:4,2:4,2:4"

# VTK_HEXAHEDRON edges by reference axis (VTK file formats, linear cells).
AXIS_EDGES = {0: [(0, 1), (3, 2), (4, 5), (7, 6)], 1: [(0, 3), (1, 2), (4, 7), (5, 6)], 2: [(0, 4), (1, 5), (2, 6), (3, 7)]}
FACES = [(0, 1, 2, 3), (4, 5, 6, 7), (0, 1, 5, 4), (3, 2, 6, 7), (1, 2, 6, 5), (0, 3, 7, 4)]
OPPOSITE = {0: 1, 1: 0, 2: 3, 3: 2, 4: 5, 5: 4}


def read_vtk(path):
    tok = open(path).read().split()
    i = tok.index("POINTS")
    n = int(tok[i + 1])
    pts = [[float(v) for v in tok[i + 3 + 3 * k:i + 6 + 3 * k]] for k in range(n)]
    i = tok.index("CELLS")
    ncell, at, cells = int(tok[i + 1]), i + 3, []
    for _ in range(ncell):
        k = int(tok[at])
        cells.append([int(v) for v in tok[at + 1:at + 1 + k]])
        at += 1 + k
    data = {}
    i = tok.index("CELL_DATA")
    at = i + 2
    while at < len(tok) and tok[at] == "SCALARS":
        name = tok[at + 1]
        at += 4 if tok[at + 3] == "1" else 3
        at += 2  # LOOKUP_TABLE default
        data[name] = [float(v) for v in tok[at:at + ncell]]
        at += ncell
    return pts, cells, data


def write_vtk(path, pts, cells, data=None):
    with open(path, "w") as f:
        f.write("# vtk DataFile Version 3.0\nbroken fixture\nASCII\nDATASET UNSTRUCTURED_GRID\n")
        f.write("POINTS %d double\n" % len(pts))
        for p in pts:
            f.write("%.17g %.17g %.17g\n" % tuple(p))
        f.write("CELLS %d %d\n" % (len(cells), 9 * len(cells)))
        for c in cells:
            f.write("8 " + " ".join(map(str, c)) + "\n")
        f.write("CELL_TYPES %d\n" % len(cells) + "12\n" * len(cells))
        if data:
            f.write("CELL_DATA %d\n" % len(cells))
            for name, values in data.items():
                f.write("SCALARS %s int 1\nLOOKUP_TABLE default\n" % name + "".join("%d\n" % v for v in values))


def mid(pts, a, b):
    return [(x + y) / 2 for x, y in zip(pts[a], pts[b])]


def centroid(pts, cell):
    return [sum(pts[v][d] for v in cell) / 8 for d in range(3)]


def split(cell, axis, m):
    """The two halves of a hex cut across the edges of one axis; m(a, b) gives the midpoint node of edge (a, b)."""
    v = cell
    if axis == 0:
        return [[v[0], m(0, 1), m(3, 2), v[3], v[4], m(4, 5), m(7, 6), v[7]], [m(0, 1), v[1], v[2], m(3, 2), m(4, 5), v[5], v[6], m(7, 6)]]
    if axis == 1:
        return [[v[0], v[1], m(1, 2), m(0, 3), v[4], v[5], m(5, 6), m(4, 7)], [m(0, 3), m(1, 2), v[2], v[3], m(4, 7), m(5, 6), v[6], v[7]]]
    return [[v[0], v[1], v[2], v[3], m(0, 4), m(1, 5), m(2, 6), m(3, 7)], [m(0, 4), m(1, 5), m(2, 6), m(3, 7), v[4], v[5], v[6], v[7]]]


def on_boundary(p):
    return any(abs(x) < 1e-9 or abs(x - 6) < 1e-9 for x in p)


def face_owners(cells):
    owners = {}
    for e, c in enumerate(cells):
        for k, f in enumerate(FACES):
            owners.setdefault(frozenset(c[i] for i in f), []).append((e, k))
    return owners


def dual_sheet(cells, start, axis):
    """The hexes of the dual sheet through `start` normal to `axis`, with the axis each is crossed along; None if it crosses itself."""
    edge_hexes = {}
    for e, c in enumerate(cells):
        for a, edges in AXIS_EDGES.items():
            for i, j in edges:
                edge_hexes.setdefault(frozenset((c[i], c[j])), []).append((e, a))
    sheet, todo = {start: axis}, [start]
    while todo:
        e = todo.pop()
        for i, j in AXIS_EDGES[sheet[e]]:
            for o, a in edge_hexes[frozenset((cells[e][i], cells[e][j]))]:
                if o not in sheet:
                    sheet[o] = a
                    todo.append(o)
                elif sheet[o] != a:
                    return None
    return sheet


def fixtures(pts, cells, data):
    original = data["original_cell"]
    in_urz = data["in_urz"]
    per_cell = {}
    for e, c in enumerate(original):
        per_cell.setdefault(int(c), []).append(e)
    whole = [es[0] for c, es in sorted(per_cell.items()) if len(es) == 1]
    interior = [e for e, c in enumerate(cells) if not any(on_boundary(pts[v]) for v in c) and not in_urz[e]]
    owners = face_owners(cells)
    out = {}

    # hanging-node: split an element of a cell left whole, next to other elements.
    e = next(x for x in whole if sum(len(owners[frozenset(cells[x][i] for i in f)]) == 2 for f in FACES) >= 3)
    p, c = [list(q) for q in pts], [list(q) for q in cells]
    mids = {}

    def m(a, b):
        key = frozenset((c[e][a], c[e][b]))
        if key not in mids:
            p.append(mid(p, c[e][a], c[e][b]))
            mids[key] = len(p) - 1
        return mids[key]

    halves = split(cells[e], 1, m)
    c[e] = halves[0]
    c.append(halves[1])
    out["hanging-node"] = (p, c, {"hanging_node", "non_conformal_face"}, "is not one of its nodes")

    # flipped: bottom and top swapped.
    c = [list(q) for q in cells]
    e = interior[0]
    c[e] = c[e][4:] + c[e][:4]
    out["flipped"] = (pts, c, {"inverted_element"}, "non-positive Jacobian determinant at 8 of its 8 corners")

    # duplicated
    c = [list(q) for q in cells] + [list(cells[interior[1]])]
    out["duplicated"] = (pts, c, {"duplicate_element"}, "has the same nodes as")

    # missing
    c = [q for k, q in enumerate(cells) if k != interior[2]]
    out["missing"] = (pts, c, {"volume", "boundary_node_off_domain"}, "a gap or a missing element")

    # non-manifold: element b's face k is shared with a; c3 = b with its opposite face pulled inside b.
    b = next(x for x in interior if len(owners[frozenset(cells[x][i] for i in FACES[0])]) == 2)
    p = [list(q) for q in pts]
    cb = centroid(pts, cells[b])
    new = list(cells[b])
    for i in range(4):  # bottom face FACES[0] stays; top vertex i+4 moves 45% up the edge from i, 10% toward the centre
        f, g = pts[cells[b][i]], pts[cells[b][i + 4]]
        q = [fi + 0.45 * (gi - fi) for fi, gi in zip(f, g)]
        p.append([qi + 0.1 * (ci - qi) for qi, ci in zip(q, cb)])
        new[i + 4] = len(p) - 1
    c = [list(q) for q in cells] + [new]
    out["non-manifold"] = (p, c, {"non_manifold_face", "non_conformal_face", "volume"}, "belongs to 3 elements")

    # wrong-count: a dual sheet through a selected cell that does not cross itself, split along it.
    for start in (x for x, u in enumerate(in_urz) if u):
        sheet = None
        for axis in range(3):
            sheet = dual_sheet(cells, start, axis)
            if sheet:
                break
        if sheet:
            break
    p, c = [list(q) for q in pts], []
    mids = {}
    for e, cell in enumerate(cells):
        if e not in sheet:
            c.append(list(cell))
            continue

        def m(a, b, cell=cell):
            key = frozenset((cell[a], cell[b]))
            if key not in mids:
                p.append(mid(p, cell[a], cell[b]))
                mids[key] = len(p) - 1
            return mids[key]

        c.extend(split(cell, sheet[e], m))
    out["wrong-count"] = (p, c, {"selected_cell_count"}, "is selected and holds 12 elements, not 8")
    return out


def check(pillowref, mesh, report, *extra):
    args = [pillowref, "check", mesh, "--json", report] + list(extra)
    run = subprocess.run(args, capture_output=True, text=True)
    if run.returncode not in (0, 3):
        sys.exit("pillowref check failed to run on %s (exit %d): %s" % (mesh, run.returncode, run.stderr.strip()))
    return run.returncode, json.load(open(report)), run.stdout


def main():
    pillowref, out = sys.argv[1], sys.argv[2]
    os.makedirs(out, exist_ok=True)
    base = os.path.join(out, "base.vtk")
    subprocess.run([pillowref, "refine", "--grid", GRID, "--select", SELECT, "-q", "-o", base], check=True)
    grid_args = ["--grid", GRID, "--select", SELECT]
    failures = []
    rc, rep, text = check(pillowref, base, os.path.join(out, "base.json"), *grid_args)
    if rc != 0:
        failures.append("the refined mesh fails check:\n" + text)
    pts, cells, data = read_vtk(base)

    # The same grid as an original mesh file, selection in its in_urz array.
    opts, ocells, urz = [], [], []
    for k in range(7):
        for j in range(7):
            for i in range(7):
                opts.append([float(i), float(j), float(k)])
    node = lambda i, j, k: i + 7 * (j + 7 * k)
    for k in range(6):
        for j in range(6):
            for i in range(6):
                ocells.append([node(i, j, k), node(i + 1, j, k), node(i + 1, j + 1, k), node(i, j + 1, k), node(i, j, k + 1), node(i + 1, j, k + 1), node(i + 1, j + 1, k + 1), node(i, j + 1, k + 1)])
                urz.append(1 if 2 <= i < 4 and 2 <= j < 4 and 2 <= k < 4 else 0)
    orig = os.path.join(out, "original.vtk")
    write_vtk(orig, opts, ocells, {"in_urz": urz})
    rc, rep, text = check(pillowref, base, os.path.join(out, "base-original.json"), "--original", orig)
    if rc != 0 or rep["selected_cells"] != 8:
        failures.append("the refined mesh fails check against %s:\n%s" % (orig, text))

    for name, (p, c, expected, message) in fixtures(pts, cells, data).items():
        path = os.path.join(out, name + ".vtk")
        write_vtk(path, p, c)
        rc, rep, text = check(pillowref, path, os.path.join(out, name + ".json"), *grid_args)
        found = {v["kind"] for v in rep["violations"]}
        messages = [v["message"] for v in rep["violations"]]
        if rc != 3:
            failures.append("%s: exit %d, expected 3" % (name, rc))
        if found != expected:
            failures.append("%s: kinds %s, expected %s\n%s" % (name, sorted(found), sorted(expected), text))
        if not any(message in msg for msg in messages):
            failures.append("%s: no violation says '%s'\n%s" % (name, message, text))
        if len(rep["violations"]) != sum(ch["violations"] for ch in rep["checks"]):
            failures.append("%s: the JSON's checks and violations disagree" % name)
        print("%-13s exit %d, %d violations: %s" % (name, rc, len(messages), ", ".join("%s %d" % (k, sum(v["kind"] == k for v in rep["violations"])) for k in sorted(found))))
    if failures:
        sys.exit("\n".join(failures))
    print("every broken fixture fails check with its own kind; the refined mesh passes")


if __name__ == "__main__":
    main()
