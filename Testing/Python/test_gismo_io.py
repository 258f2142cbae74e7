"""G+Smo XML in pvpython and on the command line: the reader gives the control nets of the
committed samples, the writer reproduces the files byte for byte, bad files and bad input give
one error and an empty output or no file, and `pillow-cli check` prints the quality JSON.

Samples: Testing/Data/pillowed_cube.xml (the pillowed unit cube, 7 trilinear blocks) and
Data/sample_solids.xml (7 warped cubic blocks), both written by the Core writer and checked
against their generators by Testing/Core/TestGismoXml.cpp.
"""
import json
import math
import os
import subprocess

import pytest
from paraview import make_name_valid
from paraview import servermanager as sm
from paraview.simple import LoadPlugin, ProgrammableSource

LoadPlugin(os.environ["PILLOW_PLUGIN"], remote=False, ns=globals())

SRC = os.environ["PILLOW_SOURCE_DIR"]
CUBE = os.path.join(SRC, "Testing", "Data", "pillowed_cube.xml")
SAMPLE = os.path.join(SRC, "Data", "sample_solids.xml")
OUT = os.path.join(os.environ["PILLOW_TEST_OUT"], "gismo_io")
os.makedirs(OUT, exist_ok=True)

# pvpython names proxies after their label ("G+Smo XML Reader").
Reader = globals()[make_name_valid("G+Smo XML Reader")]


def read(path):
    return Reader(FileName=path)


def blocks(proxy):
    mb = sm.Fetch(proxy)
    return [mb.GetBlock(i) for i in range(mb.GetNumberOfBlocks())]


def dimensions(grid):
    dims = [0, 0, 0]
    grid.GetDimensions(dims)
    return tuple(dims)


def field(grid, name):
    a = grid.GetFieldData().GetArray(name)
    return [a.GetTuple1(i) for i in range(a.GetNumberOfTuples())]


def text(path):
    with open(path, "rb") as f:
        return f.read()


def test_reader_gives_the_seven_blocks_of_the_pillowed_cube():
    nets = blocks(read(CUBE))
    assert len(nets) == 7
    for i, g in enumerate(nets):
        assert g.GetClassName() == "vtkStructuredGrid"
        assert dimensions(g) == (2, 2, 2)
        assert field(g, "Degrees") == [1, 1, 1]
        assert field(g, "KnotsU") == field(g, "KnotsW") == [0, 0, 1, 1]
        assert field(g, "PatchId") == [i]
    assert nets[0].GetBounds() == pytest.approx((1 / 3, 2 / 3) * 3, abs=1e-16)
    assert nets[1].GetBounds() == pytest.approx((0, 1 / 3, 0, 1, 0, 1), abs=1e-16)  # the -X frustum


def test_reader_gives_the_cubic_sample():
    nets = blocks(read(SAMPLE))
    assert len(nets) == 7
    for g in nets:
        assert dimensions(g) == (6, 6, 6)
        assert field(g, "Degrees") == [3, 3, 3]
        assert field(g, "KnotsV") == pytest.approx([0, 0, 0, 0, 1 / 3, 2 / 3, 1, 1, 1, 1], abs=1e-16)


def possible_readers(path):
    factory = sm.vtkSMProxyManager.GetProxyManager().GetReaderFactory()
    found = factory.GetReaders(path, sm.ActiveConnection.Session)  # (group, name, label) triples
    return [found.GetString(i) for i in range(1, found.GetLength(), 3)]


def test_reader_factory_offers_the_reader_for_gismo_files_only():
    assert "BSplineSolidsReader" in possible_readers(CUBE)
    other = os.path.join(OUT, "not_gismo.xml")
    with open(other, "w") as f:
        f.write("<xml><Geometry type=\"TensorBSpline2\"/></xml>\n")
    assert "BSplineSolidsReader" not in possible_readers(other)


@pytest.mark.parametrize("source", [CUBE, SAMPLE])
def test_writer_reproduces_the_file(source):
    out = os.path.join(OUT, "rewritten_" + os.path.basename(source))
    if os.path.exists(out):
        os.remove(out)
    w = GismoWriter(Input=read(source), FileName=out)  # noqa: F821 (defined by LoadPlugin)
    w.UpdatePipeline()
    assert text(out) == text(source)
    assert not os.path.exists(out + ".tmp")


@pytest.mark.parametrize("content,problem", [
    (b"\x00\x01garbage\xff", "line 1: character U+00 is not allowed in XML"),
    (text(CUBE)[:3000], "unexpected end of document inside <"),
    (text(CUBE).replace(b"0 0 1 1", b"0 1 0 1", 1), "knots decrease"),
])
def test_bad_file_gives_an_error_and_an_empty_output(capfd, content, problem):
    path = os.path.join(OUT, "bad.xml")
    with open(path, "wb") as f:
        f.write(content)
    r = read(path)
    r.UpdatePipeline()
    assert r.GetDataInformation().GetNumberOfPoints() == 0
    assert sm.Fetch(r).GetNumberOfBlocks() == 0
    err = capfd.readouterr().err
    assert "vtkGismoReader (" in err and "): " + path + ": " in err
    assert problem in err


def test_writer_rejects_input_without_control_nets(capfd):
    out = os.path.join(OUT, "not_written.xml")
    if os.path.exists(out):
        os.remove(out)
    bare = ProgrammableSource(OutputDataSetType="vtkStructuredGrid",
                              Script="self.GetOutput().SetDimensions(2, 2, 2)")
    GismoWriter(Input=bare, FileName=out).UpdatePipeline()  # noqa: F821
    assert not os.path.exists(out) and not os.path.exists(out + ".tmp")
    err = capfd.readouterr().err
    assert "vtkGismoWriter (" in err and "): " + out + ": control net has no field array 'Degrees'" in err


def cli(*args):
    return subprocess.run([os.path.join(os.environ["PILLOW_BIN"], "pillow-cli"), *args],
                          capture_output=True, text=True, timeout=120)


def test_cli_check_prints_the_quality_of_the_pillowed_cube():
    r = cli("check", CUBE)
    assert r.returncode == 0, r.stderr
    assert r.stdout.count("\n") == 1
    q = json.loads(r.stdout)
    assert q["certified_positive"] is True
    assert q["uncertified_elements"] == 0
    assert q["min_scaled_jacobian"] == pytest.approx(1 / math.sqrt(3), abs=1e-12)
    # The certified interval of the minimum and where it is: a frustum's outer corner region.
    assert 1 / math.sqrt(3) - 0.005 <= q["min_scaled_jacobian_lower"] <= q["min_scaled_jacobian"]
    assert q["min_scaled_jacobian_sampled"] >= q["min_scaled_jacobian"]
    at = q["min_scaled_jacobian_at"]
    assert 1 <= at["patch"] <= 6 and at["element"] == [0, 0, 0] and len(at["uvw"]) == 3
    assert q["min_scaled_jacobian_seconds"] >= 0
    assert q["low_sj_volume_ratio"] == 0


def test_cli_check_rejects_a_bad_file():
    path = os.path.join(OUT, "bad_cli.xml")
    with open(path, "wb") as f:
        f.write(text(CUBE).replace(b'type="TensorBSpline3"', b'type="TensorNurbs3"', 1))
    r = cli("check", path)
    assert r.returncode == 2
    assert r.stdout == ""
    assert r.stderr == ("pillow: %s: line 3: unknown geometry type \"TensorNurbs3\" "
                        "(only TensorBSpline3 solids are supported)\n" % path)
