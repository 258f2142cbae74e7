"""The one-step filter, "B-spline Solids from Tet Mesh" (XML name PillowSolids, pvpython
BsplineSolidsfromTetMesh): the chain's own stages
inside one filter give the very solids of the stage filters connected by hand, with the key
options set on it; a bad mesh gives one error."""
import os

import numpy as np
from paraview import servermanager as sm
from paraview.simple import LoadPlugin, OpenDataFile, OutputPort
from vtkmodules.util.numpy_support import vtk_to_numpy

LoadPlugin(os.environ["PILLOW_PLUGIN"], remote=False, ns=globals())
SRC = os.environ["PILLOW_SOURCE_DIR"]
GRID = [6, 6, 6, 4]


def control_points(proxy):
    solids = sm.Fetch(proxy).GetBlock(0)
    return [vtk_to_numpy(solids.GetBlock(b).GetPoints().GetData()) for b in range(solids.GetNumberOfBlocks())]


def test_one_step_gives_the_chains_solids():
    mesh = TetGenMesh(Input=OpenDataFile(os.path.join(SRC, "Data", "sample_ellipsoid_1280.stl")))  # noqa: F821
    one = BsplineSolidsfromTetMesh(Input=mesh, Grid=GRID)  # noqa: F821 (defined by LoadPlugin)
    start = PillowStart(Input=mesh, Grid=GRID)  # noqa: F821
    chain = SmoothFair(Input=TBSFit(Input=SurfaceFit(Input=OutputPort(start, 3))))  # noqa: F821
    ours, theirs = control_points(one), control_points(chain)
    assert len(ours) == len(theirs) == 7
    assert all(np.array_equal(a, b) for a, b in zip(ours, theirs))
    # Grid 6,6,6,4 at degree 3: the core 6^3 control points, each frustum 6 x 6 x 4.
    assert [len(a) for a in ours] == [216] + [144] * 6
    # Its defaults are run's (the stage filters'): the exposed ones read back as theirs.
    fresh = BsplineSolidsfromTetMesh(Input=mesh)  # noqa: F821
    assert list(fresh.Grid) == [0, 0, 0, 0] and fresh.Degree == 3
    assert fresh.JacobianTarget == SmoothFair(Input=start).JacobianTarget  # noqa: F821


def test_a_bad_mesh_gives_one_error(capfd):
    capfd.readouterr()
    one = BsplineSolidsfromTetMesh(Input=OpenDataFile(os.path.join(SRC, "Testing", "Data", "bad", "torus.vtu")))  # noqa: F821
    ScaledJacobian(Input=one).UpdatePipeline()  # noqa: F821
    errors = [line for line in capfd.readouterr().err.splitlines() if "ERR|" in line or "ERROR" in line]
    assert len(errors) == 1 and "boundary has genus 1" in errors[0], errors
    assert one.GetDataInformation().GetNumberOfPoints() == 0
