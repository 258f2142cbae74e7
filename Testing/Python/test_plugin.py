"""The plugin in pvpython: it loads, its filter proxies exist, and ScaledJacobian gives the
known quality of the pillowed unit cube and flags a folded solid.

Samples are built by a ProgrammableSource (Tools/pillow_samples.py) as the plugin's control
nets, so this also checks that format from the Python side.
"""
import math
import os
import sys

import paraview
import pytest
from paraview import servermanager as sm
from paraview.simple import LoadPlugin, ProgrammableSource

sys.path.insert(0, os.path.join(os.environ["PILLOW_SOURCE_DIR"], "Tools"))
import pillow_samples  # noqa: E402

LoadPlugin(os.environ["PILLOW_PLUGIN"], remote=False, ns=globals())



def declared_proxies():
    """(group, name) of every proxy the plugin's server-manager XML files declare."""
    import glob
    import xml.etree.ElementTree as ET
    out = []
    for path in sorted(glob.glob(os.path.join(os.environ["PILLOW_SOURCE_DIR"], "Plugin", "*.xml"))):
        for group in ET.parse(path).getroot().iter("ProxyGroup"):
            out += [(group.get("name"), p.get("name")) for p in group if p.get("name")]
    return out


PROXIES = declared_proxies()


def sample(kind):
    return ProgrammableSource(OutputDataSetType="vtkMultiblockDataSet",
                              Script=pillow_samples.source_script(kind))


def statistics(proxy):
    table = sm.Fetch(proxy, idx=1)
    assert table.GetNumberOfRows() == 1
    return {table.GetColumnName(c): table.GetColumn(c).GetTuple1(0)
            for c in range(table.GetNumberOfColumns())}


def test_scaled_jacobian_is_declared():
    assert ("filters", "ScaledJacobian") in PROXIES


@pytest.mark.parametrize("group,name", PROXIES)
def test_declared_proxy_is_loaded(group, name):
    proto = sm.ProxyManager().GetPrototypeProxy(group, name)
    assert proto is not None
    if group in ("filters", "sources"):
        # paraview.simple names the function after the proxy's label.
        function = paraview.make_name_valid(proto.GetXMLLabel())
        assert function in globals(), "LoadPlugin did not define %s" % function


def test_scaled_jacobian_properties_and_outputs():
    sj = ScaledJacobian(Input=sample("cube"))  # noqa: F821 (defined by LoadPlugin)
    assert sj.MaxSubdivision == 6
    assert sj.GaussPoints == 4
    assert sj.KnotLinePoints == 16
    assert sj.SMProxy.GetNumberOfOutputPorts() == 4
    assert sj.SurfaceSubdivision == 3
    assert sj.GetDataInformation(2).GetDataSetTypeAsString() == "vtkPolyData"


def test_partition_defaults_are_runs():
    """The ParaView pipeline lowers the map's distortion where run does and relocates the corners
    as run first does: the XML defaults are run's."""
    import pillow_pipeline
    sample_mesh = os.path.join(os.environ["PILLOW_SOURCE_DIR"], "Data", "sample_ellipsoid.stl")
    opts = pillow_pipeline.parse_run_args([sample_mesh, "-o", "out"])
    proto = sm.ProxyManager().GetPrototypeProxy("filters", "PillowPartition")
    assert proto.GetProperty("DistortionIterations").GetElement(0) == opts.distortion_iterations == 300
    assert proto.GetProperty("DistortionAbove").GetElement(0) == opts.distortion_above == 0.005
    # Auto in both: relocated, as labelled where that fails.
    assert opts.relocate_corners == "auto" and proto.GetProperty("RelocateCorners").GetElement(0) == 2


def pillowed_cube(origin):
    """The pillowed unit cube from a ProgrammableSource, or read from G+Smo XML."""
    if origin == "python":
        return sample("cube")
    reader = sm.ProxyManager().GetPrototypeProxy("sources", "BSplineSolidsReader")
    assert reader is not None, "the plugin has no G+Smo reader"
    path = os.path.join(os.environ["PILLOW_SOURCE_DIR"], "Testing", "Data", "pillowed_cube.xml")
    return globals()[paraview.make_name_valid(reader.GetXMLLabel())](FileName=path)


@pytest.mark.parametrize("origin", ["python", "gismo_xml"])
def test_pillowed_unit_cube(origin):
    sj = ScaledJacobian(Input=pillowed_cube(origin), GaussPoints=10)  # noqa: F821
    q = statistics(sj)
    assert q["MinScaledJacobian"] == pytest.approx(1 / math.sqrt(3), abs=1e-9)
    assert q["Volume"] == pytest.approx(1.0, abs=1e-9)
    # Core SJ 1 (volume 1/27); each frustum's SJ 1/sqrt((1-2a)^2+(1-2b)^2+1), volume 13/81.
    f = 2 * math.log((1 + math.sqrt(3)) / math.sqrt(2)) - math.pi / 6
    assert q["AvgScaledJacobian"] == pytest.approx((3 + 78 * f) / 81, abs=1e-8)  # 10-point Gauss: ~4e-9
    assert q["LowSJVolumeRatio"] == 0
    assert q["CertifiedPositive"] == 1
    assert (q["Elements"], q["UncertifiedElements"], q["NegativeElements"]) == (7, 0, 0)

    grid = sm.Fetch(sj, idx=0)
    assert grid.GetNumberOfCells() == 7
    assert grid.GetCellType(0) == 79  # VTK_BEZIER_HEXAHEDRON
    assert grid.GetCellData().GetArray("PatchId").GetRange() == (0.0, 6.0)
    # The cells share their nodes; each node takes the least SJ of the cells meeting there: every
    # core corner is also a frustum's, where the frustum's SJ is 1/sqrt(3). The core's 1 is its
    # cell's MinScaledJacobian.
    lo, hi = grid.GetPointData().GetArray("ScaledJacobian").GetRange()
    assert (grid.GetNumberOfPoints(), lo, hi) == (16, pytest.approx(1 / math.sqrt(3), abs=1e-12),
                                                  pytest.approx(1 / math.sqrt(3), abs=1e-12))
    assert grid.GetCellData().GetArray("MinScaledJacobian").GetRange() == (pytest.approx(1 / math.sqrt(3), abs=1e-9),
                                                                           pytest.approx(1.0, abs=1e-12))
    assert grid.GetFieldData().GetArray("CertifiedPositive").GetTuple1(0) == 1


def test_folded_solid_is_not_certified():
    sj = ScaledJacobian(Input=sample("fold"))  # noqa: F821
    q = statistics(sj)
    corner = -1.4 / 1.32 ** 1.5  # SJ at the pulled corner (1,1,1), a sample point of the minimum
    assert q["CertifiedPositive"] == 0
    assert q["NegativeElements"] == 1
    assert q["MinScaledJacobian"] <= corner + 1e-12
    lo, _ = sm.Fetch(sj, idx=0).GetPointData().GetArray("ScaledJacobian").GetRange()
    assert lo == pytest.approx(corner, abs=1e-12)


def test_bad_input_gives_empty_output():
    # A ProgrammableSource structured grid without the control-net field arrays.
    bare = ProgrammableSource(OutputDataSetType="vtkStructuredGrid",
                              Script="self.GetOutput().SetDimensions(2, 2, 2)")
    sj = ScaledJacobian(Input=bare)  # noqa: F821
    sj.UpdatePipeline()
    assert sj.GetDataInformation(0).GetNumberOfCells() == 0
    assert sm.Fetch(sj, idx=1).GetNumberOfRows() == 0
