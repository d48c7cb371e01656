#!/usr/bin/env python3
"""Independent readers and writers agree with pillowref.

Usage (Debian's /usr/bin/python3, with python3-vtk9, python3-gmsh,
python3-meshio, python3-netcdf4): oracles.py PILLOWREF OUTDIR

1. pillowref refines a hex case and a quad case (--metrics) and writes each
   in every format: .vtu (ASCII, --binary, --zlib) and .vtk (ASCII and --binary), .msh, .inp, and
   .exo when built with Exodus II.
2. meshio reads every file: node and element counts, and the connectivity,
   equal those of the ASCII .vtu (so every named vertex permutation agrees
   with meshio's reading of the format).
3. VTK's vtkMeshQuality (Verdict) computes the scaled Jacobian of every
   element of every file (VTK's own readers for .vtu/.vtk, meshio's points
   in double precision for the others): it equals pillowref's
   verdict_scaled_jacobian cell data to 1e-9.
4. Gmsh reads the .msh: its element count, and the thesis's scaled Jacobian
   of every element from Gmsh's own Jacobians at the corners, equal ours
   (scaled_jacobian) to 1e-9.
5. The other way: VTK (legacy 5.1 ASCII and binary; XML inline binary,
   appended raw with zlib, appended base64), meshio (.vtu with zlib, legacy
   binary, MSH 2.2 and 4.1) and Gmsh (MSH 4.1 and 2.2) write the mesh, and
   `pillowref check` reads each, passes it against the grid, and reports the
   same element count; `pillowref quality` gives the same minimum scaled
   Jacobian.
"""
import json
import os
import subprocess
import sys

import numpy as np
import meshio
import vtk
from vtk.util.numpy_support import vtk_to_numpy, numpy_to_vtk, numpy_to_vtkIdTypeArray

CASES = {
    "hex": dict(grid="6x5x4", select="box:1:4,1:3,1:3", cell="hexahedron", vtk_type=12, corners=8),
    "quad": dict(grid="9x7", select="box:2:6,1:4", cell="quad", vtk_type=9, corners=4),
}
failures = []


def fail(msg):
    failures.append(msg)
    print("FAIL:", msg)


def run(*args):
    r = subprocess.run(list(args), capture_output=True, text=True)
    return r.returncode, r.stdout, r.stderr


def cells_of(m, kind):
    return np.concatenate([c.data for c in m.cells if c.type == kind])


def vtk_grid(points, cells, vtk_type):
    pts = vtk.vtkPoints()
    pts.SetDataTypeToDouble()
    pts.SetData(numpy_to_vtk(np.ascontiguousarray(points, dtype=np.float64), deep=True))
    g = vtk.vtkUnstructuredGrid()
    g.SetPoints(pts)
    n = cells.shape[1]
    conn = np.hstack([np.full((len(cells), 1), n), cells]).astype(np.int64).ravel()
    ca = vtk.vtkCellArray()
    ca.SetCells(len(cells), numpy_to_vtkIdTypeArray(conn, deep=True))
    g.SetCells(vtk_type, ca)
    return g


def verdict_sj(grid, vtk_type):
    q = vtk.vtkMeshQuality()
    q.SetInputData(grid)
    if vtk_type == 12:
        q.SetHexQualityMeasureToScaledJacobian()
    else:
        q.SetQuadQualityMeasureToScaledJacobian()
    q.Update()
    return vtk_to_numpy(q.GetOutput().GetCellData().GetArray("Quality"))


def vtk_read(path):
    r = vtk.vtkXMLUnstructuredGridReader() if path.endswith(".vtu") else vtk.vtkUnstructuredGridReader()
    r.SetFileName(path)
    if hasattr(r, "ReadAllScalarsOn"):
        r.ReadAllScalarsOn()
    r.Update()
    return r.GetOutput()


def gmsh_scaled_jacobians(path, dim):
    import gmsh
    gmsh.initialize()
    gmsh.option.setNumber("General.Terminal", 0)
    gmsh.open(path)
    etype = 5 if dim == 3 else 3
    tags, _ = gmsh.model.mesh.getElementsByType(etype)
    # The element's vertices in Gmsh's reference coordinates ([-1,1]^3 hex, [-1,1]^2 quad).
    ref = [(-1, -1, -1), (1, -1, -1), (1, 1, -1), (-1, 1, -1), (-1, -1, 1), (1, -1, 1), (1, 1, 1), (-1, 1, 1)] if dim == 3 else [(-1, -1, 0), (1, -1, 0), (1, 1, 0), (-1, 1, 0)]
    jac, _, _ = gmsh.model.mesh.getJacobians(etype, [c for p in ref for c in p])
    gmsh.finalize()
    j = np.array(jac).reshape(len(tags), len(ref), 3, 3)  # per element, per vertex: 9 values, column d = dx/dxi_d
    j = np.transpose(j, (0, 1, 3, 2))
    if dim == 2:
        j = j[:, :, :2, :2]
    cols = np.linalg.norm(j, axis=2)  # length of each column
    sj = np.linalg.det(j) / np.prod(cols, axis=2)
    return len(tags), sj.min(axis=1)


def main():
    pillowref, out = sys.argv[1], sys.argv[2]
    os.makedirs(out, exist_ok=True)
    for name, c in CASES.items():
        base = os.path.join(out, name)
        region = ["--grid", c["grid"], "--select", c["select"]]
        files = []
        for ext, flags in [(".vtu", []), ("-binary.vtu", ["--binary"]), ("-zlib.vtu", ["--zlib"]), (".vtk", []), ("-binary.vtk", ["--binary"]), (".msh", []), (".inp", []), (".exo", [])]:
            path = base + ext
            rc, so, se = run(pillowref, "refine", *region, "--metrics", "-q", "-o", path, *flags)
            if ext == ".exo" and "built without Exodus II" in se:
                print("Exodus II: this pillowref was built without it; .exo skipped")
                continue
            if rc != 0:
                fail("refine -o %s: exit %d %s" % (path, rc, se.strip()))
                continue
            files.append(path)
        ref = meshio.read(base + ".vtu")
        ref_cells = cells_of(ref, c["cell"])
        ours_v = np.asarray(ref.cell_data["verdict_scaled_jacobian"][0], dtype=float)
        ours_t = np.asarray(ref.cell_data["scaled_jacobian"][0], dtype=float)
        print("%s: %d elements, %d nodes; ours: min verdict SJ %.6f, min scaled Jacobian %.6f" % (name, len(ref_cells), len(ref.points), ours_v.min(), ours_t.min()))
        # 2 and 3: meshio and VTK read what we wrote.
        for path in files:
            m = meshio.read(path)
            cells = cells_of(m, c["cell"])
            if len(m.points) != len(ref.points) or cells.shape != ref_cells.shape or not np.array_equal(cells, ref_cells):
                fail("%s: meshio reads %d nodes and %s cells, not the .vtu's %d and %s (or a different connectivity)" % (path, len(m.points), cells.shape, len(ref.points), ref_cells.shape))
                continue
            if not np.allclose(m.points, ref.points, rtol=0, atol=1e-12):
                fail("%s: meshio's points differ from the .vtu's" % path)
            g = vtk_read(path) if path.endswith((".vtu", ".vtk")) else vtk_grid(m.points, cells, c["vtk_type"])
            if g.GetNumberOfCells() != len(ref_cells):
                fail("%s: VTK reads %d cells" % (path, g.GetNumberOfCells()))
                continue
            sj = verdict_sj(g, c["vtk_type"])
            err = np.abs(sj - ours_v).max()
            print("  %-22s meshio: %d %s, VTK: %d cells, Verdict scaled Jacobian min %.6f, largest difference from ours %.1e" % (os.path.basename(path), len(cells), c["cell"], g.GetNumberOfCells(), sj.min(), err))
            if err > 1e-9:
                fail("%s: vtkMeshQuality's scaled Jacobian differs from ours by %.3g" % (path, err))
        # 4: Gmsh
        n, sj = gmsh_scaled_jacobians(base + ".msh", 3 if name == "hex" else 2)
        err = np.abs(sj - ours_t).max() if n == len(ours_t) else float("inf")
        print("  gmsh: %d elements, scaled Jacobian from its corner Jacobians min %.6f, largest difference from ours %.1e" % (n, sj.min(), err))
        if err > 1e-9:
            fail("%s.msh: Gmsh's element count %d or corner scaled Jacobians differ from ours (%.3g)" % (base, n, err))
        # 5: their writers, our readers.
        written = []
        g = vtk_read(base + ".vtu")
        for tag, setup in [("vtk51-ascii.vtk", lambda w: w.SetFileTypeToASCII()), ("vtk51-binary.vtk", lambda w: w.SetFileTypeToBinary())]:
            w = vtk.vtkUnstructuredGridWriter()
            w.SetInputData(g)
            setup(w)
            w.SetFileName(base + "-" + tag)
            w.Write()
            written.append(base + "-" + tag)
        for tag, setup in [("xml-inline-binary.vtu", lambda w: (w.SetDataModeToBinary(), w.SetCompressorTypeToNone())),
                           ("xml-appended-raw-zlib.vtu", lambda w: (w.SetDataModeToAppended(), w.EncodeAppendedDataOff(), w.SetCompressorTypeToZLib())),
                           ("xml-appended-base64.vtu", lambda w: (w.SetDataModeToAppended(), w.EncodeAppendedDataOn(), w.SetCompressorTypeToNone())),
                           ("xml-inline-zlib-uint32.vtu", lambda w: (w.SetDataModeToBinary(), w.SetCompressorTypeToZLib(), w.SetHeaderTypeToUInt32()))]:
            w = vtk.vtkXMLUnstructuredGridWriter()
            w.SetInputData(g)
            setup(w)
            w.SetFileName(base + "-" + tag)
            w.Write()
            written.append(base + "-" + tag)
        for tag, kw in [("meshio.vtu", {}), ("meshio-binary.vtk", {"binary": True}), ("meshio22.msh", {"file_format": "gmsh22", "binary": False}), ("meshio41.msh", {"file_format": "gmsh", "binary": False})]:
            p = base + "-" + tag
            meshio.write(p, meshio.Mesh(ref.points, [(c["cell"], ref_cells)]), **kw)
            written.append(p)
        import gmsh
        for version in (4.1, 2.2):
            gmsh.initialize()
            gmsh.option.setNumber("General.Terminal", 0)
            gmsh.open(base + ".msh")
            gmsh.option.setNumber("Mesh.MshFileVersion", version)
            gmsh.option.setNumber("Mesh.Binary", 0)
            p = base + "-gmsh%s.msh" % str(version).replace(".", "")
            gmsh.write(p)
            gmsh.finalize()
            written.append(p)
        for p in written:
            report = p + ".check.json"
            rc, so, se = run(pillowref, "check", p, *region, "--json", report)
            if rc != 0:
                fail("pillowref check %s: exit %d %s\n%s" % (p, rc, se.strip(), so))
                continue
            r = json.load(open(report))
            rc, so, se = run(pillowref, "quality", p, "--json", p + ".quality.json")
            q = json.load(open(p + ".quality.json")) if rc == 0 else {}
            qmin = q.get("scaled_jacobian", {}).get("min")
            ok = r["elements"] == len(ref_cells) and r["ok"] and qmin is not None and abs(qmin - ours_t.min()) <= 1e-9
            print("  %-32s written by another program: pillowref check passes, %d elements, min scaled Jacobian %s" % (os.path.basename(p), r["elements"], qmin))
            if not ok:
                fail("%s: pillowref reads %d elements (expected %d), check ok %s, min scaled Jacobian %s (ours %.9f) %s" % (p, r["elements"], len(ref_cells), r["ok"], qmin, ours_t.min(), se.strip()))
    if failures:
        sys.exit("%d disagreements" % len(failures))
    print("VTK, Gmsh and meshio agree with pillowref on every file")


if __name__ == "__main__":
    main()
