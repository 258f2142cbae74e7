"""Every file of the bad-input corpus (Testing/Data/bad, made by make_corpus.py there) through
ParaView's readers and the TetGenMesh filter in pvpython: an error naming the problem and an
empty output, never a crash or a hang. Unreadable files are refused by the readers."""
import glob
import os

import pytest
from paraview import servermanager as sm
from paraview.simple import Delete, LoadPlugin, OpenDataFile
from vtkmodules.vtkCommonCore import vtkOutputWindow, vtkStringOutputWindow

LoadPlugin(os.environ["PILLOW_PLUGIN"], remote=False, ns=globals())  # defines TetGenMesh
BAD = os.path.join(os.environ["PILLOW_SOURCE_DIR"], "Testing", "Data", "bad")

# File -> words the TetGenMesh error must contain (None: no reader accepts the file).
EXPECTED = {
    "cavity.vtu": "cavity",
    "duplicated_tet.vtu": "shared by 3 tets",
    "empty.stl": "input surface is empty",
    "empty.vtu": "input has no tetrahedra",
    "flat.obj": "surface encloses no volume",
    "flat.vtu": "tet 6 is degenerate (flat",
    "garbage.vtu": None,
    "hexahedra.vtu": "cell 0 is a hexahedron",
    "index_out_of_range.vtu": "tet 2 references vertex 99",
    "inverted.vtu": "tet 17 is inverted",
    "lines.vtp": "input surface has no polygons",
    "nan.vtp": "vertex 2 has a NaN coordinate",
    "nan.vtu": "vertex 4 has a NaN coordinate",
    "nonmanifold_edge.stl": "is shared by 4 triangles",
    "nonmanifold_vertex.stl": "surface is non-manifold at vertex",
    "open.obj": "surface is not closed",
    "pinched_edge.vtu": "boundary is non-manifold",
    "torus.stl": "surface has genus 1",
    "torus.vtu": "boundary has genus 1",
    "touching_edge.vtu": "non-manifold",
    "touching_vertex.vtu": "non-manifold",
    "triangles.vtu": "cell 0 is a triangle",
    "truncated.vtu": "input has no tetrahedra",
    "two_components.stl": "surface has 2 connected components (need 1)",
    "two_components.vtu": "input has 2 connected components (need 1)",
}
# Reader errors that must come before the filter's own (the file itself is broken).
READER_ERROR = {"empty.stl": "STLReader error", "truncated.vtu": "Error parsing XML"}


def corpus():
    return sorted(os.path.basename(p) for p in glob.glob(os.path.join(BAD, "*")) if not p.endswith(".py"))


def test_every_corpus_file_has_an_expectation():
    assert corpus() == sorted(EXPECTED)


@pytest.fixture
def errors():
    """The text of every VTK error raised during the test."""
    window = vtkStringOutputWindow()
    previous = vtkOutputWindow.GetInstance()
    vtkOutputWindow.SetInstance(window)
    yield window
    vtkOutputWindow.SetInstance(previous)


def tetgen_errors(text):
    """The message lines of vtkTetGenMesh's errors ("vtkTetGenMesh (0x...): message")."""
    return [line.split("): ", 1)[1] for line in text.splitlines() if line.startswith("vtkTetGenMesh (")]


@pytest.mark.parametrize("name", sorted(EXPECTED))
def test_bad_file_gives_one_error_and_empty_output(name, errors):
    path = os.path.join(BAD, name)
    if EXPECTED[name] is None:
        with pytest.raises(RuntimeError, match="No reader found"):
            OpenDataFile(path)
        return
    reader = OpenDataFile(path)
    assert reader is not None
    mesh = TetGenMesh(Input=reader)
    mesh.UpdatePipeline()
    output = sm.Fetch(mesh)
    assert output.GetNumberOfCells() == 0 and output.GetNumberOfPoints() == 0
    text = errors.GetOutput()
    messages = tetgen_errors(text)
    assert len(messages) == 1, text
    assert EXPECTED[name] in messages[0], messages[0]
    if name in READER_ERROR:
        assert READER_ERROR[name] in text
    Delete(mesh)
    Delete(reader)
