"""Writes the bad-input corpus next to this script (run with pvpython; the files are checked
in, this documents how they were made). Each file has one defect; EXPECTED in
Testing/Python/test_bad_input.py lists the words its error message must contain."""
import math
import os

from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import (VTK_HEXAHEDRON, VTK_TETRA, VTK_TRIANGLE, vtkCellArray,
                                           vtkPolyData, vtkUnstructuredGrid)
from vtkmodules.vtkIOGeometry import vtkSTLWriter
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter, vtkXMLUnstructuredGridWriter

HERE = os.path.dirname(os.path.abspath(__file__))
PERMS = [(0, 1, 2), (0, 2, 1), (1, 0, 2), (1, 2, 0), (2, 0, 1), (2, 1, 0)]


def vol(p, t):
    a, b, c, d = (p[i] for i in t)
    u = [b[k] - a[k] for k in range(3)]
    v = [c[k] - a[k] for k in range(3)]
    w = [d[k] - a[k] for k in range(3)]
    return (u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0])
            + u[2] * (v[0] * w[1] - v[1] * w[0]))


def cubes(cells):
    """Freudenthal tets (6 per unit cube, positively oriented) of the given integer cubes."""
    ids, pts, tets = {}, [], []

    def vid(q):
        if q not in ids:
            ids[q] = len(pts)
            pts.append(q)
        return ids[q]

    for c in cells:
        for perm in PERMS:
            q = list(c)
            t = [vid(tuple(q))]
            for axis in perm:
                q[axis] += 1
                t.append(vid(tuple(q)))
            if vol(pts, t) < 0:
                t[1], t[2] = t[2], t[1]
            tets.append(t)
    return [list(map(float, p)) for p in pts], tets


def grid(pts, cells, cell_type):
    g = vtkUnstructuredGrid()
    p = vtkPoints()
    p.SetDataTypeToDouble()
    for x in pts:
        p.InsertNextPoint(x)
    g.SetPoints(p)
    for c in cells:
        g.InsertNextCell(cell_type, len(c), c)
    return g


def poly(pts, cells, lines=False):
    s = vtkPolyData()
    p = vtkPoints()
    for x in pts:
        p.InsertNextPoint(x)
    s.SetPoints(p)
    a = vtkCellArray()
    for t in cells:
        a.InsertNextCell(len(t), t)
    if lines:
        s.SetLines(a)
    else:
        s.SetPolys(a)
    return s


def write_xml(name, data, ascii=True):
    w = vtkXMLPolyDataWriter() if name.endswith(".vtp") else vtkXMLUnstructuredGridWriter()
    w.SetFileName(os.path.join(HERE, name))
    if ascii:
        w.SetDataModeToAscii()
    w.SetInputData(data)
    w.Write()


def write_vtu(name, g):
    write_xml(name, g)


def write_stl(name, s):
    w = vtkSTLWriter()
    w.SetFileName(os.path.join(HERE, name))
    w.SetFileTypeToASCII()
    w.SetInputData(s)
    w.Write()


def write_obj(name, pts, tris):
    with open(os.path.join(HERE, name), "w") as f:
        for x in pts:
            f.write("v %s %s %s\n" % tuple(x))
        for t in tris:
            f.write("f %s\n" % " ".join(str(i + 1) for i in t))


def box(n):
    return [(i, j, k) for i in range(n) for j in range(n) for k in range(n)]


def tet_surface(offset=(0, 0, 0)):
    p = [[offset[0], offset[1], offset[2]], [offset[0] + 1, offset[1], offset[2]],
         [offset[0], offset[1] + 1, offset[2]], [offset[0], offset[1], offset[2] + 1]]
    return p, [[1, 2, 3], [0, 3, 2], [0, 1, 3], [0, 2, 1]]


def torus_surface(n=16, m=8):
    pts, tris = [], []
    for i in range(n):
        for j in range(m):
            u, w = 2 * math.pi * i / n, 2 * math.pi * j / m
            pts.append([(2 + math.cos(w)) * math.cos(u), (2 + math.cos(w)) * math.sin(u), math.sin(w)])
            a, b = i * m + j, ((i + 1) % n) * m + j
            c, d = ((i + 1) % n) * m + (j + 1) % m, i * m + (j + 1) % m
            tris += [[a, b, c], [a, c, d]]
    return pts, tris


def main():
    # Tet meshes (.vtu).
    write_vtu("empty.vtu", grid([], [], VTK_TETRA))
    write_vtu("hexahedra.vtu", grid([[i & 1, (i >> 1) & 1, i >> 2] for i in (0, 1, 3, 2, 4, 5, 7, 6)],
                                    [list(range(8))], VTK_HEXAHEDRON))
    p, t = tet_surface()
    write_vtu("triangles.vtu", grid(p, t, VTK_TRIANGLE))
    p, t = cubes(box(2))
    p[4] = [float("nan"), 0.0, 1.0]
    write_vtu("nan.vtu", grid(p, t, VTK_TETRA))
    p, t = cubes(box(2))
    t[17][0], t[17][1] = t[17][1], t[17][0]
    write_vtu("inverted.vtu", grid(p, t, VTK_TETRA))
    p, t = cubes(box(1))
    p += [[0.2, 0.1, 0.0], [0.1, 0.2, 0.0]]
    t.append([0, 8, 9, next(i for i, x in enumerate(p) if x == [1.0, 0.0, 0.0])])
    write_vtu("flat.vtu", grid(p, t, VTK_TETRA))
    write_vtu("two_components.vtu", grid(*cubes([(0, 0, 0), (3, 0, 0)]), VTK_TETRA))
    write_vtu("touching_vertex.vtu", grid(*cubes([(0, 0, 0), (1, 1, 1)]), VTK_TETRA))
    write_vtu("touching_edge.vtu", grid(*cubes([(0, 0, 0), (1, 1, 0)]), VTK_TETRA))
    write_vtu("pinched_edge.vtu", grid(*cubes([(0, 0, 0), (0, 0, 1), (0, 1, 1), (1, 1, 1), (1, 1, 0)]),
                                       VTK_TETRA))
    write_vtu("torus.vtu", grid(*cubes([(i, j, 0) for i in range(3) for j in range(3) if (i, j) != (1, 1)]),
                                VTK_TETRA))
    write_vtu("cavity.vtu", grid(*cubes([c for c in box(3) if c != (1, 1, 1)]), VTK_TETRA))
    p, t = cubes(box(1))
    write_vtu("duplicated_tet.vtu", grid(p, t + [t[0]], VTK_TETRA))
    p, t = cubes(box(1))
    t[2][1] = 99
    write_vtu("index_out_of_range.vtu", grid(p, t, VTK_TETRA))

    # Files no reader can read.
    with open(os.path.join(HERE, "garbage.vtu"), "wb") as f:
        f.write(bytes((i * 73 + 11) % 256 for i in range(512)))
    with open(os.path.join(HERE, "hexahedra.vtu")) as f:
        text = f.read()
    with open(os.path.join(HERE, "truncated.vtu"), "w") as f:
        f.write(text[: len(text) // 2])
    open(os.path.join(HERE, "empty.stl"), "w").close()

    # Surfaces.
    write_stl("torus.stl", poly(*torus_surface()))
    p, t = tet_surface()
    write_obj("open.obj", p, t[:3])
    q, u = tet_surface((3, 0, 0))
    write_stl("two_components.stl", poly(p + q, t + [[a + 4 for a in f] for f in u]))
    # Two tet surfaces sharing the edge 0-1: four triangles on that edge.
    q = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.5, -1.0, 0.0], [0.5, -0.5, -1.0]]
    write_stl("nonmanifold_edge.stl", poly(p + q, t + [[a + 4 for a in f] for f in [[1, 2, 3], [0, 3, 2], [0, 1, 3], [0, 2, 1]]]))
    # Two tet surfaces sharing vertex 0 only.
    q = [[0.0, 0.0, 0.0], [-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]]
    write_stl("nonmanifold_vertex.stl", poly(p + q, t + [[a + 4 for a in f] for f in [[1, 3, 2], [0, 2, 3], [0, 3, 1], [0, 1, 2]]]))
    # Binary, so the NaN survives the file.
    write_xml("nan.vtp", poly([[0, 0, 0], [1, 0, 0], [0, float("nan"), 0], [0, 0, 1]], t), ascii=False)
    write_obj("flat.obj", [[0, 0, 0], [1, 0, 0], [0, 1, 0], [0.2, 0.2, 0]], t)
    write_xml("lines.vtp", poly(p, [[0, 1], [1, 2]], lines=True))


if __name__ == "__main__":
    main()
