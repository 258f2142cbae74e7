"""The plugin as a ParaView user meets it: the menu lists the chain's stages in the order they
run, numbered and in plain words, beside the stage filters under their pvpython names; the knobs
a user rarely touches are advanced; a failure upstream gives one error, naming its cause, and
not one more from each stage below it; log lines carry no colour codes into a pipe; TetGen's
counts stay out of the output."""
import os
import subprocess
import textwrap

from paraview import servermanager as sm
from paraview.simple import LoadPlugin

LoadPlugin(os.environ["PILLOW_PLUGIN"], remote=False, ns=globals())
SRC = os.environ["PILLOW_SOURCE_DIR"]
CHAIN = ["TetGenMesh", "PillowPartition", "CurveFit", "SurfaceFit", "TBSFit", "SmoothFair", "ScaledJacobian"]


def category(proto):
    hints = proto.GetHints()
    menu = hints.FindNestedElementByName("ShowInMenu") if hints else None
    return menu.GetAttribute("category") if menu else None


def prototypes():
    pxm = sm.ProxyManager().SMProxyManager
    it = pxm.GetProxyDefinitionManager().NewSingleGroupIterator("filters")
    it.InitTraversal()
    while not it.IsDoneWithTraversal():
        proto = pxm.GetPrototypeProxy("filters", it.GetProxyName())
        if proto is not None:
            yield proto
        it.GoToNextItem()


def test_menu_lists_the_chain_in_order_beside_the_stage_filters():
    menu = {p.GetXMLLabel(): p for p in prototypes() if category(p) == "Trivariate Splines"}
    steps = sorted(label for label in menu if label[0].isdigit())  # ParaView's order: by label
    assert [label.split()[0] for label in steps] == [str(i) for i in range(1, 8)]
    assert [menu[label].GetVTKClassName() for label in steps] == ["vtk" + n for n in CHAIN]
    assert steps[0] == "1 Tet Mesh from a Closed Surface" and steps[4] == "5 Fit the Solids"
    # The stage filters keep their labels, paraview.simple's names of the contract.
    listed = {p.GetXMLName(): p.GetXMLLabel().replace(" ", "") for p in prototypes()
              if category(p) == "Trivariate Splines: All Filters"}
    assert sorted(listed) == sorted(CHAIN)
    assert all(listed[n] == n for n in CHAIN)
    assert all(n in globals() for n in CHAIN)


def visibility(proxy, prop):
    return sm.ProxyManager().GetPrototypeProxy("filters", proxy).GetProperty(prop).GetPanelVisibility()


def test_rarely_touched_knobs_are_advanced():
    for proxy, prop in (("PillowPartition", "DistortionIterations"), ("CurveFit", "LambdaC"),
                        ("SmoothFair", "JacobianTarget"), ("TetGenMesh", "SurfaceRelaxation"),
                        ("ScaledJacobian", "MaxSubdivision"), ("Step2Partition", "StretchRounds")):
        assert visibility(proxy, prop) == "advanced", (proxy, prop)
    for proxy, prop in (("CurveFit", "Grid"), ("CurveFit", "Degree"), ("PillowPartition", "SegmentationMethod")):
        assert visibility(proxy, prop) == "default", (proxy, prop)


def pvpython(script):
    # TERM names a colour terminal, stderr is a pipe: the log must come plain.
    env = dict(os.environ, TERM="xterm-256color")
    return subprocess.run(["pvpython", "-c", textwrap.dedent(script)], capture_output=True, text=True,
                          timeout=300, env=env, cwd=SRC)


CHAIN_SCRIPT = """
    import os
    from paraview.simple import *
    LoadPlugin(os.environ["PILLOW_PLUGIN"], remote=False, ns=globals())
    last = OpenDataFile(%r)
    for step in %r:
        last = step(Input=last)
    GismoWriter(Input=last, FileName=os.path.join(os.environ["PILLOW_TEST_OUT"], "never.xml")).UpdatePipeline()
    print("CELLS", last.GetDataInformation().GetNumberOfCells())
"""


def chain_on(path, steps):
    return pvpython(CHAIN_SCRIPT.replace("%r)\n    for step in %r", "%r)\n    for step in [%s]")
                    % (path, ", ".join(steps)))


def test_a_failure_upstream_gives_one_error_naming_its_cause():
    for mesh, steps, cause in (
            ("torus.vtu", CHAIN[1:], "vtkPillowPartition"),
            ("torus.stl", ["a1TetMeshfromaClosedSurface", "a2SplitintoSevenBlocks", "a3FittheBlockEdges",
                           "a4FittheBlockFaces", "a5FittheSolids", "a6SmooththeSolids",
                           "a7ChecktheQualityScaledJacobian"], "vtkTetGenMesh")):
        r = chain_on(os.path.join(SRC, "Testing", "Data", "bad", mesh), steps)
        errors = [line for line in r.stderr.splitlines() if "ERR|" in line or "ERROR" in line]
        assert len(errors) == 1, r.stderr
        assert cause + " (" in errors[0] and "genus 1" in errors[0], errors
        assert "\x1b[" not in r.stderr, r.stderr
        assert "CELLS 0" in r.stdout


def test_tetgen_counts_are_not_printed():
    r = pvpython("""
        import os
        from paraview.simple import *
        LoadPlugin(os.environ["PILLOW_PLUGIN"], remote=False, ns=globals())
        mesh = TetGenMesh(Input=OpenDataFile("Data/sample_ellipsoid_1280.stl"))
        mesh.UpdatePipeline()
        print("TETS", mesh.GetDataInformation().GetNumberOfCells())
        notes = servermanager.Fetch(mesh).GetFieldData().GetAbstractArray("InputNotes")
        print("NOTE", notes.GetValue(notes.GetNumberOfValues() - 1))
    """)
    assert r.returncode == 0, r.stderr
    assert "TetGen (" not in r.stderr and r.stdout.count("TetGen (") == 1, r.stdout + r.stderr
    assert "NOTE TetGen (pYzQq1.5a" in r.stdout  # kept in the field data InputNotes


def test_help_pages_are_built_where_the_help_tools_are():
    """The GUI's "?" pages: with Qt's help tools (Plugin/CMakeLists.txt) one page per proxy,
    holding its documentation; without them none, and the build says nothing."""
    import glob
    import xml.etree.ElementTree as ET
    build = os.path.dirname(os.path.dirname(os.environ["PILLOW_TEST_OUT"]))
    with open(os.path.join(build, "CMakeCache.txt")) as f:
        cache = f.read()
    pages = os.path.join(build, "Plugin", "paraview_help")
    tools = "Qt5Help_DIR:PATH=/" in cache and "PILLOW_XMLPATTERNS:FILEPATH=/" in cache
    if not tools:
        assert not os.path.exists(os.path.join(pages, "PillowSplines.qch"))
        return
    assert os.path.getsize(os.path.join(pages, "PillowSplines.qch")) > 10000
    for path in glob.glob(os.path.join(SRC, "Plugin", "*.xml")):
        for group in ET.parse(path).getroot().iter("ProxyGroup"):
            for proxy in group:
                page = os.path.join(pages, "%s.%s.html" % (group.get("name"), proxy.get("name")))
                with open(page, encoding="utf-8") as f:
                    text = " ".join(f.read().split())
                doc = proxy.find("Documentation")  # the page's brief: long_help, else short_help
                brief = " ".join((doc.get("long_help") or doc.get("short_help", "")).split())
                assert brief.replace(">", "&gt;")[:40] in text, (page, brief)
