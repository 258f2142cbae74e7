"""`./pillow bench [MODELS...]`: runs `./pillow run` on the models with both methods and writes
out/bench/table.md and out/bench/table.json (one row per model and method: the report fields).

Timings live here, never in the tests. The paper's published numbers (Tables 1 and 2) are
shown beside ours for the models it shares.
"""
import glob
import json
import os
import subprocess
import sys

import pillow_pipeline

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
MODELS_DIR = os.path.join(ROOT, "..", "shared", "data", "models")
MODEL_EXTENSIONS = (".vtu", ".vtk", ".stl", ".ply", ".obj", ".vtp")
PILLOW = os.path.join(ROOT, "pillow")

# Lin, Huang, Hu: Tables 1 and 2 (fitting error, ratio of SJ in (0,0.2], min/avg SJ, seconds
# of curve + surface + TBS + quality stages; avg/min of the method of ref. [20] = "single").
PAPER = {
    "mannequin": {"grid": "50×50×90×30", "fit": 5.06e-2, "low": 0.0011, "min": 0.1048,
                  "avg": 0.8713, "seconds": 3.26 + 344.85 + 1268.87 + 605.72,
                  "single_min": -0.9771, "single_avg": 0.8267},
    "moai": {"grid": "30×30×30×20", "fit": 3.89e-2, "low": 0.0034, "min": 0.1127,
             "avg": 0.8412, "seconds": 1.38 + 230.28 + 538.54 + 111.10,
             "single_min": -0.9850, "single_avg": 0.8804},
    "venus": {"grid": "30×30×30×24", "fit": 1.91e-2, "low": 0.0, "min": 0.1243,
              "avg": 0.9176, "seconds": 1.34 + 228.32 + 573.67 + 165.90,
              "single_min": -0.7239, "single_avg": 0.8821},
}


def run_one(model, method, out_dir):
    """One `./pillow run`; returns its report (or a row saying how it failed)."""
    name = os.path.splitext(os.path.basename(model))[0]
    out = os.path.join(out_dir, "%s-%s" % (name, method))
    report_path = os.path.join(out, "report.json")
    # `run` clears its folder when it starts; a failure before that (the build) would leave the
    # last run's files, and its report read as this one's.
    pillow_pipeline.remove_results(out)
    cmd = [PILLOW, "run", model, "-o", out, "--method", method]
    proc = subprocess.run(cmd, capture_output=True, text=True)
    if os.path.isfile(report_path):
        with open(report_path, encoding="utf-8") as f:
            report = json.load(f)
    else:
        report = {"model": name, "method": method, "status": "failed"}
    report["exit_code"] = proc.returncode
    if proc.returncode != 0:
        report["error"] = (proc.stderr.strip().splitlines() or ["?"])[-1]
    return report


def fmt(value, spec):
    return "—" if value is None else format(value, spec)


def table_md(rows):
    lines = [
        "# PillowSplines benchmark",
        "",
        "One row per model and method (`pillow`: 7 solids, GFD with validity constraints; "
        "`single`: one unconstrained least-squares solid, the paper's ref. [20]). Fitting error "
        "= RMS over tet vertices / bbox diagonal. Vol err = |solids' volume − input's| / input's. "
        "Bnd dist = two-sided distance of the solids' outer boundary and the input's boundary "
        "(max of both sides) / bbox diagonal. "
        "Low SJ = share of volume with scaled Jacobian "
        "in (0, 0.2] (quadrature). Min SJ = the least scaled Jacobian found (attained); "
        "min SJ lower = its certified lower bound. Certified = det J > 0 proven on every Bézier "
        "element.",
        "",
        "| model | method | vertices | grid | fit err | vol err | bnd dist | low SJ | min SJ | min SJ lower "
        "| mean SJ | certified | G1 kink mean/max (°) | kink mean after solids → smooth (°) "
        "| seconds (stages) | total s | peak MB |",
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for r in rows:
        q = r.get("quality") or {}
        stages = r.get("stage_seconds") or {}
        stage_text = " ".join("%s %.1f" % (k, v) for k, v in stages.items() if k != "total_wall")
        grid = r.get("grid")
        kinks = r.get("g1_kink_by_stage") or {}
        smoothing = "%s → %s" % (fmt((kinks.get("solids") or [None])[0], ".2f"),
                                 fmt((kinks.get("smooth") or [None])[0], ".2f")) if kinks else "—"
        lines.append("| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s / %s | %s | %s | %s | %s |" % (
            r.get("model"), r.get("method"), r.get("input_vertices", "—"),
            "×".join(map(str, grid)) if grid else "—",
            fmt(r.get("fitting_error_rms_rel"), ".2e"), fmt(r.get("volume_rel_error"), ".2%"),
            fmt((r.get("boundary_distance_rel") or {}).get("max"), ".2%"),
            fmt(q.get("low_sj_volume_ratio"), ".2%"),
            fmt(q.get("min_scaled_jacobian"), ".4f"), fmt(q.get("min_scaled_jacobian_lower"), ".4f"),
            fmt(q.get("avg_scaled_jacobian"), ".4f"),
            "yes" if q.get("certified_positive") else ("no" if q else r.get("error", "failed")),
            fmt(r.get("g1_kink_mean_deg"), ".2f"), fmt(r.get("g1_kink_max_deg"), ".2f"), smoothing,
            stage_text or "—", fmt(r.get("total_seconds"), ".1f"), fmt(r.get("peak_rss_mb"), ".0f")))
    lines += ["", "## The paper's numbers (Lin, Huang, Hu; Tables 1-2) for the shared models", "",
              "| model | grid | fit err | low SJ | min SJ | mean SJ | seconds | ref. [20] min / mean SJ |",
              "|---|---|---|---|---|---|---|---|"]
    for name, p in PAPER.items():
        lines.append("| %s | %s | %.2e | %.2f%% | %.4f | %.4f | %.0f | %.4f / %.4f |" % (
            name, p["grid"], p["fit"], 100 * p["low"], p["min"], p["avg"], p["seconds"],
            p["single_min"], p["single_avg"]))
    return "\n".join(lines) + "\n"


USAGE = """usage: pillow bench [MODELS...]

Runs `pillow run` on each model (default: every model in ../shared/data/models) with both
methods (pillow, single) and writes out/bench/table.md and out/bench/table.json. A model is a
mesh file, or the name of one of the shared models (spot, venus, ...).
"""


def shared_models():
    """The shared models' files, by name (file name without its extension)."""
    return {os.path.splitext(os.path.basename(p))[0]: p
            for p in sorted(glob.glob(os.path.join(MODELS_DIR, "*")))
            if p.lower().endswith(MODEL_EXTENSIONS)}


def models_of(argv):
    """The models' files: each argument itself, or the shared model of that name; every shared
    model without arguments. Returns (files, None), or (None, the one line to print) for the
    first argument bench cannot take."""
    shared = shared_models()
    files = []
    for arg in argv:
        if arg.startswith("-"):
            return None, "bench: unknown option '%s' (usage: pillow bench [MODELS...])" % arg
        path = arg if os.path.isfile(arg) else (shared.get(arg) if os.sep not in arg else None)
        if path is None:
            return None, "bench: cannot read '%s': no such file or shared model (%s)" % (
                arg, " ".join(shared) or "none in " + MODELS_DIR)
        if not path.lower().endswith(MODEL_EXTENSIONS):
            return None, "bench: '%s' is not a mesh (%s)" % (arg, " ".join(MODEL_EXTENSIONS))
        files.append(path)
    return (files or list(shared.values())), None


def main(argv):
    if "-h" in argv or "--help" in argv:
        sys.stdout.write(USAGE)
        return 0
    # Checked before anything runs, so a typo never overwrites the last table.
    models, problem = models_of(argv)
    if problem:
        print("pillow: " + problem, file=sys.stderr)
        return 2
    if not models:
        print("pillow: no models found in %s" % MODELS_DIR, file=sys.stderr)
        return 2
    out_dir = os.path.join(ROOT, "out", "bench")
    os.makedirs(out_dir, exist_ok=True)
    rows = []
    for model in models:
        for method in ("pillow", "single"):
            row = run_one(model, method, out_dir)
            rows.append(row)
            q = row.get("quality") or {}
            print("%-10s %-6s min SJ %s (lower %s) certified %s  %ss" % (
                row.get("model"), method, fmt(q.get("min_scaled_jacobian"), ".4f"),
                fmt(q.get("min_scaled_jacobian_lower"), ".4f"),
                q.get("certified_positive"), fmt(row.get("total_seconds"), ".1f")), flush=True)
    with open(os.path.join(out_dir, "table.json"), "w", encoding="utf-8") as f:
        json.dump(rows, f, indent=2)
    with open(os.path.join(out_dir, "table.md"), "w", encoding="utf-8") as f:
        f.write(table_md(rows))
    print("wrote %s" % os.path.join(out_dir, "table.md"))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
