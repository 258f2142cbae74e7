"""The bundled models (../shared/data/models) through TetGenMesh in pvpython: every surface is
repaired where needed (moai, venus, igea cross themselves; spot.obj comes with split
vertices) and tetrahedralized with the surface as the mesh boundary; the tet meshes pass
validation unchanged."""
import os

import pytest
from paraview import servermanager as sm
from paraview.simple import Delete, LoadPlugin, OpenDataFile
from vtkmodules.vtkFiltersCore import vtkMassProperties, vtkTriangleFilter
from vtkmodules.vtkFiltersGeometry import vtkDataSetSurfaceFilter
from vtkmodules.vtkFiltersVerdict import vtkCellSizeFilter

LoadPlugin(os.environ["PILLOW_PLUGIN"], remote=False, ns=globals())  # defines TetGenMesh
MODELS = os.path.join(os.environ["PILLOW_SHARED_DIR"], "data", "models")

# Model -> (vertices, triangles) of the surface (models' README), crossing pairs repaired.
SURFACES = {
    "mannequin.ply": (11703, 23402, 0),
    "moai.ply": (10002, 20000, 2),
    "venus.ply": (50002, 100000, 26),
    "igea.ply": (8268, 16532, 1),
    "spot.obj": (11533, 23062, 0),
    "blub.obj": (10786, 21568, 0),
    "penguin.obj": (3362, 6720, 0),
}
TET_MESHES = {"hand.vtu": (7234, 29998), "octopus.vtu": (452, 1140)}


def run(name):
    reader = OpenDataFile(os.path.join(MODELS, name))
    mesh = TetGenMesh(Input=reader)
    mesh.UpdatePipeline()
    out = sm.Fetch(mesh)
    notes = out.GetFieldData().GetAbstractArray("InputNotes")
    Delete(mesh)
    Delete(reader)
    return out, [notes.GetValue(i) for i in range(notes.GetNumberOfValues())]


def volumes(grid):
    sizes = vtkCellSizeFilter()
    sizes.SetInputData(grid)
    sizes.ComputeVolumeOn()
    sizes.Update()
    v = sizes.GetOutput().GetCellData().GetArray("Volume")
    return [v.GetValue(i) for i in range(v.GetNumberOfTuples())]


@pytest.mark.parametrize("name", sorted(SURFACES))
def test_surface_is_tetrahedralized_inside_its_own_boundary(name):
    vertices, triangles, crossing = SURFACES[name]
    out, notes = run(name)
    assert out.GetNumberOfCells() > triangles  # every boundary triangle is a tet face
    surface = vtkDataSetSurfaceFilter()
    surface.SetInputData(out)
    surface.Update()
    boundary = surface.GetOutput()
    assert boundary.GetNumberOfPolys() == triangles
    assert boundary.GetNumberOfPoints() == vertices
    # The tets fill exactly the volume their boundary encloses, all positively.
    vol = volumes(out)
    assert min(vol) > 0
    tri = vtkTriangleFilter()
    tri.SetInputData(boundary)
    mass = vtkMassProperties()
    mass.SetInputConnection(tri.GetOutputPort())
    mass.Update()
    assert sum(vol) == pytest.approx(mass.GetVolume(), rel=1e-9)
    assert notes[-1].startswith("TetGen (pYzQq1.5a")
    if crossing:
        assert notes[0].startswith("repaired %d crossing triangle pairs" % crossing), notes
    if name == "spot.obj":
        assert notes[0].startswith("merged ") and notes[0].endswith(" duplicated vertices")


@pytest.mark.parametrize("name", sorted(TET_MESHES))
def test_tet_mesh_passes_unchanged(name):
    points, tets = TET_MESHES[name]
    out, notes = run(name)
    assert (out.GetNumberOfPoints(), out.GetNumberOfCells()) == (points, tets)
    assert notes == []
    assert min(volumes(out)) > 0


def test_needles_of_a_marching_cubes_surface_are_relaxed_or_collapsed(tmp_path):
    """Marching cubes leaves needles (two vertices nearly at one point, or one nearly on an
    edge) where the surface passes close to a lattice node; meshed, they make tets far too thin
    for a cube map. By default (SurfaceRelaxation 1: 11% of this ball's triangles are needles,
    over 1%) the surface is relaxed tangentially on itself first; with ShortEdgeShare 0.05 (and
    no relaxation) the short edges are collapsed instead; with neither, the needles stay."""
    import numpy as np
    from pillow_test_meshes import implicit_surface
    from vtkmodules.vtkFiltersCore import vtkImplicitPolyDataDistance
    path = str(tmp_path / "ball.stl")
    implicit_surface(lambda x, y, z: x * x + y * y + z * z - 0.7, (-1, 1) * 3, 24, path)  # 336 needles
    reader = OpenDataFile(path)
    reader.UpdatePipeline()
    distance = vtkImplicitPolyDataDistance()
    distance.SetInput(sm.Fetch(reader))
    settings = {"relaxed": dict(), "collapsed": dict(ShortEdgeShare=0.05, SurfaceRelaxation=0),
                "kept": dict(SurfaceRelaxation=0)}
    results = {}
    for name, props in settings.items():
        mesh = TetGenMesh(Input=reader, **props)  # noqa: F821 (added by LoadPlugin)
        mesh.UpdatePipeline()
        out = sm.Fetch(mesh)
        notes = out.GetFieldData().GetAbstractArray("InputNotes")
        notes = [notes.GetValue(i) for i in range(notes.GetNumberOfValues())]
        surface = vtkDataSetSurfaceFilter()
        surface.SetInputData(out)
        surface.Update()
        b = surface.GetOutput()
        pts = np.array([b.GetPoint(i) for i in range(b.GetNumberOfPoints())])
        tris = np.array([[b.GetCell(t).GetPointId(c) for c in range(3)] for t in range(b.GetNumberOfCells())])
        edges = np.linalg.norm(pts[tris[:, [1, 2, 0]]] - pts[tris], axis=2)
        vol = np.array(volumes(out))
        off = max(abs(distance.EvaluateFunction(p)) for p in pts)
        results[name] = (notes, edges.min() / edges.mean(), vol.min() / vol.mean(), off, len(tris))
        Delete(mesh)
    Delete(reader)
    kept_notes, kept_shortest, kept_thinnest, kept_off, kept_triangles = results["kept"]
    assert not any(n.startswith(("collapsed ", "relaxed ")) for n in kept_notes)
    assert kept_off < 1e-12 and kept_shortest < 0.05

    notes, shortest, thinnest, off, triangles = results["relaxed"]
    relaxed = [n for n in notes if n.startswith("relaxed ")]
    assert len(relaxed) == 1 and " vertices tangentially on the surface (11% of the triangles had a shape below 0.05;" in relaxed[0]
    assert not any(n.startswith("collapsed ") for n in notes)
    assert triangles == kept_triangles  # the same triangles, their vertices slid
    assert off < 1e-12  # on the input surface
    assert shortest > 0.2 and thinnest > 100 * kept_thinnest

    notes, shortest, thinnest, off, triangles = results["collapsed"]
    collapsed = [n for n in notes if n.startswith("collapsed ")]
    assert len(collapsed) == 1 and collapsed[0].endswith(" edges shorter than 0.05 of the mean edge length")
    assert int(collapsed[0].split()[1]) > 0 and triangles < kept_triangles
    assert shortest >= 0.05 and thinnest > 10 * kept_thinnest
