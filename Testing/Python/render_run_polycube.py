"""`pillow run --layout polycube` end to end (pvbatch under Xvfb, since run renders
jacobian.png): a ball with a long finger (pillow_test_meshes.ball_with_finger_inputs) and its
polycube labelling through TetGenMesh's pass-through of a tet mesh, PolycubeFit, ScaledJacobian
and the writer. The polycube found has the shape's proportions (4 cells: 4 cores, 18 frusta);
the solids are certified and meet the targets; solids.xml and partition.vtm hold every block;
a second run writes the same solids.xml byte for byte. Without the labelling, the polycube found
from the shape alone (the deformation towards a polycube) is the same 4 cells in a row, and the
solids meet the targets too."""
import json
import os
import sys
import xml.etree.ElementTree as ET

sys.path.insert(0, os.path.join(os.environ["PILLOW_SOURCE_DIR"], "Tools"))
import pillow_pipeline as pp  # noqa: E402
from pillow_test_meshes import ball_with_finger_inputs  # noqa: E402
from vtkmodules.vtkIOXML import vtkXMLMultiBlockDataReader  # noqa: E402

out = os.path.join(os.environ["PILLOW_TEST_OUT"], "run_polycube")
os.makedirs(out, exist_ok=True)
mesh, labels = ball_with_finger_inputs(out)


def run(name, labelled=True):
    return pp.run_chain(pp.parse_run_args([mesh, "-o", os.path.join(out, name), "--layout", "polycube"]
                                          + (["--patches", labels] if labelled else [])))


def check(cond, what):
    if not cond:
        print("FAILED:", what)
        sys.exit(1)


r = run("a")
layout = r["layout"]
check(layout["kind"] == "polycube" and layout["blocks"] == 22 and layout["charts"] == 6, "layout %s" % layout)
check(sorted(map(tuple, layout["cells"])) == [(0, 0, 0), (1, 0, 0), (2, 0, 0), (3, 0, 0)], "cells %s" % layout)
q = r["quality"]
check(r["status"] == "ok" and q["certified_positive"] and q["min_scaled_jacobian"] >= 0.1, "quality %s" % q)
check(r["fitting_error_rms_rel"] < 0.01, "fitting error %s" % r["fitting_error_rms_rel"])
check(r["volume_rel_error"] < 0.01, "volume error %s" % r["volume_rel_error"])
check(r["boundary_distance_rel"]["max"] < 0.02, "boundary distance %s" % r["boundary_distance_rel"])
check(r["targets"]["all"], "targets %s" % r["targets"])
prov = r["provenance"]
check(prov["input"] == os.path.abspath(mesh) and len(prov["input_sha256"]) == 64
      and prov["command_line"].startswith("run ") and "--layout polycube" in prov["command_line"], "provenance %s" % prov)
root = ET.parse(os.path.join(out, "a", "solids.xml")).getroot()
check(len(root.findall("Geometry")) == 22, "%d patches in solids.xml" % len(root.findall("Geometry")))
reader = vtkXMLMultiBlockDataReader()
reader.SetFileName(os.path.join(out, "a", "partition.vtm"))
reader.Update()
check(reader.GetOutput().GetNumberOfBlocks() == 22, "%d partition pieces" % reader.GetOutput().GetNumberOfBlocks())
# Stage by stage: the curves stage alone gives certified solids further from the mesh.
curves = pp.run_chain(pp.parse_run_args([mesh, "-o", os.path.join(out, "curves"), "--layout", "polycube",
                                         "--patches", labels, "--until", "curves"]))
check(curves["quality"]["certified_positive"] and curves["g1_kink_by_stage"].keys() == {"curves"}
      and curves["fitting_error_rms_rel"] > r["fitting_error_rms_rel"], "curves stage %s" % curves["quality"])
run("b")
same = open(os.path.join(out, "a", "solids.xml"), "rb").read() == open(os.path.join(out, "b", "solids.xml"), "rb").read()
check(same, "a second run writes another solids.xml")
found = run("found", labelled=False)
fl = found["layout"]
check(fl["why"].startswith("found from the shape") and fl["blocks"] == 22 and len(fl["cells"]) == 4
      and len([k for k in range(3) if len({c[k] for c in fl["cells"]}) > 1]) == 1, "found layout %s" % fl)
check(found["quality"]["certified_positive"] and found["targets"]["all"], "found: targets %s" % found["targets"])
print("polycube run from the shape: fit %.4f %%, vol %.4f %%, bnd %.4f %%, min SJ %.3f, %s s" % (
    100 * found["fitting_error_rms_rel"], 100 * found["volume_rel_error"],
    100 * found["boundary_distance_rel"]["max"], found["quality"]["min_scaled_jacobian"], found["total_seconds"]))
print("polycube run: %d blocks, fit %.4f %%, vol %.4f %%, bnd %.4f %%, min SJ %.3f, %s s" % (
    layout["blocks"], 100 * r["fitting_error_rms_rel"], 100 * r["volume_rel_error"],
    100 * r["boundary_distance_rel"]["max"], q["min_scaled_jacobian"], r["total_seconds"]))
