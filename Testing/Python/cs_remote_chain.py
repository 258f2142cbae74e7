"""The plugin in client-server mode: a pvserver on a free localhost port loads the plugin
(LoadPlugin(remote=True)), runs the reader + ScaledJacobian and a small fitting chain
(Sphere -> TetGenMesh -> PillowPartition -> CurveFit -> SurfaceFit -> TBSFit -> ScaledJacobian)
remotely, and the client fetches the numbers back. Bad input leaves the server alive.
A single pvserver process needs neither mpiexec nor a display when nothing is rendered."""
import math
import os

import pytest
from paraview import make_name_valid
from paraview import servermanager as sm
from paraview import simple

import pvserver_session
from pillow_test_meshes import small_ellipsoid

SOURCE = os.environ["PILLOW_SOURCE_DIR"]


@pytest.fixture(scope="module")
def remote():
    """paraview.simple's namespace with the plugin's functions, connected to a fresh pvserver."""
    with pvserver_session.running() as port:
        assert simple.Connect("localhost", port, timeout=60) is not None
        ns = vars(simple)
        simple.LoadPlugin(os.environ["PILLOW_PLUGIN"], remote=True, ns=ns)
        yield ns
        simple.Disconnect()


def statistics(proxy):
    table = sm.Fetch(proxy, idx=1)
    assert table.GetNumberOfRows() == 1
    return {table.GetColumnName(c): table.GetColumn(c).GetTuple1(0)
            for c in range(table.GetNumberOfColumns())}


def test_the_session_is_remote(remote):
    assert sm.ActiveConnection.IsRemote()
    # remote=True: the proxy definitions come from the plugin loaded by the server process.
    assert sm.ProxyManager().GetPrototypeProxy("filters", "ScaledJacobian") is not None


def test_scaled_jacobian_of_the_pillowed_cube_on_the_server(remote):
    reader = remote[make_name_valid("G+Smo XML Reader")](
        FileName=os.path.join(SOURCE, "Testing", "Data", "pillowed_cube.xml"))
    q = statistics(remote["ScaledJacobian"](Input=reader, GaussPoints=10))
    assert q["MinScaledJacobian"] == pytest.approx(1 / math.sqrt(3), abs=1e-9)
    assert q["Volume"] == pytest.approx(1.0, abs=1e-9)
    assert (q["CertifiedPositive"], q["Elements"], q["UncertifiedElements"]) == (1, 7, 0)
    grid = sm.Fetch(reader)
    assert grid.GetNumberOfBlocks() == 7


def test_fitting_chain_on_the_server(remote):
    mesh = remote["TetGenMesh"](Input=small_ellipsoid(simple))
    part = remote["PillowPartition"](Input=mesh)
    curves = remote["CurveFit"](Input=part, Degree=3, Grid=[5, 5, 5, 4])
    solids = remote["TBSFit"](Input=remote["SurfaceFit"](Input=curves))
    q = statistics(remote["ScaledJacobian"](Input=solids))
    assert q["CertifiedPositive"] == 1 and q["UncertifiedElements"] == 0
    assert 0 < q["MinScaledJacobian"] <= 1
    assert 0.8 < q["AvgScaledJacobian"] <= 1
    # The tetrahedralized ellipsoid encloses a bit less than 4/3 π 1.5·1·0.8 ≈ 5.03.
    assert 4.6 < q["Volume"] < 5.03
    blocks = sm.Fetch(part)
    assert blocks.GetNumberOfBlocks() == 7


def test_bad_input_leaves_the_server_alive(remote):
    # An open surface (a plane): TetGenMesh reports an error on the server and gives nothing.
    bad = remote["TetGenMesh"](Input=simple.Triangulate(Input=simple.Plane()))
    bad.UpdatePipeline()
    assert bad.GetDataInformation().GetNumberOfCells() == 0
    sphere = simple.Sphere()
    sphere.UpdatePipeline()
    assert sphere.GetDataInformation().GetNumberOfPoints() > 0
