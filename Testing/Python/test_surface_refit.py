"""TBSFit's SurfaceRefit through pvpython: SurfaceFit hands on the faces its validity held
(field data HeldFaces) and its settings (SurfaceFitSettings: λs, μs, correction rounds and
reach); TBSFit with SurfaceRefit fits the held faces again after the 7 solids, then the solid
holding them, and the result stays certified. A HeldFaces naming no face is an error with an
empty output."""
import os

import pytest
from paraview import servermanager as sm
from paraview import simple

from pillow_test_meshes import small_ellipsoid

simple.LoadPlugin(os.environ["PILLOW_PLUGIN"], remote=False, ns=globals())
OUTER_FACE = 23  # PillowTopology's last face is on the outer boundary (the +Z frustum's)


@pytest.fixture(scope="module")
def surfaces():
    mesh = TetGenMesh(Input=small_ellipsoid(simple))  # noqa: F821 (added by LoadPlugin)
    part = PillowPartition(Input=mesh)  # noqa: F821
    curves = CurveFit(Input=part, Grid=[5, 5, 5, 4])  # noqa: F821
    fit = SurfaceFit(Input=curves, LambdaS=2e-4, ParameterCorrection=1, CorrectionReach=0.01)  # noqa: F821
    fit.UpdatePipeline()
    return fit


def with_held_faces(upstream, faces):
    """The stage's output with HeldFaces replaced (the solids block deep-copied)."""
    f = simple.ProgrammableFilter(Input=upstream)  # output type: same as input, a multiblock
    f.Script = """
from vtkmodules.vtkCommonCore import vtkIntArray
inp = self.GetInputDataObject(0, 0)
out = self.GetOutputDataObject(0)
solids = inp.GetBlock(0).NewInstance()
solids.DeepCopy(inp.GetBlock(0))
held = vtkIntArray()
held.SetName("HeldFaces")
for v in %r:
    held.InsertNextValue(v)
solids.GetFieldData().AddArray(held)
out.SetNumberOfBlocks(2)
out.SetBlock(0, solids)
out.SetBlock(1, inp.GetBlock(1))
""" % (list(faces),)
    return f


def solids_of(proxy):
    proxy.UpdatePipeline()
    return sm.Fetch(proxy).GetBlock(0)


def log_of(solids):
    return solids.GetFieldData().GetAbstractArray("Log").GetValue(0)


def test_surface_fit_hands_on_its_record(surfaces):
    solids = solids_of(surfaces)
    settings = solids.GetFieldData().GetArray("SurfaceFitSettings")
    assert settings.GetNumberOfComponents() == 4
    assert list(settings.GetTuple4(0)) == pytest.approx([2e-4, 1e-4, 1, 0.01], rel=1e-12)
    held = solids.GetFieldData().GetArray("HeldFaces")
    assert held is not None
    assert all(0 <= held.GetTuple1(i) < 24 for i in range(held.GetNumberOfTuples()))


def test_refit_fits_the_held_faces_again_and_stays_certified(surfaces):
    held = with_held_faces(surfaces, [OUTER_FACE])
    once = solids_of(TBSFit(Input=held, SurfaceRefit=0))  # noqa: F821
    refit = TBSFit(Input=held, SurfaceRefit=1)  # noqa: F821
    solids = solids_of(refit)
    assert "fitted again" not in log_of(once)
    assert "surfaces held by the sampled interior, fitted again: 1 fitted" in log_of(solids)
    assert "solids: the 1 holding them fitted again" in log_of(solids)
    stats = ScaledJacobian(Input=refit)  # noqa: F821
    stats.UpdatePipeline()
    row = sm.Fetch(stats, idx=1).GetRowData()
    assert row.GetArray("CertifiedPositive").GetValue(0) == 1
    assert row.GetArray("UncertifiedElements").GetValue(0) == 0
    # The face's block starts its second fit where the first left it: no worse a fit.
    fit_once = once.GetFieldData().GetArray("FittingErrorRMS").GetValue(0)
    assert solids.GetFieldData().GetArray("FittingErrorRMS").GetValue(0) <= fit_once * 1.01


def test_held_faces_naming_no_face_is_an_error(surfaces):
    bad = TBSFit(Input=with_held_faces(surfaces, [24]), SurfaceRefit=1)  # noqa: F821
    bad.UpdatePipeline()
    out = sm.Fetch(bad)
    assert out.GetNumberOfBlocks() == 0
