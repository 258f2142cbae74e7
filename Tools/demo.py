"""`./pillow demo`: pvbatch Tools/demo.py --out DIR (env PILLOW_PLUGIN, PILLOW_BIN).

The whole chain of `./pillow run` (TetGenMesh → PillowPartition → CurveFit → SurfaceFit →
TBSFit → SmoothFair → ScaledJacobian) on the bundled sample surface Data/sample_ellipsoid.stl,
at grid 6,6,6,4 so that it takes well under a minute; writes every contract file into DIR.
"""
import argparse
import os
import sys

TOOLS = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, TOOLS)

import pillow_pipeline as pp  # noqa: E402

SAMPLE = os.path.join(os.path.dirname(TOOLS), "Data", "sample_ellipsoid.stl")


def main(argv):
    parser = argparse.ArgumentParser(prog="pillow demo")
    parser.add_argument("--out", required=True)
    opts = parser.parse_args(argv)
    run = pp.parse_run_args([SAMPLE, "-o", opts.out, "--grid", "6,6,6,4"])
    report = pp.run_chain(run)
    q = report["quality"]
    print("pillow demo: %s, %d Bézier elements, fitting error %.2g of the diagonal, min scaled "
          "Jacobian %.4f, mean %.3f, %s, %.0f s; files in %s"
          % (report["model"], q["elements"], report["fitting_error_rms_rel"], q["min_scaled_jacobian"],
             q["avg_scaled_jacobian"], "certified det J > 0" if q["certified_positive"] else "NOT certified",
             report["total_seconds"], opts.out))
    missed = pp.missed_targets(report["targets"])
    print("pillow demo: " + (missed or "meets every target (fit, volume, boundary distance, min SJ, certified)"))
    return 0 if q["certified_positive"] else 1


if __name__ == "__main__":
    try:
        sys.exit(main(sys.argv[1:]))
    except pp.PillowError as e:
        sys.exit(pp.fail(str(e)))
