"""Sample B-spline solids built in Python, as the plugin's control nets (see
Filters/PillowDataConversion.h: vtkStructuredGrid, point (i,j,k) = control point with i fastest,
field data Degrees, KnotsU/V/W, PatchId; a vtkMultiBlockDataSet of them, blocks "Patch <n>").

Kinds:
  "cube"  the pillowed unit cube (paper Fig. 3(b)): the core [1/3,2/3]^3 and six frusta, each
          the exact trilinear image of its block map (same layout as Core/PillowLayout.h).
  "ball"  the same seven blocks as cubic B-splines (6 control points per direction), the
          control points the Greville images of a smooth warp rounding and twisting the cube.
  "fold"  one trilinear unit cube with its corner (1,1,1) pulled to (0.2,0.2,0.2): det J < 0
          there (-1.4).

In a pipeline: ProgrammableSource(OutputDataSetType="vtkMultiblockDataSet" (sic),
Script=pillow_samples.source_script(kind)).
"""
import itertools
import math
import os

BLOCKS = 7


def frustum_face_axes(block):
    """The cube axes of frustum block 1..6's local a and b (Core/PillowLayout.h frustumFaceAxes)."""
    d, side = (block - 1) // 2, (block - 1) % 2
    return [(d + 1) % 3, (d + 2) % 3] if side == 0 else [(d + 2) % 3, (d + 1) % 3]


def block_to_cube(block, a, b, c):
    """Cube point of local (a, b, c) in pillow block 0..6 (Core/PillowLayout.h blockToCube)."""
    if block == 0:
        return [(1.0 + a) / 3.0, (1.0 + b) / 3.0, (1.0 + c) / 3.0]
    d, side = (block - 1) // 2, (block - 1) % 2
    e = frustum_face_axes(block)
    x = [0.0, 0.0, 0.0]
    x[d] = (1.0 - c) * side + c * (1.0 + side) / 3.0
    x[e[0]] = (1.0 - c) * a + c * (1.0 + a) / 3.0
    x[e[1]] = (1.0 - c) * b + c * (1.0 + b) / 3.0
    return x


def clamped_knots(degree, n):
    """Uniform clamped knot vector on [0,1] with n basis functions."""
    inner = n - degree - 1
    return [0.0] * (degree + 1) + [(i + 1.0) / (inner + 1) for i in range(inner)] + [1.0] * (degree + 1)


def greville(knots, degree):
    n = len(knots) - degree - 1
    return [sum(knots[i + 1:i + degree + 1]) / degree for i in range(n)]


def warp(x):
    """Rounds the unit cube towards a ball (radial blend of the max- and 2-norm) and twists it
    about the vertical axis; smooth and orientation-preserving on the cube."""
    y = [x[i] - 0.5 for i in range(3)]
    r2 = math.sqrt(sum(v * v for v in y))
    s = (max(abs(v) for v in y) / r2) if r2 > 0 else 1.0
    y = [v * s for v in y]
    t = 1.5 * y[2]
    return [0.5 + math.cos(t) * y[0] - math.sin(t) * y[1],
            0.5 + math.sin(t) * y[0] + math.cos(t) * y[1],
            0.5 + 1.2 * y[2]]


def solids(kind):
    """[(points (i fastest), sizes, degrees, knots)] of the sample."""
    if kind == "fold":
        pts = [[float(i), float(j), float(k)] for k, j, i in itertools.product((0, 1), repeat=3)]
        pts[7] = [0.2, 0.2, 0.2]
        return [(pts, (2, 2, 2), (1, 1, 1), [clamped_knots(1, 2)] * 3)]
    if kind == "cube":
        return [([block_to_cube(blk, a, b, c) for c, b, a in itertools.product((0, 1), repeat=3)],
                 (2, 2, 2), (1, 1, 1), [clamped_knots(1, 2)] * 3) for blk in range(BLOCKS)]
    if kind == "ball":
        degree, n = 3, 6
        knots = clamped_knots(degree, n)
        g = greville(knots, degree)
        return [([warp(block_to_cube(blk, g[a], g[b], g[c]))
                  for c, b, a in itertools.product(range(n), repeat=3)],
                 (n, n, n), (degree,) * 3, [knots] * 3) for blk in range(BLOCKS)]
    raise ValueError("unknown sample '%s' (cube, ball, fold)" % kind)


def control_net(points, sizes, degrees, knots, patch_id):
    from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkIntArray, vtkPoints
    from vtkmodules.vtkCommonDataModel import vtkStructuredGrid
    grid = vtkStructuredGrid()
    grid.SetDimensions(*sizes)
    pts = vtkPoints()
    pts.SetDataTypeToDouble()
    for p in points:
        pts.InsertNextPoint(p)
    grid.SetPoints(pts)
    fd = grid.GetFieldData()
    deg = vtkIntArray()
    deg.SetName("Degrees")
    for q in degrees:
        deg.InsertNextValue(q)
    fd.AddArray(deg)
    for name, kv in zip(("KnotsU", "KnotsV", "KnotsW"), knots):
        arr = vtkDoubleArray()
        arr.SetName(name)
        for t in kv:
            arr.InsertNextValue(t)
        fd.AddArray(arr)
    pid = vtkIntArray()
    pid.SetName("PatchId")
    pid.InsertNextValue(patch_id)
    fd.AddArray(pid)
    return grid


def multiblock(kind):
    from vtkmodules.vtkCommonDataModel import vtkCompositeDataSet, vtkMultiBlockDataSet
    mb = vtkMultiBlockDataSet()
    for p, (points, sizes, degrees, knots) in enumerate(solids(kind)):
        mb.SetBlock(p, control_net(points, sizes, degrees, knots, p))
        mb.GetMetaData(p).Set(vtkCompositeDataSet.NAME(), "Patch %d" % p)
    return mb


def source_script(kind):
    """Script of a ProgrammableSource (output vtkMultiBlockDataSet) producing the sample."""
    return ("import sys\nsys.path.insert(0, %r)\nimport pillow_samples\n"
            "self.GetOutputDataObject(0).ShallowCopy(pillow_samples.multiblock(%r))\n"
            % (os.path.dirname(os.path.abspath(__file__)), kind))


def ellipsoid_surface(path, subdivisions=3, axes=(1.5, 1.0, 0.8)):
    """The demo's input (Data/sample_ellipsoid_1280.stl): an icosahedron subdivided `subdivisions`
    times (20·4^n triangles of even size), its points projected onto the ellipsoid of semi-axes
    `axes`, facing outward; a binary STL."""
    from vtkmodules.vtkFiltersCore import vtkReverseSense
    from vtkmodules.vtkFiltersModeling import vtkLoopSubdivisionFilter
    from vtkmodules.vtkFiltersSources import vtkPlatonicSolidSource
    from vtkmodules.vtkIOGeometry import vtkSTLWriter
    solid = vtkPlatonicSolidSource()
    solid.SetSolidTypeToIcosahedron()
    loop = vtkLoopSubdivisionFilter()
    loop.SetInputConnection(solid.GetOutputPort())
    loop.SetNumberOfSubdivisions(subdivisions)
    loop.Update()
    surface = loop.GetOutput()
    points = surface.GetPoints()
    for i in range(points.GetNumberOfPoints()):
        x = points.GetPoint(i)
        r = math.sqrt(sum(c * c for c in x))
        points.SetPoint(i, *[a * c / r for a, c in zip(axes, x)])
    outward = vtkReverseSense()  # the subdivided icosahedron's triangles face inward
    outward.SetInputData(surface)
    writer = vtkSTLWriter()
    writer.SetInputConnection(outward.GetOutputPort())
    writer.SetFileName(path)
    writer.SetFileTypeToBinary()
    if not writer.Write():
        raise OSError("cannot write '%s'" % path)
