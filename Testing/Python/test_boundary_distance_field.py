"""The fit filters' Partition output block carries point data BoundaryDistance: per vertex of an
outer block face its distance to that stage's solids (NaN elsewhere), whose largest value over
the outer vertices' diagonal is the stage's BoundaryDistanceMeshToSolid, reached at
BoundaryDistanceMeshToSolidAt. FitError beside it is every vertex's |H(u_i) - V_i|, whose RMS and
max over the vertices' diagonal are the stage's FittingErrorRMS and FittingErrorMax. The upstream
partition is left as it was, and each stage measures its own solids."""
import math
import os

import pytest
from paraview import servermanager as sm
from paraview import simple
from vtkmodules.util.numpy_support import vtk_to_numpy

from pillow_test_meshes import small_ellipsoid

simple.LoadPlugin(os.environ["PILLOW_PLUGIN"], remote=False, ns=globals())


@pytest.fixture(scope="module")
def chain():
    mesh = TetGenMesh(Input=small_ellipsoid(simple))  # noqa: F821 (added by LoadPlugin)
    part = PillowPartition(Input=mesh)  # noqa: F821
    curves = CurveFit(Input=part, Grid=[5, 5, 5, 4])  # noqa: F821
    surfaces = SurfaceFit(Input=curves)  # noqa: F821
    surfaces.UpdatePipeline()
    return part, sm.Fetch(curves), sm.Fetch(surfaces)


def distances(stage):
    """Per block: (points, BoundaryDistance, BlockCoords) of the stage's Partition block."""
    blocks = stage.GetBlock(1)
    out = []
    for b in range(blocks.GetNumberOfBlocks()):
        g = blocks.GetBlock(b)
        d = g.GetPointData().GetArray("BoundaryDistance")
        assert d is not None and d.GetNumberOfTuples() == g.GetNumberOfPoints()
        out.append((vtk_to_numpy(g.GetPoints().GetData()), vtk_to_numpy(d),
                    vtk_to_numpy(g.GetPointData().GetArray("BlockCoords"))))
    return out


@pytest.mark.parametrize("which", [1, 2])
def test_per_vertex_distance_gives_the_stage_max_and_where(chain, which):
    stage = chain[which]
    field = stage.GetBlock(0).GetFieldData()
    outer, largest, at = [], -1.0, None
    for b, (x, d, bc) in enumerate(distances(stage)):
        on_face = (bc[:, 2] == 0.0) if b > 0 else (bc[:, 2] != bc[:, 2])  # the core: none
        assert list(map(math.isnan, d)) == list(~on_face), "block %d" % b
        for p, v in zip(x[on_face], d[on_face]):
            assert v >= 0
            outer.append(p)
            if v > largest:
                largest, at = v, p
    lo = [min(p[c] for p in outer) for c in range(3)]
    hi = [max(p[c] for p in outer) for c in range(3)]
    expected = field.GetArray("BoundaryDistanceMeshToSolid").GetValue(0)
    assert largest / math.dist(lo, hi) == pytest.approx(expected, rel=1e-12)
    where = field.GetArray("BoundaryDistanceMeshToSolidAt")
    assert where.GetNumberOfComponents() == 3
    assert list(where.GetTuple3(0)) == pytest.approx(list(at), abs=1e-12)


@pytest.mark.parametrize("which", [1, 2])
def test_per_vertex_fit_error_gives_the_stage_rms_and_max(chain, which):
    stage = chain[which]
    field = stage.GetBlock(0).GetFieldData()
    blocks = stage.GetBlock(1)
    points, errors = [], []
    for b in range(blocks.GetNumberOfBlocks()):
        g = blocks.GetBlock(b)
        e = g.GetPointData().GetArray("FitError")
        assert e is not None and e.GetNumberOfTuples() == g.GetNumberOfPoints()
        points.extend(vtk_to_numpy(g.GetPoints().GetData()))
        errors.extend(vtk_to_numpy(e))
    assert not any(map(math.isnan, errors)) and sorted(errors)[0] >= 0
    diag = math.dist([min(p[c] for p in points) for c in range(3)],
                     [max(p[c] for p in points) for c in range(3)])
    rms = math.sqrt(math.fsum(e * e for e in errors) / len(errors))
    assert rms / diag == pytest.approx(field.GetArray("FittingErrorRMS").GetValue(0), rel=1e-12)
    assert sorted(errors)[-1] / diag == pytest.approx(field.GetArray("FittingErrorMax").GetValue(0), rel=1e-12)


def test_upstream_is_untouched_and_each_stage_measures_its_solids(chain):
    part, curves, surfaces = chain
    blocks = sm.Fetch(part)
    for b in range(blocks.GetNumberOfBlocks()):
        assert blocks.GetBlock(b).GetPointData().GetArray("BoundaryDistance") is None
        assert blocks.GetBlock(b).GetPointData().GetArray("FitError") is None
    after_curves = [d for _, d, _ in distances(curves)]
    after_surfaces = [d for _, d, _ in distances(surfaces)]
    changed = sum(int(((a != s) & (a == a)).sum()) for a, s in zip(after_curves, after_surfaces))
    assert changed > 0  # the surfaces moved the outer faces, and their distances with them
