"""G+Smo itself (pygismo) reads the multipatch files PillowSplines writes: the pillowed cube's 7
solids, the bundled sample solids, the pillowed L-shaped polycube's 17 blocks and the 22 solids
`run --layout polycube` fits to a ball with a finger. For each, the
patches, interfaces and boundary sides G+Smo reads from the file are those it finds itself from
the patches' geometry (gsMultiPatch::computeTopology), with the counts the layout predicts, and
the solids' volume by G+Smo's own evaluation (Gauss quadrature of det J) is the one `pillow check`
certifies (exact Bézier integration) and, where known, the exact one.

Run by ctest (label iga) with the python of the venv `./pillow test` makes under the build folder.
Usage: gismo_client.py SOURCE_DIR PILLOW_CLI
"""
import json
import os
import subprocess
import sys

import numpy as np
import pygismo as gs

# file, patches, interfaces, boundary sides, volume (None: not known exactly)
CASES = [
    ("Testing/Data/pillowed_cube.xml", 7, 18, 6, 1.0),
    ("Testing/Data/pillowed_lshape.xml", 17, 44, 14, 3.0),
    ("Data/sample_solids.xml", 7, 18, 6, None),
    # run --layout polycube on a ball with a finger (render_run_polycube.py): 4 cells, 22 blocks
    ("Testing/Data/polycube_ball_finger.xml", 22, 57, 18, None),
]


def sides(items):
    return sorted((s.patchIndex(), s.side().index()) for s in items)


def pairs(interfaces):
    return sorted((i.first().patchIndex(), i.first().side().index(),
                   i.second().patchIndex(), i.second().side().index()) for i in interfaces)


def volume(mp, points_per_direction=5):
    """Sum over patches of the integral of det J, Gauss quadrature on each knot span (5 points per
    direction: exact for det J of cubic solids, of degree 8 per direction)."""
    x, w = np.polynomial.legendre.leggauss(points_per_direction)
    grid = np.array(np.meshgrid(x, x, x, indexing="ij")).reshape(3, -1)  # on [-1, 1]^3
    weights = np.einsum("i,j,k->ijk", w, w, w).reshape(-1)
    total = 0.0
    for p in range(mp.nPatches()):
        patch = mp.patch(p)
        basis = patch.basis()
        spans = []
        for d in range(3):
            knots = np.unique(np.array(basis.component(d).knots(0).get()))
            spans.append([(a, b) for a, b in zip(knots[:-1], knots[1:])])
        for su in spans[0]:
            for sv in spans[1]:
                for sw in spans[2]:
                    lo = np.array([su[0], sv[0], sw[0]])
                    hi = np.array([su[1], sv[1], sw[1]])
                    half = (hi - lo) / 2
                    u = lo[:, None] + half[:, None] * (grid + 1)
                    jac = np.array(patch.deriv(u))  # 9 rows per point: d x_i / d u_j
                    for q in range(u.shape[1]):
                        J = jac[:, q].reshape(3, 3)
                        total += weights[q] * np.prod(half) * np.linalg.det(J)
    return total


def check(source, cli, path, patches, interfaces, boundaries, known_volume):
    data = gs.io.gsFileData(os.path.join(source, path))
    mp = gs.core.gsMultiPatch()
    data.getId(patches, mp)  # the MultiPatch element follows the patches: its id is their count
    assert mp.nPatches() == patches, (path, mp.nPatches())
    listed = pairs(mp.interfaces())
    assert len(listed) == interfaces and len(mp.boundaries()) == boundaries, (path, len(listed))
    found = gs.core.gsMultiPatch()
    for p in range(patches):
        g = gs.nurbs.gsTensorBSpline3()
        data.getId(p, g)
        found.addPatch(g)
    assert found.computeTopology(1e-9, False, False)
    assert pairs(found.interfaces()) == listed, (path, "interfaces differ from G+Smo's own")
    assert sides(found.boundaries()) == sides(mp.boundaries()), (path, "boundary differs")
    v = volume(mp)
    ours = json.loads(subprocess.run([cli, "check", os.path.join(source, path)], check=True,
                                     capture_output=True, text=True).stdout)
    assert ours["certified_positive"] and abs(v - ours["volume"]) < 1e-10 * v, (path, v, ours["volume"])
    if known_volume is not None:
        assert abs(v - known_volume) < 1e-10 * known_volume, (path, v, known_volume)
    print("%s: %d patches, %d interfaces, %d boundary sides as G+Smo finds them; volume %.12g"
          % (path, patches, interfaces, boundaries, v))


def main(source, cli):
    for case in CASES:
        check(source, cli, *case)
    print("G+Smo client ok")


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
