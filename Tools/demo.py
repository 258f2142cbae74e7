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
import pillow_progress  # noqa: E402

SAMPLE = os.path.join(os.path.dirname(TOOLS), "Data", "sample_ellipsoid_1280.stl")


def main(argv):
    parser = argparse.ArgumentParser(prog="pillow demo")
    parser.add_argument("--out", required=True)
    opts = parser.parse_args(argv)
    run = pp.parse_run_args([SAMPLE, "-o", opts.out, "--grid", "6,6,6,4"], prog="demo")
    report = pp.run_chain(run)
    q = report["quality"]
    run.progress.say(pillow_progress.summary(report, opts.out))
    run.progress.say(pillow_progress.targets(report["targets"]))
    return 0 if q["certified_positive"] else 1


if __name__ == "__main__":
    try:
        sys.exit(main(sys.argv[1:]))
    except pp.PillowError as e:
        sys.exit(pp.fail(str(e)))
