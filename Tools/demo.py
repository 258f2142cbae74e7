"""`./pillow demo`: pvbatch Tools/demo.py --out DIR (env PILLOW_PLUGIN, PILLOW_BIN).

For now: the quality of the bundled sample solids Data/sample_solids.xml (read with the
plugin's G+Smo reader; the pillowed unit cube of Tools/pillow_samples.py while that reader is
not part of the plugin), written as DIR/report.json, DIR/solids.vtu and DIR/jacobian.png.
"""
import argparse
# A ProgrammableSource script runs in __main__ with vtk's numpy_interface.algorithms
# star-imported, which replaces max, min, sum, abs, ... here.
import builtins
import os
import sys
import time

TOOLS = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, TOOLS)

import pillow_pipeline as pp  # noqa: E402
import pillow_render  # noqa: E402
import pillow_samples  # noqa: E402

SAMPLE = os.path.join(os.path.dirname(TOOLS), "Data", "sample_solids.xml")


def main(argv):
    parser = argparse.ArgumentParser(prog="pillow demo")
    parser.add_argument("--out", required=True)
    opts = parser.parse_args(argv)

    import paraview
    import paraview.simple as pv
    from paraview import servermanager as sm

    t0 = time.time()
    stage_seconds = {}
    messages = pp._Messages()
    ns = vars(pv)
    pp.load_plugin(ns)
    os.makedirs(opts.out, exist_ok=True)

    start = time.time()
    reader = sm.ProxyManager().GetPrototypeProxy("sources", "GismoReader")
    if reader is not None and os.path.isfile(SAMPLE):
        # paraview.simple names the reader's function after its label.
        model = "sample_solids"
        source = ns[paraview.make_name_valid(reader.GetXMLLabel())](FileName=SAMPLE)
    else:
        model = "pillowed_unit_cube"
        source = pv.ProgrammableSource(OutputDataSetType="vtkMultiblockDataSet",
                                       Script=pillow_samples.source_script("cube"))
    pp._update(source, messages, "cannot read the sample solids")
    stage_seconds["read"] = round(time.time() - start, 3)

    start = time.time()
    sj = ns["ScaledJacobian"](Input=source)
    pp._update(sj, messages, "quality analysis failed")
    quality = pp._table_row(sm.Fetch(sj, idx=1))
    grid = sm.Fetch(sj, idx=0)
    stage_seconds["quality"] = round(time.time() - start, 3)

    start = time.time()
    pp._write_vtu(grid, os.path.join(opts.out, "solids.vtu"))
    pillow_render.render_jacobian(sj, os.path.join(opts.out, "jacobian.png"))
    stage_seconds["output"] = round(time.time() - start, 3)

    degrees = grid.GetCellData().GetArray("HigherOrderDegrees")
    report = {
        "model": model,
        "method": "pillow",
        "degree": int(builtins.max(degrees.GetRange(c)[1] for c in range(3))),
        "quality": {
            "min_scaled_jacobian": quality["MinScaledJacobian"],
            "avg_scaled_jacobian": quality["AvgScaledJacobian"],
            "low_sj_volume_ratio": quality["LowSJVolumeRatio"],
            "certified_positive": bool(quality["CertifiedPositive"]),
            "uncertified_elements": int(quality["UncertifiedElements"]),
            "volume": quality["Volume"],
            "elements": int(quality["Elements"]),
        },
        "stage_seconds": stage_seconds,
        "total_seconds": round(time.time() - t0, 3),
        "peak_rss_mb": round(pp.peak_rss_mb(), 1),
    }
    pp._write_json(os.path.join(opts.out, "report.json"), report)
    q = report["quality"]
    print("pillow demo: %s, %d Bézier elements, min scaled Jacobian %.4f, %s; files in %s"
          % (model, q["elements"], q["min_scaled_jacobian"],
             "certified det J > 0" if q["certified_positive"] else "NOT certified", opts.out))
    return 0 if q["certified_positive"] else 1


if __name__ == "__main__":
    try:
        sys.exit(main(sys.argv[1:]))
    except pp.PillowError as e:
        sys.exit(pp.fail(str(e)))
