"""Meshes the pvpython tests build: the unit cube in Kuhn-split cells, a .vtu writer, closed
surfaces of implicit solids (the level set f = 0, written as binary STL), and the small
ellipsoid the pipeline tests fit."""
import itertools
import os

import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkFiltersCore import vtkCleanPolyData, vtkFlyingEdges3D
from vtkmodules.vtkIOGeometry import vtkSTLWriter

from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import VTK_TETRA, vtkUnstructuredGrid
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter, vtkXMLUnstructuredGridWriter
from vtkmodules.vtkCommonCore import vtkIntArray
from vtkmodules.vtkFiltersCore import vtkPolyDataNormals
from vtkmodules.vtkFiltersGeometry import vtkGeometryFilter


def small_ellipsoid(simple):
    """A 1.5 x 1.0 x 0.8 ellipsoid as a triangulated 12 x 8 sphere (paraview.simple proxies)."""
    s = simple.Transform(Input=simple.Sphere(ThetaResolution=12, PhiResolution=8, Radius=1.0))
    s.Transform.Scale = [1.5, 1.0, 0.8]
    return simple.Triangulate(Input=s)


def kuhn_grid(counts, point):
    """A box of counts = (nx, ny, nz) lattice cells of 6 positively oriented tets each (Kuhn
    split), lattice vertex (i, j, k) placed at point(i, j, k)."""
    nx, ny, nz = counts
    pts = vtkPoints()
    pts.SetDataTypeToDouble()
    for k, j, i in itertools.product(range(nz + 1), range(ny + 1), range(nx + 1)):
        pts.InsertNextPoint(*point(i, j, k))
    grid = vtkUnstructuredGrid()
    grid.SetPoints(pts)
    vid = lambda i, j, k: i + (nx + 1) * (j + (ny + 1) * k)
    for k, j, i in itertools.product(range(nz), range(ny), range(nx)):
        c = [vid(i + (a & 1), j + ((a >> 1) & 1), k + ((a >> 2) & 1)) for a in range(8)]
        for p, (a, b) in enumerate([(1, 3), (2, 3), (2, 6), (4, 6), (4, 5), (1, 5)]):
            t = [c[0], c[a], c[b], c[7]]
            if p % 2:
                t[1], t[2] = t[2], t[1]
            grid.InsertNextCell(VTK_TETRA, 4, t)
    return grid


def kuhn_cube_grid(n, coordinate=lambda x: x):
    """The cube [0,1]^3 as n^3 cells of 6 positively oriented tets (Kuhn split), every vertex
    coordinate x in {0, 1/n, ..., 1} placed at coordinate(x)."""
    return kuhn_grid((n, n, n), lambda *ijk: [coordinate(c / n) for c in ijk])


def write_vtu(grid, path):
    """Writes grid to path (VTK XML) and returns path."""
    w = vtkXMLUnstructuredGridWriter()
    w.SetFileName(path)
    w.SetInputData(grid)
    assert w.Write()
    return path


def implicit_surface(f, bounds, n, path):
    """Writes to path (STL) the surface f(x, y, z) = 0 (f < 0 inside) sampled on an n^3 lattice
    over bounds (xmin, xmax, ymin, ymax, zmin, zmax); returns its number of vertices."""
    lo, hi = np.array(bounds[0::2], float), np.array(bounds[1::2], float)
    image = vtkImageData()
    image.SetDimensions(n, n, n)
    image.SetOrigin(*lo)
    image.SetSpacing(*((hi - lo) / (n - 1)))
    axes = [np.linspace(lo[i], hi[i], n) for i in range(3)]
    z, y, x = np.meshgrid(axes[2], axes[1], axes[0], indexing="ij")  # x runs fastest, as VTK's
    image.GetPointData().SetScalars(numpy_to_vtk(f(x, y, z).ravel().astype(np.float64), deep=1))
    contour = vtkFlyingEdges3D()
    contour.SetInputData(image)
    contour.SetValue(0, 0.0)
    contour.ComputeNormalsOff()
    clean = vtkCleanPolyData()
    clean.SetInputConnection(contour.GetOutputPort())
    writer = vtkSTLWriter()
    writer.SetFileName(path)
    writer.SetInputConnection(clean.GetOutputPort())
    writer.SetFileTypeToBinary()
    assert writer.Write()
    return clean.GetOutput().GetNumberOfPoints()


def dumbbell(x, y, z):
    """Two balls of radius 0.7 at x = ±1 joined by a neck of radius 0.35 (smooth unions)."""
    def ball(cx, r):
        return np.sqrt((x - cx) ** 2 + y ** 2 + z ** 2) - r

    def smooth_min(a, b, k):
        h = np.clip(0.5 + 0.5 * (b - a) / k, 0, 1)
        return b * (1 - h) + a * h - k * h * (1 - h)

    neck = np.maximum(np.sqrt(y ** 2 + z ** 2) - 0.35, np.abs(x) - 1)
    return smooth_min(smooth_min(ball(-1, 0.7), ball(1, 0.7), 0.1), neck, 0.25)


BALL_FINGER_CELLS = 4  # lattice cells per unit of the ball with a finger


def ball_with_finger(i, j, k):
    x, y, z = i / BALL_FINGER_CELLS, j / BALL_FINGER_CELLS, k / BALL_FINGER_CELLS
    t = min(max((x - 0.8) / 0.6, 0.0), 1.0)
    s = t * t * (3 - 2 * t)  # ball -> finger
    r = 1.0 - (2.0 / 3.0) * s
    qy, qz = y - 0.5, z - 0.5
    rounding = 1.0 - 0.35 * (1 - s) * (qy * qy + qz * qz)
    return [x if x < 1 else 1 + 1.2 * (x - 1), 0.5 + r * rounding * qy, 0.5 + r * rounding * qz]


def boundary(grid):
    surface = vtkGeometryFilter()
    surface.SetInputData(grid)
    surface.Update()
    return surface.GetOutput()


def direction_labels(reference):
    """Per boundary triangle of the box grid, the direction its normal points to (0..5)."""
    normals = vtkPolyDataNormals()
    normals.SetInputData(boundary(reference))
    normals.ComputeCellNormalsOn()
    normals.ComputePointNormalsOff()
    normals.SplittingOff()
    normals.ConsistencyOff()
    normals.Update()
    n = normals.GetOutput().GetCellData().GetNormals()
    labels = []
    for t in range(n.GetNumberOfTuples()):
        v = n.GetTuple3(t)
        d = max(range(3), key=lambda a: abs(v[a]))
        labels.append(2 * d + (v[d] > 0))
    return labels


def ball_with_finger_inputs(out):
    """A ball with a long finger: a Kuhn grid of the box [0,3] x [0,1]^2 bent so (the finger a
    third of the ball's width, 2.4 times its length), as out/ball_finger.vtu, and its boundary
    labelled with the directions of the box's faces, a polycube labelling, as
    out/ball_finger_labels.vtp (the same points)."""
    counts = (3 * BALL_FINGER_CELLS, BALL_FINGER_CELLS, BALL_FINGER_CELLS)
    reference = kuhn_grid(counts, lambda i, j, k: [i / BALL_FINGER_CELLS, j / BALL_FINGER_CELLS, k / BALL_FINGER_CELLS])
    solid = kuhn_grid(counts, ball_with_finger)
    surface = boundary(solid)
    ids = vtkIntArray()
    ids.SetName("PatchId")
    for label in direction_labels(reference):
        ids.InsertNextValue(label)
    surface.GetCellData().AddArray(ids)
    labels = os.path.join(out, "ball_finger_labels.vtp")
    w = vtkXMLPolyDataWriter()
    w.SetFileName(labels)
    w.SetInputData(surface)
    assert w.Write()
    return write_vtu(solid, os.path.join(out, "ball_finger.vtu")), labels
