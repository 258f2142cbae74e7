"""`./pillow demo` as users meet it: the whole chain on the bundled sample surface writes every
contract file, certified, with the fitting error, boundary distance and quality of the small
ellipsoid (pvbatch under Xvfb: it renders jacobian.png; its script namespace has numpy's max,
hence sorted(), math and sets below)."""
import contextlib
import io
import json
import math
import os
import sys

sys.path.insert(0, os.path.join(os.environ["PILLOW_SOURCE_DIR"], "Tools"))
import demo  # noqa: E402

out = os.path.join(os.environ["PILLOW_TEST_OUT"], "demo")


def check(cond, what):
    if not cond:
        print("FAILED:", what)
        sys.exit(1)


printed = io.StringIO()
with contextlib.redirect_stdout(printed):
    status = demo.main(["--out", out])
sys.stdout.write(printed.getvalue())
check(status == 0, "demo exit status")
for name in ("solids.xml", "solids.vtu", "partition.vtm", "report.json", "jacobian.png"):
    check(os.path.getsize(os.path.join(out, name)) > 0, name)
with open(os.path.join(out, "report.json")) as f:
    r = json.load(f)
q = r["quality"]
check(r["grid"] == [6, 6, 6, 4] and q["elements"] == 27 + 6 * 9, "grid %s, %s elements" % (r["grid"], q["elements"]))
check(q["certified_positive"] and q["uncertified_elements"] == 0, "certified")
check(r["parameter_correction"] == 2, "parameter correction rounds %s" % r.get("parameter_correction"))
check(r["surface_hold"] == 1, "surface hold %s" % r.get("surface_hold"))
check(r["correction_reach"] == 0.005, "correction reach %s" % r.get("correction_reach"))
check(r["stretch_rounds"] == 10 and r["boundary_map"] == "stretch-minimized",
      "stretch rounds %s, boundary map %s" % (r.get("stretch_rounds"), r.get("boundary_map")))
s = r["segmentation"]  # the sample's first segmentation crushes nothing: no other is measured
check(s["choice"] == "least-crushed" and s["candidate"] == 0 and s["candidates_measured"] == 1
      and s["crushed_share"] == s["crushed_share_first"] < 0.05 and s["method"] in ("normals", "cut-graph"),
      "segmentation %s" % s)
check(r["fitting_error_rms_rel"] < 0.01, "fitting error %s" % r["fitting_error_rms_rel"])
check(0.8 < q["avg_scaled_jacobian"] <= 1.0, "mean SJ %s" % q["avg_scaled_jacobian"])
b = r["boundary_distance_rel"]
check(0 < b["solid_to_mesh_rms"] < b["solid_to_mesh_max"] and 0 < b["mesh_to_solid_max"]
      and b["max"] == sorted([b["mesh_to_solid_max"], b["solid_to_mesh_max"]])[-1] < 0.02,
      "boundary distance %s" % b)
# The sample (1280 even triangles) is fine enough for the README's targets: the demo meets them.
check(r["targets"]["all"] and r["volume_rel_error"] < 0.01, "targets %s" % r["targets"])
# Its stdout: a line per stage as it ends, then the summary and the targets it met.
lines = printed.getvalue().splitlines()
stages = [line.split()[2] for line in lines[:-2]]
check(stages == ["read", "tetgen", "partition", "curves", "surfaces", "solids", "smooth", "quality",
                 "write", "render"], "stage lines %s" % lines)
check([line for line in lines if not line.startswith("pillow demo: ")] == [], "prefixes %s" % lines)
check(lines[stages.index("tetgen")].endswith("s  %d tets, %d vertices" % (r["input_tets"], r["input_vertices"])),
      "tetgen line %s" % lines[1])
check(lines[stages.index("quality")].endswith("min scaled Jacobian %.4f, certified det J > 0"
                                             % q["min_scaled_jacobian"]), "quality line %s" % lines)
check(lines[stages.index("smooth")].endswith("fitting error %.2f%% of the diagonal" % (100 * r["fitting_error_rms_rel"])),
      "smooth line %s" % lines)
check(" 81 Bézier elements, " in lines[-2] and lines[-2].endswith("files in " + out), "summary %s" % lines[-2])
check(lines[-1].startswith("pillow demo: meets fit ") and lines[-1].endswith(", certified")
      and "misses" not in lines[-1], "targets line %s" % lines[-1])
# Where the mesh side's max is reached: an outer vertex of the partition (its outer triangles are
# the input's boundary the distance is measured against).
from vtkmodules.vtkIOXML import vtkXMLMultiBlockDataReader  # noqa: E402
from vtkmodules.vtkCommonDataModel import vtkDataSet  # noqa: E402
at = r["boundary_distance_at"]
reader = vtkXMLMultiBlockDataReader()
reader.SetFileName(os.path.join(out, "partition.vtm"))
reader.Update()
it = reader.GetOutput().NewIterator()
it.InitTraversal()
farthest, outer, at_values = 0.0, [], []
while not it.IsDoneWithTraversal():
    block = vtkDataSet.SafeDownCast(it.GetCurrentDataObject())
    d = block.GetPointData().GetArray("BoundaryDistance")
    check(d is not None and d.GetNumberOfTuples() == block.GetNumberOfPoints(), "BoundaryDistance on every block")
    for i in range(block.GetNumberOfPoints()):
        if math.isnan(d.GetValue(i)):
            continue
        farthest = sorted([farthest, d.GetValue(i)])[-1]
        outer.append(block.GetPoint(i))
        if math.dist(block.GetPoint(i), at["mesh_to_solid"]) < 1e-12:
            at_values.append(d.GetValue(i))
    it.GoToNextItem()
# The report's point is an outer vertex, and its value (in every block holding it) the largest.
check(at_values and set(at_values) == {farthest} and len(at["solid_to_mesh"]) == 3,
      "boundary distance at %s: values there %s, largest %g" % (at, at_values, farthest))
# partition.vtm carries the mesh side per outer vertex (NaN inside): its largest value over the
# outer vertices' diagonal is the report's mesh_to_solid_max.
diag = math.dist([sorted(c)[0] for c in zip(*outer)], [sorted(c)[-1] for c in zip(*outer)])
check(abs(farthest / diag - b["mesh_to_solid_max"]) < 1e-12 * b["mesh_to_solid_max"],
      "BoundaryDistance max %g over diagonal %g, report %g" % (farthest, diag, b["mesh_to_solid_max"]))
check(r["boundary_distance_seconds"] > 0, "boundary distance seconds %s" % r["boundary_distance_seconds"])
# README.md documents every field of the report, and of its objects.
with open(os.path.join(os.environ["PILLOW_SOURCE_DIR"], "README.md"), encoding="utf-8") as f:
    readme = f.read()
fields = list(r) + [k for o in ("quality", "distortion", "segmentation", "layout", "boundary_distance_rel",
                                "provenance", "scaled_jacobian_histogram") for k in r[o]]
check([k for k in fields if "`%s`" % k not in readme] == [], "fields not in README.md: %s"
      % [k for k in fields if "`%s`" % k not in readme])
# Beside jacobian.png, the histogram and the stages' times; the histogram's shares sum to 1.
for name in ("jacobian_histogram.png", "stage_seconds.png"):
    check(os.path.getsize(os.path.join(out, name)) > 10000, name)
h = r["scaled_jacobian_histogram"]
check(len(h["volume_share"]) == 40 and abs(sum(h["volume_share"]) - 1) < 1e-9
      and sum(h["volume_share"][:22]) == 0, "histogram %s" % h)  # min SJ 0.29: no share below 0.1
print("demo ok:", r["fitting_error_rms_rel"], q["avg_scaled_jacobian"], b["max"])
