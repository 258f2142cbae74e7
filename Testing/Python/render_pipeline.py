"""The whole chain through ParaView on a small ellipsoid surface (pvbatch under Xvfb, since
run renders jacobian.png): TetGenMesh -> PillowPartition -> CurveFit -> SurfaceFit -> TBSFit
-> SmoothFair -> ScaledJacobian, writing the contract's files. Asserts the result is certified,
conforming (7 patches, 18 interfaces), fits the mesh, keeps its volume, and that a second run
gives a byte-identical solids.xml."""
import os
import sys

sys.path.insert(0, os.path.join(os.environ["PILLOW_SOURCE_DIR"], "Tools"))
import pillow_pipeline as pp  # noqa: E402
from paraview.simple import Sphere, Transform, Triangulate, SaveData  # noqa: E402

out = os.path.join(os.environ["PILLOW_TEST_OUT"], "pipeline")
os.makedirs(out, exist_ok=True)
surface = os.path.join(out, "ellipsoid.stl")
s = Transform(Input=Sphere(ThetaResolution=12, PhiResolution=8, Radius=1.0))
s.Transform.Scale = [1.5, 1.0, 0.8]
SaveData(surface, proxy=Triangulate(Input=s))


def run(name):
    return pp.run_chain(pp.parse_run_args([surface, "-o", os.path.join(out, name), "--grid", "5,5,5,4"]))


def check(cond, what):
    if not cond:
        print("FAILED:", what)
        sys.exit(1)


r = run("a")
q = r["quality"]
check(r["status"] == "ok" and q["certified_positive"] and q["uncertified_elements"] == 0, "certified: %s" % q)
check(q["min_scaled_jacobian"] > 0, "min SJ > 0")
at = q["min_scaled_jacobian_at"]  # the certified interval of the minimum, and where it is
check(0 < q["min_scaled_jacobian_lower"] <= q["min_scaled_jacobian"] <= q["min_scaled_jacobian_lower"] + 0.005
      and 0 <= at["patch"] < 7 and len(at["element"]) == 3 and len(at["uvw"]) == 3, "min SJ interval %s" % q)
check(0.8 < q["avg_scaled_jacobian"] <= 1.0, "mean SJ %s" % q["avg_scaled_jacobian"])
check(r["fitting_error_rms_rel"] < 0.01, "fitting error %s" % r["fitting_error_rms_rel"])
# The tetrahedralized surface encloses less than the smooth ellipsoid (4/3 π 1.5·1·0.8).
check(4.6 < q["volume"] < 5.03, "volume %s" % q["volume"])
# The input is the 96-triangle polyhedron inside the ellipsoid (4.56): the fitted surface rounds
# its facets out, between the two.
check(4.5 < r["input_volume"] < q["volume"], "input volume %s" % r["input_volume"])
check(r["volume_rel_error"] == abs(q["volume"] - r["input_volume"]) / r["input_volume"],
      "volume error %s" % r["volume_rel_error"])
refit = r["surface_refit"]  # off by default: TBSFit hands on SurfaceFit's held faces as they were
check(refit["mode"] == "off" and refit["held_after_refit"] == refit["held_faces"]
      and set(refit["held_faces"]) <= set(range(24)), "surface_refit %s" % refit)
xml = open(os.path.join(out, "a", "solids.xml"), encoding="utf-8").read()
check(xml.count('type="TensorBSpline3"') == 7, "7 patches")
interfaces = xml.split("<interfaces>")[1].split("</interfaces>")[0].strip().splitlines()
check(len(interfaces) == 18, "18 interfaces, got %d" % len(interfaces))
for f in ("partition.vtm", "solids.vtu", "report.json", "jacobian.png"):
    check(os.path.getsize(os.path.join(out, "a", f)) > 0, f)
run("b")
check(open(os.path.join(out, "b", "solids.xml"), "rb").read() == xml.encode("utf-8"),
      "solids.xml is byte-identical across runs")
print("pipeline ok: min SJ %.4f mean %.4f fit %.2e kink %.1f deg"
      % (q["min_scaled_jacobian"], q["avg_scaled_jacobian"], r["fitting_error_rms_rel"], r["g1_kink_mean_deg"]))
