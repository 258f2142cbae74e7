"""The cut-away picture of B-spline solids coloured by scaled Jacobian (paper Figs. 7–8), shared
by Testing/Python/render_jacobian.py (regression image), Tools/demo.py and the pipeline.

render_jacobian(proxy, path): proxy is a ScaledJacobian filter (its output 0, the Bézier
hexahedra with point data ScaledJacobian). One octant (towards the camera) is removed by a
crinkle clip, which keeps whole curved cells so the picture stays exact; the cells are drawn
curved (NonlinearSubdivisionLevel 3) with the element edges — iso-parametric lines of the
solids — evaluated on the Bézier cells, a colour bar, and a camera fixed by the data bounds.
"""
import math
import os

SIZE = (800, 600)
VIEW_DIRECTION = (1.0, 0.75, 0.6)  # from the focal point towards the camera
EDGE_SAMPLES = 16                  # points per element edge of the iso-parametric lines
CUT_DEPTH = 0.12                   # how far the removed octant reaches past the centre

# Local coordinates of the 12 edges of the unit cube: (fixed coordinates, running axis).
_EDGES = [((None, b, c), 0) for b in (0, 1) for c in (0, 1)] + \
         [((a, None, c), 1) for a in (0, 1) for c in (0, 1)] + \
         [((a, b, None), 2) for a in (0, 1) for b in (0, 1)]


def element_edges(grid, polydata, samples=EDGE_SAMPLES):
    """Fills polydata with the 12 curved edges of every Bézier hexahedron of grid, each a
    polyline through `samples` points evaluated exactly on the cell (VTK's Bézier basis)."""
    from vtkmodules.vtkCommonCore import vtkPoints, reference
    from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkGenericCell, VTK_BEZIER_HEXAHEDRON
    points, lines = vtkPoints(), vtkCellArray()
    points.SetDataTypeToDouble()
    cell = vtkGenericCell()
    x = [0.0, 0.0, 0.0]
    for c in range(grid.GetNumberOfCells()):
        if grid.GetCellType(c) != VTK_BEZIER_HEXAHEDRON:
            continue
        grid.GetCell(c, cell)
        weights = [0.0] * cell.GetNumberOfPoints()
        for fixed, axis in _EDGES:
            lines.InsertNextCell(samples)
            for s in range(samples):
                pc = [float(v) if v is not None else s / (samples - 1.0) for v in fixed]
                cell.EvaluateLocation(reference(0), pc, x, weights)
                lines.InsertCellPoint(points.InsertNextPoint(x))
    polydata.SetPoints(points)
    polydata.SetLines(lines)


def _edges_script():
    return ("import sys\nsys.path.insert(0, %r)\nimport pillow_render\n"
            "pillow_render.element_edges(self.GetInputDataObject(0, 0), self.GetOutputDataObject(0))\n"
            % os.path.dirname(os.path.abspath(__file__)))


def render_jacobian(proxy, path, size=SIZE):
    """Renders the cut-away of proxy's output 0 into the PNG file path."""
    import paraview.simple as pv

    info = proxy.GetDataInformation(0)
    bounds = info.GetBounds()
    center = [(bounds[2 * i] + bounds[2 * i + 1]) / 2.0 for i in range(3)]
    diag = math.sqrt(sum((bounds[2 * i + 1] - bounds[2 * i]) ** 2 for i in range(3)))
    sj_range = info.GetPointDataInformation().GetArrayInformation("ScaledJacobian").GetComponentRange(0)

    # The box reaches CUT_DEPTH of the size past the centre: the crinkle clip removes only the
    # cells lying wholly inside it, and cells straddling the centre planes should go too.
    clip = pv.Clip(Input=proxy)
    clip.ClipType = "Box"
    clip.ClipType.Position = [center[i] - CUT_DEPTH * (bounds[2 * i + 1] - bounds[2 * i]) for i in range(3)]
    clip.ClipType.Length = [diag] * 3
    clip.Crinkleclip = 1
    clip.Invert = 0  # keep what lies outside the box: the octant towards the camera goes
    edges = pv.ProgrammableFilter(Input=clip, OutputDataSetType="vtkPolyData", Script=_edges_script())

    view = pv.CreateView("RenderView")
    view.ViewSize = list(size)
    view.OrientationAxesVisibility = 0
    view.UseColorPaletteForBackground = 0
    view.Background = [1.0, 1.0, 1.0]
    view.EnableRenderOnInteraction = 0

    solid = pv.Show(clip, view)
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
    for p in (edges, clip):
        pv.Delete(p)
    pv.Delete(view)
