"""The cut-away picture of B-spline solids coloured by scaled Jacobian (paper Figs. 7–8), shared
by Testing/Python/render_jacobian.py (regression image), Tools/demo.py and the pipeline.

render_jacobian(proxy, path): proxy is a ScaledJacobian filter (output 0, the Bézier hexahedra
with point data ScaledJacobian; output 2, the knot lines). One octant (towards the camera) is
removed by a crinkle clip, which keeps whole curved cells so the picture stays exact; the cells
are drawn curved (NonlinearSubdivisionLevel 3) with the element edges of the kept cells — the
iso-parametric lines of the solids, evaluated exactly by the filter — a colour bar, and a camera
fixed by the data bounds, under a title and the numbers (caption: min and mean SJ, the
certificate). Only the outer faces of the kept cells are drawn (outer_faces), found by their
corners' coordinates, so also for cells with points of their own.
"""
import math
import os

SIZE = (800, 600)
VIEW_DIRECTION = (1.0, 0.75, 0.6)  # from the focal point towards the camera
CUT_DEPTH = 0.12                   # how far the removed octant reaches past the centre


def _kept_ids(cut):
    """The output-0 ids (cell data CellIds) of the cells the crinkle clip kept."""
    from vtkmodules.util.numpy_support import vtk_to_numpy
    return vtk_to_numpy(cut.GetCellData().GetArray("CellIds"))


def kept_edges(cut, knot_lines, polydata):
    """Fills polydata with the knot lines (ScaledJacobian output 2) that are edges of cells the
    cut kept (cell data BezierCells against the cut's CellIds): a plain clip of the lines by the
    box would also drop the edges on the cut faces, which lie inside the box."""
    import numpy as np
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkCommonDataModel import vtkCellArray
    from vtkmodules.vtkCommonCore import vtkIdTypeArray
    polydata.SetPoints(knot_lines.GetPoints())
    cells = knot_lines.GetLines()
    if cells.GetNumberOfCells() == 0 or cut.GetNumberOfCells() == 0:
        return
    adjacent = vtk_to_numpy(knot_lines.GetCellData().GetArray("BezierCells"))
    keep = np.isin(adjacent, _kept_ids(cut)).any(axis=1)
    # Every edge has the same number of points: the connectivity is a (cells, points) table.
    table = vtk_to_numpy(cells.GetConnectivityArray()).reshape(len(adjacent), -1)[keep]
    offsets, connectivity = vtkIdTypeArray(), vtkIdTypeArray()
    for array, values in ((offsets, np.arange(len(table) + 1) * table.shape[1]), (connectivity, table.ravel())):
        array.SetNumberOfTuples(len(values))
        vtk_to_numpy(array)[:] = values
    lines = vtkCellArray()
    lines.SetData(offsets, connectivity)
    polydata.SetLines(lines)


# Corners (of the first 8 points of a VTK hexahedron) of its 6 faces, in GetFace order.
_HEX_FACES = ((0, 4, 7, 3), (1, 2, 6, 5), (0, 1, 5, 4), (3, 7, 6, 2), (0, 3, 2, 1), (4, 5, 6, 7))


def outer_faces(cut, grid):
    """Fills grid with the outer faces of the Bézier hexahedra of cut, the faces whose corner
    coordinates no other cell has, as Bézier quadrilaterals on the cut's points."""
    import numpy as np
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkCommonCore import vtkIntArray
    from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkGenericCell, VTK_BEZIER_QUADRILATERAL
    grid.SetPoints(cut.GetPoints())
    cells = cut.GetCells()
    if cells.GetNumberOfCells() == 0:
        return
    offsets = vtk_to_numpy(cells.GetOffsetsArray())
    corners = vtk_to_numpy(cells.GetConnectivityArray())[offsets[:-1, None] + np.arange(8)]
    # A face's key: its four corners as ids of distinct coordinates, sorted.
    _, point = np.unique(vtk_to_numpy(cut.GetPoints().GetData()), axis=0, return_inverse=True)
    keys = np.sort(point.reshape(-1)[corners][:, _HEX_FACES], axis=2).reshape(-1, 4)
    _, first, counts = np.unique(keys, axis=0, return_index=True, return_counts=True)
    outer = first[counts == 1]
    quads, degrees = vtkCellArray(), vtkIntArray()
    degrees.SetName("HigherOrderDegrees")
    degrees.SetNumberOfComponents(3)
    cell = vtkGenericCell()
    for c, f in zip(*np.divmod(outer, 6)):
        cut.GetCell(int(c), cell)
        face = cell.GetFace(int(f))
        quads.InsertNextCell(face.GetPointIds())
        degrees.InsertNextTuple3(face.GetOrder(0), face.GetOrder(1), 0)
    grid.SetCells(VTK_BEZIER_QUADRILATERAL, quads)
    grid.GetPointData().ShallowCopy(cut.GetPointData())
    grid.GetCellData().SetHigherOrderDegrees(degrees)


def _script(function):
    """A ProgrammableFilter script calling function(inputs..., output) of this module."""
    return ("import sys\nsys.path.insert(0, %r)\nimport pillow_render\n"
            "pillow_render.%s(*[self.GetInputDataObject(0, i) for i in range(self.GetNumberOfInputConnections(0))],"
            " self.GetOutputDataObject(0))\n" % (os.path.dirname(os.path.abspath(__file__)), function))


def caption(statistics):
    """The picture's numbers from ScaledJacobian's statistics (output 1, one row)."""
    value = lambda name: statistics.GetColumnByName(name).GetVariantValue(0).ToDouble()
    return "min scaled Jacobian %.3f, mean %.3f, %d elements, %s" % (
        value("MinScaledJacobian"), value("AvgScaledJacobian"), int(value("Elements")),
        "det J > 0 certified on every element" if value("CertifiedPositive") else "NOT certified")


def render_jacobian(proxy, path, size=SIZE, title="B-spline solids"):
    """Renders the cut-away of proxy's output 0 into the PNG file path, under a title and the
    numbers (caption)."""
    import paraview.simple as pv
    from paraview import servermanager as sm

    info = proxy.GetDataInformation(0)
    bounds = info.GetBounds()
    center = [(bounds[2 * i] + bounds[2 * i + 1]) / 2.0 for i in range(3)]
    diag = math.sqrt(sum((bounds[2 * i + 1] - bounds[2 * i]) ** 2 for i in range(3)))
    sj_range = info.GetPointDataInformation().GetArrayInformation("ScaledJacobian").GetComponentRange(0)

    # The box reaches CUT_DEPTH of the size past the centre: the crinkle clip removes only the
    # cells lying wholly inside it, and cells straddling the centre planes should go too.
    ids = pv.GenerateIds(Input=proxy, GeneratePointIds=0)  # cell data CellIds: output-0 ids, kept by the clip
    clip = pv.Clip(Input=ids)
    clip.ClipType = "Box"
    clip.ClipType.Position = [center[i] - CUT_DEPTH * (bounds[2 * i + 1] - bounds[2 * i]) for i in range(3)]
    clip.ClipType.Length = [diag] * 3
    clip.Crinkleclip = 1
    clip.Invert = 0  # keep what lies outside the box: the octant towards the camera goes
    edges = pv.ProgrammableFilter(Input=[clip, pv.OutputPort(proxy, 2)], OutputDataSetType="vtkPolyData",
                                  Script=_script("kept_edges"))
    outer = pv.ProgrammableFilter(Input=clip, OutputDataSetType="vtkUnstructuredGrid",
                                  Script=_script("outer_faces"))

    view = pv.CreateView("RenderView")
    view.ViewSize = list(size)
    view.OrientationAxesVisibility = 0
    view.UseColorPaletteForBackground = 0
    view.Background = [1.0, 1.0, 1.0]
    view.EnableRenderOnInteraction = 0

    solid = pv.Show(outer, view)
    solid.Representation = "Surface"
    solid.NonlinearSubdivisionLevel = 3
    solid.Ambient, solid.Diffuse = 0.25, 0.8  # Jet's dark red (SJ near 1) stays readable
    pv.ColorBy(solid, ("POINTS", "ScaledJacobian"))
    lut = pv.GetColorTransferFunction("ScaledJacobian")
    lut.ApplyPreset("Jet", True)
    lut.RescaleTransferFunction(min(0.0, sj_range[0]), 1.0)
    lut.AutomaticRescaleRangeMode = "Never"
    bar = pv.GetScalarBar(lut, view)
    bar.Title = "Scaled Jacobian"
    bar.ComponentTitle = ""
    bar.TitleColor = bar.LabelColor = [0.0, 0.0, 0.0]
    bar.TitleFontSize = bar.LabelFontSize = 18
    bar.RangeLabelFormat = "%-#6.2f"
    bar.WindowLocation = "Any Location"
    bar.Position = [0.86, 0.15]
    bar.ScalarBarLength = 0.7
    solid.SetScalarBarVisibility(view, True)

    heading = pv.Text(Text="%s: scaled Jacobian\n%s" % (title, caption(sm.Fetch(proxy, idx=1))))
    label = pv.Show(heading, view)
    label.WindowLocation = "Upper Center"
    label.Color = [0.0, 0.0, 0.0]
    label.FontSize = 16
    label.Justification = "Center"

    lines = pv.Show(edges, view)
    lines.ColorArrayName = [None, ""]
    lines.AmbientColor = lines.DiffuseColor = [0.05, 0.05, 0.05]
    lines.LineWidth = 1.5

    norm = math.sqrt(sum(v * v for v in VIEW_DIRECTION))
    view.CameraFocalPoint = center
    view.CameraPosition = [center[i] + 2.2 * diag * VIEW_DIRECTION[i] / norm for i in range(3)]
    view.CameraViewUp = [0.0, 0.0, 1.0]
    view.CameraViewAngle = 30.0
    pv.Render(view)
    pv.SaveScreenshot(path, view, ImageResolution=list(size), TransparentBackground=0)
    for p in (heading, outer, edges, clip, ids):
        pv.Delete(p)
    pv.Delete(view)
