"""CurveFit's KnotUniformShare through pvpython: below 1 the cube axes' knots follow the outer-face
data, every frustum carries the core's knots of the axes it spans (so shared faces keep one
grid), the layer's knots stay uniform, the later stages keep the knots, and the result is
certified. 1 gives the paper's uniform knots."""
import os
import sys

import pytest
from paraview import servermanager as sm
from paraview import simple

from pillow_test_meshes import small_ellipsoid

sys.path.insert(0, os.path.join(os.environ["PILLOW_SOURCE_DIR"], "Tools"))
from pillow_samples import frustum_face_axes  # noqa: E402

simple.LoadPlugin(os.environ["PILLOW_PLUGIN"], remote=False, ns=globals())
UNIFORM = [0, 0, 0, 0, 1 / 3, 2 / 3, 1, 1, 1, 1]  # 6 control points, degree 3
LAYER = [0, 0, 0, 0, 1, 1, 1, 1]                 # 4 across the layer


def knots(proxy):
    """Per solid: its KnotsU, KnotsV, KnotsW."""
    proxy.UpdatePipeline()
    mb = sm.Fetch(proxy).GetBlock(0)
    out = []
    for b in range(mb.GetNumberOfBlocks()):
        fd = mb.GetBlock(b).GetFieldData()
        out.append([[fd.GetArray(n).GetTuple1(i) for i in range(fd.GetArray(n).GetNumberOfTuples())]
                    for n in ("KnotsU", "KnotsV", "KnotsW")])
    return out


@pytest.fixture(scope="module")
def partition():
    return PillowPartition(Input=TetGenMesh(Input=small_ellipsoid(simple)))  # noqa: F821


def test_share_one_gives_uniform_knots(partition):
    for solid in knots(CurveFit(Input=partition, Grid=[6, 6, 6, 4], KnotUniformShare=1)):  # noqa: F821
        assert solid[0] == pytest.approx(UNIFORM, abs=1e-16)


def test_density_knots_are_shared_kept_and_certified(partition):
    curves = CurveFit(Input=partition, Grid=[6, 6, 6, 4], KnotUniformShare=0.3)  # noqa: F821
    first = knots(curves)
    axes = first[0]
    assert any(abs(a - b) > 1e-3 for a, b in zip(axes[0], UNIFORM))
    for kv in axes:
        assert len(kv) == 10 and kv[:4] == [0] * 4 and kv[6:] == [1] * 4
        assert 0 < kv[4] < kv[5] < 1
    for b in range(1, 7):
        u, v = frustum_face_axes(b)
        assert first[b] == [axes[u], axes[v], LAYER]
    smooth = SmoothFair(Input=TBSFit(Input=SurfaceFit(Input=curves)))  # noqa: F821
    assert knots(smooth) == first
    stats = ScaledJacobian(Input=smooth)  # noqa: F821
    stats.UpdatePipeline()
    row = sm.Fetch(stats, idx=1).GetRowData()
    assert row.GetArray("CertifiedPositive").GetValue(0) == 1
    assert row.GetArray("UncertifiedElements").GetValue(0) == 0
