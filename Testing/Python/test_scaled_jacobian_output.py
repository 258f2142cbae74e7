"""ScaledJacobian's Bézier output as a ParaView user meets it: the cells share their nodes, so
Extract Surface gives the outer boundary only; cell data MinScaledJacobian and Certified per
element, so Threshold finds the worst elements; output 3, the curved outer surface ParaView
shows on Apply."""
import math
import os

import pytest
from paraview import servermanager as sm
from paraview.simple import ExtractSurface, LoadPlugin, Threshold

LoadPlugin(os.environ["PILLOW_PLUGIN"], remote=False, ns=globals())
SRC = os.environ["PILLOW_SOURCE_DIR"]


def solids(path):
    return GSmoXMLReader(FileName=path)  # noqa: F821 (defined by LoadPlugin)


def outer_quads(sj):
    # Linear faces (level 0): one quad per outer element face.
    return sm.Fetch(ExtractSurface(Input=sj, NonlinearSubdivisionLevel=0)).GetNumberOfCells()


def test_pillowed_cube_surface_is_its_six_outer_faces():
    sj = ScaledJacobian(Input=solids(os.path.join(SRC, "Testing", "Data", "pillowed_cube.xml")))  # noqa: F821
    grid = sm.Fetch(sj, idx=0)
    # 7 trilinear cells: the core's 8 corners and the cube's 8, shared (not 7 x 8 = 56 points).
    assert (grid.GetNumberOfCells(), grid.GetNumberOfPoints()) == (7, 16)
    assert outer_quads(sj) == 6  # 42 with every cell's own points
    least = grid.GetCellData().GetArray("MinScaledJacobian")
    certified = grid.GetCellData().GetArray("Certified")
    values = sorted(least.GetValue(c) for c in range(7))
    # The core's SJ is 1, each frustum's least 1/sqrt(3) at its outer corners.
    assert values[:6] == pytest.approx([1 / math.sqrt(3)] * 6, abs=1e-9)
    assert values[6] == pytest.approx(1, abs=1e-12)
    assert [certified.GetValue(c) for c in range(7)] == [1] * 7
    worst = sm.Fetch(Threshold(Input=sj, Scalars=["CELLS", "MinScaledJacobian"], LowerThreshold=-1,
                               UpperThreshold=0.6, ThresholdMethod="Between"))
    assert worst.GetNumberOfCells() == 6


def test_sample_solids_surface_and_worst_element():
    sj = ScaledJacobian(Input=solids(os.path.join(SRC, "Data", "sample_solids.xml")))  # noqa: F821
    grid = sm.Fetch(sj, idx=0)
    table = sm.Fetch(sj, idx=1)
    row = {table.GetColumnName(c): table.GetColumn(c) for c in range(table.GetNumberOfColumns())}
    # The seven solids' elements: the core's 3^3 and each frustum's 3 x 3 x 3 (grid 6,6,6,6),
    # of which 3 x 3 face the outside.
    cells = grid.GetNumberOfCells()
    assert cells == int(row["Elements"].GetTuple1(0)) == 7 * 27
    assert outer_quads(sj) == 6 * 9
    least = grid.GetCellData().GetArray("MinScaledJacobian")
    # The cell holding the report's minimum is the one with the least value, and equals it.
    lowest = min(range(cells), key=least.GetValue)
    assert least.GetValue(lowest) == row["MinScaledJacobian"].GetTuple1(0)
    assert grid.GetCellData().GetArray("PatchId").GetValue(lowest) == row["MinScaledJacobianPatch"].GetTuple1(0)
    certified = grid.GetCellData().GetArray("Certified")
    assert sum(certified.GetValue(c) for c in range(cells)) == cells


def test_curved_surface_is_the_outer_boundary_subdivided():
    sj = ScaledJacobian(Input=solids(os.path.join(SRC, "Data", "sample_solids.xml")))  # noqa: F821
    curved = sm.Fetch(sj, idx=3)
    # The same tessellation as the display's Nonlinear Subdivision Level 3 on output 0.
    expected = sm.Fetch(ExtractSurface(Input=sj, NonlinearSubdivisionLevel=3)).GetNumberOfCells()
    assert curved.GetNumberOfCells() == expected > 54 * 64
    lo, hi = curved.GetPointData().GetScalars().GetRange()
    table = sm.Fetch(sj, idx=1)
    assert curved.GetPointData().GetScalars().GetName() == "ScaledJacobian"
    assert table.GetColumnByName("MinScaledJacobian").GetValue(0) - 1e-9 <= lo < hi <= 1
    sj.SurfaceSubdivision = 0
    assert sm.Fetch(sj, idx=3).GetNumberOfCells() == 54
