"""`pillow-cli check SOLIDS.xml --mesh MESH`: the fitting error of the solids against a mesh's
boundary vertices (distance to the solids' boundary over the mesh's bounding-box diagonal) and
the two-sided boundary distance and where each side's max is reached,
checked on the pillowed unit cube against meshes of the cube and of a cube scaled about its
centre (exact distances), from a tet mesh and from a closed surface; bad meshes give one line.
Quality and fitting error do not change when solids and mesh are scaled or moved far away.
"""
import itertools
import json
import math
import os
import re
import subprocess

import pytest
from vtkmodules.vtkFiltersSources import vtkCubeSource
from vtkmodules.vtkFiltersCore import vtkTriangleFilter
from vtkmodules.vtkIOGeometry import vtkSTLWriter

from pillow_test_meshes import kuhn_cube_grid, write_vtu

SRC = os.environ["PILLOW_SOURCE_DIR"]
CUBE = os.path.join(SRC, "Testing", "Data", "pillowed_cube.xml")
BAD = os.path.join(SRC, "Testing", "Data", "bad")
OUT = os.path.join(os.environ["PILLOW_TEST_OUT"], "check_mesh")
os.makedirs(OUT, exist_ok=True)
N = 4  # cells per cube edge of the tet mesh


def cube_tet_mesh(scale, place=lambda x: x):
    """The cube [0,1]^3 scaled about its centre, as N^3 cells of 6 tets (Kuhn split), each
    coordinate then mapped by place."""
    grid = kuhn_cube_grid(N, lambda c: place(0.5 + scale * (c - 0.5)))
    return write_vtu(grid, os.path.join(OUT, "cube_%g_%g.vtu" % (scale, place(0.0))))

def cube_surface(scale):
    """The same cube's surface as 12 triangles in an STL file."""
    box = vtkCubeSource()
    box.SetCenter(0.5, 0.5, 0.5)
    box.SetXLength(scale), box.SetYLength(scale), box.SetZLength(scale)
    tri = vtkTriangleFilter()
    tri.SetInputConnection(box.GetOutputPort())
    path = os.path.join(OUT, "cube_%g.stl" % scale)
    w = vtkSTLWriter()
    w.SetFileName(path)
    w.SetInputConnection(tri.GetOutputPort())
    assert w.Write()
    return path


def expected_error(scale, grid):
    """RMS and max distance of the scaled cube's boundary grid points to the unit cube's surface,
    over the scaled cube's diagonal: a point beyond the faces by (a, b, c) is at |(a, b, c)|, a
    point inside at its distance to the nearest face."""
    coords = [0.5 + scale * (c / grid - 0.5) for c in range(grid + 1)]
    d = []
    for p in itertools.product(coords, repeat=3):
        if any(c in (coords[0], coords[-1]) for c in p):
            outside = math.sqrt(sum(max(0.0, c - 1, -c) ** 2 for c in p))
            d.append(outside if outside > 0 else min(min(c, 1 - c) for c in p))
    diag = scale * math.sqrt(3)
    return math.sqrt(sum(x * x for x in d) / len(d)) / diag, max(d) / diag, len(d)


def check(*args, solids=CUBE):
    return subprocess.run([os.path.join(os.environ["PILLOW_BIN"], "pillow-cli"), "check", solids, *args],
                          capture_output=True, text=True, timeout=120)


def placed_solids(scale, shift):
    """pillowed_cube.xml with every control point x replaced by scale * x + shift."""
    with open(CUBE, encoding="utf-8") as f:
        text = f.read()
    place = lambda m: "\n".join(" ".join(repr(scale * float(v) + shift) for v in line.split())
                                for line in m.group(1).strip().splitlines())
    path = os.path.join(OUT, "cube_solids_%g_%g.xml" % (scale, shift))
    with open(path, "w", encoding="utf-8") as f:
        f.write(re.sub(r"(?<=<coefs geoDim=\"3\">)([^<]*)(?=</coefs>)", lambda m: "\n" + place(m) + "\n", text))
    return path


@pytest.mark.parametrize("scale", [1.0, 1.1, 0.9])
@pytest.mark.parametrize("kind", ["tets", "surface"])
def test_fitting_error_against_a_scaled_cube(kind, scale):
    mesh = cube_tet_mesh(scale) if kind == "tets" else cube_surface(scale)
    r = check("--mesh", mesh)
    assert r.returncode == 0, r.stderr
    q = json.loads(r.stdout)
    assert q["min_scaled_jacobian"] == pytest.approx(1 / math.sqrt(3), abs=1e-12)
    rms, mx, points = expected_error(scale, N if kind == "tets" else 1)
    tol = 1e-12 if kind == "tets" else 1e-7  # STL stores single-precision coordinates
    assert q["fitting_error_points"] == points
    assert q["fitting_error_rms_rel"] == pytest.approx(rms, abs=tol)
    assert q["fitting_error_max_rel"] == pytest.approx(mx, abs=tol)
    if scale == 1.1:
        assert q["fitting_error_max_rel"] == pytest.approx(0.05 / 1.1, abs=tol)  # the corners


# The solids' side of the two-sided distance (samples of the unit cube's faces to the scaled
# cube's triangles): inside the larger cube, every sample is 0.05 from its nearest face; outside
# the smaller one, the unit cube's corners are 0.05·√3 from its corners.
@pytest.mark.parametrize("scale,solid_to_mesh", [(1.0, 0.0), (1.1, 0.05), (0.9, 0.05 * math.sqrt(3))])
def test_two_sided_boundary_distance_against_a_scaled_cube(scale, solid_to_mesh):
    r = check("--mesh", cube_tet_mesh(scale))
    assert r.returncode == 0, r.stderr
    q = json.loads(r.stdout)
    b = q["boundary_distance_rel"]
    diag = scale * math.sqrt(3)
    assert b["mesh_to_solid_max"] == q["fitting_error_max_rel"]
    assert b["solid_to_mesh_max"] == pytest.approx(solid_to_mesh / diag, abs=1e-12)
    if scale >= 1:
        assert b["solid_to_mesh_rms"] == pytest.approx(solid_to_mesh / diag, abs=1e-12)
    else:
        assert 0.05 / diag < b["solid_to_mesh_rms"] < b["solid_to_mesh_max"]
    assert b["max"] == max(b["mesh_to_solid_max"], b["solid_to_mesh_max"])
    # Where: outside the unit cube, the larger cube's corners are the farthest vertices; inside
    # the smaller one, the unit cube's corners the farthest samples.
    at = q["boundary_distance_at"]
    if scale == 1.1:
        assert [abs(c - 0.5) for c in at["mesh_to_solid"]] == pytest.approx([0.55] * 3, abs=1e-12)
    if scale == 0.9:
        assert all(c in (0.0, 1.0) for c in at["solid_to_mesh"])


@pytest.mark.parametrize("name,problem", [
    ("torus.vtu", "boundary has genus 1"),
    ("hexahedra.vtu", "cell 0 is a hexahedron"),
    ("garbage.vtu", "Error parsing XML"),
    ("open.obj", "surface is not closed"),
    ("nan.vtu", "vertex 4 has a NaN coordinate"),
])
def test_bad_mesh_gives_one_line(name, problem):
    path = os.path.join(BAD, name)
    r = check("--mesh", path)
    assert r.returncode == 2 and r.stdout == ""
    assert r.stderr.startswith("pillow: %s: " % path) and r.stderr.count("\n") == 1, r.stderr
    assert problem in r.stderr


def test_missing_or_unknown_mesh_gives_one_line():
    r = check("--mesh", os.path.join(OUT, "missing.vtu"))
    assert (r.returncode, r.stderr) == (2, "pillow: %s: cannot read the file\n" % os.path.join(OUT, "missing.vtu"))
    r = check("--mesh", CUBE)
    assert r.returncode == 2
    assert r.stderr == "pillow: %s: no mesh reader for this file type (.vtu .vtp .vtk .stl .ply .obj)\n" % CUBE
    r = check("--mesh")
    assert r.returncode == 2 and r.stderr.startswith("pillow: check: unexpected argument '--mesh'")


@pytest.mark.parametrize("scale,shift", [(1e-6, 0.0), (1e6, 0.0), (1.0, 1e6)])
def test_quality_and_fitting_error_do_not_depend_on_units_or_position(scale, shift):
    place = lambda x: scale * x + shift
    r = check("--mesh", cube_tet_mesh(1.1, place), solids=placed_solids(scale, shift))
    assert r.returncode == 0, r.stderr
    q = json.loads(r.stdout)
    assert q["min_scaled_jacobian"] == pytest.approx(1 / math.sqrt(3), abs=1e-9)
    assert q["volume"] == pytest.approx(scale ** 3, rel=1e-9)
    assert (q["certified_positive"], q["uncertified_elements"]) == (True, 0)
    rms, mx, _ = expected_error(1.1, N)
    assert q["fitting_error_rms_rel"] == pytest.approx(rms, rel=1e-6)
    assert q["fitting_error_max_rel"] == pytest.approx(mx, rel=1e-6)


HOSTILE_TET = ('<Points><DataArray type="Float32" NumberOfComponents="3" format="ascii">0 0 0 1 0 0 0 1 0 0 0 1'
               '</DataArray></Points><Cells><DataArray type="Int64" Name="connectivity" format="ascii">0 1 2 3'
               '</DataArray><DataArray type="Int64" Name="offsets" format="ascii">4</DataArray>'
               '<DataArray type="UInt8" Name="types" format="ascii">10</DataArray></Cells>')


def hostile_vtu(piece, body=HOSTILE_TET, prolog=""):
    return ('<?xml version="1.0"?>\n%s<VTKFile type="UnstructuredGrid" version="1.0"><UnstructuredGrid>'
            '<Piece %s>%s</Piece></UnstructuredGrid></VTKFile>\n' % (prolog, piece, body))


# Files that made VTK's readers crash (deep nesting: a stack overflow; a vertex count of
# billions: std::length_error) or ask for gigabytes: refused from their headers, in one line.
@pytest.mark.parametrize("name,text,problem", [
    ("deep.vtu", hostile_vtu('NumberOfPoints="4" NumberOfCells="1"', "<a>" * 200000), "XML nested deeper than 32 levels"),
    ("laughs.vtu", hostile_vtu('NumberOfPoints="4" NumberOfCells="1"', prolog='<!DOCTYPE l [<!ENTITY l0 "lol">'
                               + "".join('<!ENTITY l%d "%s">' % (i, ("&l%d;" % (i - 1)) * 10) for i in range(1, 10))
                               + "]>"), "XML document type declarations (DTD, entities) are not read"),
    ("points.vtu", hostile_vtu('NumberOfPoints="1000000000" NumberOfCells="1"'),
     "declares 1000000000 points, more than its "),
    ("vertices.ply", "ply\nformat ascii 1.0\nelement vertex 4000000000\nproperty float x\nproperty float y\n"
                     "property float z\nend_header\n0 0 0\n", "declares 4000000000 vertices, more than its "),
    ("cells.vtk", "# vtk DataFile Version 3.0\nx\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 4 float\n"
                  "0 0 0 1 0 0 0 1 0 0 0 1\nCELLS 1500000000 7500000000\n4 0 1 2 3\n", "declares 1500000000 cells"),
], ids=lambda v: v if isinstance(v, str) and len(v) < 16 else "")
def test_hostile_mesh_file_gives_one_line(name, text, problem):
    path = os.path.join(OUT, "hostile_" + name)
    with open(path, "w") as f:
        f.write(text)
    r = check("--mesh", path)
    assert r.returncode == 2 and r.stdout == ""
    assert r.stderr.startswith("pillow: %s: " % path) and r.stderr.count("\n") == 1, r.stderr
    assert problem in r.stderr, r.stderr
