"""Tet meshes the pvpython tests build: the unit cube in Kuhn-split cells, and a .vtu writer."""
import itertools

from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import VTK_TETRA, vtkUnstructuredGrid
from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridWriter


def kuhn_cube_grid(n, coordinate=lambda x: x):
    """The cube [0,1]^3 as n^3 cells of 6 positively oriented tets (Kuhn split), every vertex
    coordinate x in {0, 1/n, ..., 1} placed at coordinate(x)."""
    pts = vtkPoints()
    pts.SetDataTypeToDouble()
    for k, j, i in itertools.product(range(n + 1), repeat=3):
        pts.InsertNextPoint(*(coordinate(c / n) for c in (i, j, k)))
    grid = vtkUnstructuredGrid()
    grid.SetPoints(pts)
    vid = lambda i, j, k: i + (n + 1) * (j + (n + 1) * k)
    for k, j, i in itertools.product(range(n), repeat=3):
        c = [vid(i + (a & 1), j + ((a >> 1) & 1), k + ((a >> 2) & 1)) for a in range(8)]
        for p, (a, b) in enumerate([(1, 3), (2, 3), (2, 6), (4, 6), (4, 5), (1, 5)]):
            t = [c[0], c[a], c[b], c[7]]
            if p % 2:
                t[1], t[2] = t[2], t[1]
            grid.InsertNextCell(VTK_TETRA, 4, t)
    return grid


def write_vtu(grid, path):
    """Writes grid to path (VTK XML) and returns path."""
    w = vtkXMLUnstructuredGridWriter()
    w.SetFileName(path)
    w.SetInputData(grid)
    assert w.Write()
    return path
