"""The whole chain (pvbatch under Xvfb: run renders jacobian.png) on solids the project was never
tuned on, built here as level sets of implicit functions: a dumbbell (two balls joined by a
neck), an elongated ellipsoid (4 : 1.2 : 1), a bumpy blob and a ball with a finger, about 1.5k to
3.7k surface vertices each, relaxed tangentially by TetGenMesh's default (2 to 4% of their
triangles are needles), automatic segmentation, grid 8,8,8,5. Each must come out certified, with
no tet folded in BlockCoords, and meet the fitting chain's targets: fitting error and volume
error within 1%, two-sided boundary distance within 2% of the bounding-box diagonal. The
finger is the one whose harmonic map crushes (its interior decays into the finger), so only
its map's distortion is lowered; with the harmonic map (--distortion-iterations 0) it misses
the boundary target (README).

Not here, measured instead (README): the same solids at 8k surface vertices (the bent capsule's
partition at that size is in test_partition.py) and at 30k; at 3.7k the bent capsule runs,
certified, but at volume error 1.1%."""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.environ["PILLOW_SOURCE_DIR"], "Tools"))
import pillow_pipeline as pp  # noqa: E402
from pillow_test_meshes import dumbbell, implicit_surface  # noqa: E402
from paraview import servermanager as sm  # noqa: E402
from paraview.simple import XMLMultiBlockDataReader  # noqa: E402

out = os.path.join(os.environ["PILLOW_TEST_OUT"], "unseen")
os.makedirs(out, exist_ok=True)


def ellipsoid(x, y, z):
    return np.sqrt((x / 2) ** 2 + (y / 0.6) ** 2 + (z / 0.5) ** 2) - 1


def blob(x, y, z):
    r = np.sqrt(x ** 2 + y ** 2 + z ** 2) + 1e-12
    theta, phi = np.arccos(z / r), np.arctan2(y, x)
    return r - (1 + 0.18 * np.sin(3 * phi) * np.sin(2 * theta) + 0.12 * np.cos(4 * theta))


def finger(x, y, z):
    """The unit ball with a rod of radius 0.25 from its centre to x = 2.1."""
    rod = np.maximum(np.sqrt(y ** 2 + z ** 2) - 0.25, np.abs(x - 1.2) - 0.9)
    return np.minimum(np.sqrt(x ** 2 + y ** 2 + z ** 2) - 1, rod)


SOLIDS = {
    "dumbbell": (dumbbell, (-1.9, 1.9, -0.9, 0.9, -0.9, 0.9), 32),
    "elongated": (ellipsoid, (-2.1, 2.1, -0.7, 0.7, -0.6, 0.6), 32),
    "blob": (blob, (-1.4, 1.4, -1.4, 1.4, -1.4, 1.4), 30),
    "finger": (finger, (-1.2, 2.3, -1.2, 1.2, -1.2, 1.2), 24),
}

failures = []
for name, (f, bounds, n) in SOLIDS.items():
    surface = os.path.join(out, name + ".stl")
    vertices = implicit_surface(f, bounds, n, surface)
    r = pp.run_chain(pp.parse_run_args([surface, "-o", os.path.join(out, name), "--grid", "8,8,8,5"]))
    q = r["quality"]
    reader = XMLMultiBlockDataReader(FileName=os.path.join(out, name, "partition.vtm"))
    reader.UpdatePipeline()
    folded = sm.Fetch(reader).GetFieldData().GetArray("FoldedBlockTets").GetValue(0)
    checks = {
        "certified": r["status"] == "ok" and q["certified_positive"] and q["uncertified_elements"] == 0,
        "no folded BlockCoords": folded == 0,
        "fit <= 1%": r["fitting_error_rms_rel"] <= 0.01,
        "volume <= 1%": r["volume_rel_error"] <= 0.01,
        "boundary <= 2%": r["boundary_distance_rel"]["max"] <= 0.02,
        "distortion lowered where crushed": r["distortion"]["lowered"] == (name == "finger"),
    }
    print("%s (%d surface vertices): min SJ %.3f mean %.3f fit %.2f%% vol %.2f%% bnd %.2f%% folded %d crushed %.4f"
          % (name, vertices, q["min_scaled_jacobian"], q["avg_scaled_jacobian"], 100 * r["fitting_error_rms_rel"],
             100 * r["volume_rel_error"], 100 * r["boundary_distance_rel"]["max"], folded,
             r["distortion"]["crushed_share"]))
    failures += ["%s: %s" % (name, what) for what, ok in checks.items() if not ok]
if failures:
    print("FAILED:", "; ".join(failures))
    sys.exit(1)
print("unseen solids ok")
