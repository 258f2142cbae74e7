"""`pillow run` (Tools/run.py under pvbatch) never leaves a file that looks like a result after
a failure: stale results of an earlier run are gone after a run on bad input, and a run that
dies half-way (pvbatch aborts when it renders jacobian.png without an X display on Debian's
VTK) leaves either all of its files or none of them."""
import json
import os
import re
import subprocess
import sys

import pytest
from vtkmodules.vtkCommonCore import vtkIntArray
from vtkmodules.vtkFiltersCore import vtkPolyDataNormals
from vtkmodules.vtkFiltersGeometry import vtkGeometryFilter
from vtkmodules.vtkIOXML import vtkXMLMultiBlockDataReader, vtkXMLPolyDataWriter

from pillow_test_meshes import kuhn_cube_grid, write_vtu

SRC = os.environ["PILLOW_SOURCE_DIR"]
sys.path.insert(0, os.path.join(SRC, "Tools"))
import bench as bench_tool  # noqa: E402
import pillow_pipeline  # noqa: E402
OUT = os.path.join(os.environ["PILLOW_TEST_OUT"], "run_failure")
RESULTS = ["jacobian.png", "partition", "partition.vtm", "report.json", "solids.vtu", "solids.xml"]
os.makedirs(OUT, exist_ok=True)


def run(out, *args, display=True):
    env = dict(os.environ)
    if not display:
        env.pop("DISPLAY", None)
    cmd = ["pvbatch", os.path.join(SRC, "Tools", "run.py"), *args, "-o", out]
    return subprocess.run(cmd, capture_output=True, text=True, timeout=600, env=env)


def stale_results(name):
    """A folder holding files named like every result of a run."""
    out = os.path.join(OUT, name)
    os.makedirs(os.path.join(out, "partition"), exist_ok=True)
    for f in RESULTS:
        if f != "partition":
            with open(os.path.join(out, f), "w") as fh:
                fh.write("stale\n")
    return out


def results_in(out):
    return sorted(f for f in os.listdir(out) if f in RESULTS)


def work_folders_in(out):
    """Hidden folders a run writes into before moving its files in (left by a crashed run)."""
    return [f for f in os.listdir(out) if f.startswith(".pillow-run-")]


def cube_patches(name, label):
    """The boundary of small_cube_mesh() as a .vtp with cell data PatchId = label(normal)."""
    surface = vtkGeometryFilter()
    surface.SetInputData(kuhn_cube_grid(2))
    return labelled_surface(surface, name, label)


def labelled_surface(surface, name, label):
    """The polydata of algorithm `surface` as a .vtp with cell data PatchId = label(normal,
    centroid) per triangle."""
    normals = vtkPolyDataNormals()
    normals.SetInputConnection(surface.GetOutputPort())
    normals.ComputeCellNormalsOn()
    normals.ComputePointNormalsOff()
    normals.SplittingOff()
    normals.ConsistencyOff()
    normals.Update()
    poly = normals.GetOutput()
    ids = vtkIntArray()
    ids.SetName("PatchId")
    n = poly.GetCellData().GetNormals()
    for t in range(poly.GetNumberOfCells()):
        cell = poly.GetCell(t).GetPoints()
        centroid = [sum(cell.GetPoint(k)[a] for k in range(3)) / 3 for a in range(3)]
        ids.InsertNextValue(label(n.GetTuple3(t), centroid))
    poly.GetCellData().AddArray(ids)
    path = os.path.join(OUT, name)
    w = vtkXMLPolyDataWriter()
    w.SetFileName(path)
    w.SetInputData(poly)
    assert w.Write()
    return path


def cube_face(direction, _=None):
    """0..5 for -X, +X, -Y, +Y, -Z, +Z: where `direction` points most."""
    axis = max(range(3), key=lambda a: abs(direction[a]))
    return 2 * axis + (direction[axis] > 0)


def test_patches_that_are_not_six_disks_give_one_line():
    out = stale_results("bad_patches")
    r = run(out, small_cube_mesh(), "--patches", cube_patches("one_patch.vtp", lambda n, c: 3))
    assert r.returncode == 2
    assert r.stderr.count("\n") == 1 and "patch 0 (-X) is empty" in r.stderr, r.stderr
    assert results_in(out) == [] and work_folders_in(out) == []
    # The same boundary labelled by its faces partitions.
    r = run(out, small_cube_mesh(), "--patches", cube_patches("faces.vtp", cube_face), "--until", "partition")
    assert r.returncode == 0, r.stderr
    assert results_in(out) == ["partition", "partition.vtm", "report.json"]


def test_patches_follow_the_surface_through_its_relaxation():
    # A marching-cubes ball (11% needles) labelled by where its triangles lie (their normals
    # are too noisy to label it by): TetGenMesh relaxes it and carries the labels along, so
    # they still name the mesh's boundary triangles (meshed as given, its cube map fails after
    # a minute of untangling: the needles' tets are too thin). Labels of another surface are
    # refused in one line.
    from pillow_test_meshes import implicit_surface
    from vtkmodules.vtkIOGeometry import vtkSTLReader
    balls = []
    for n in (24, 25):
        stl = os.path.join(OUT, "needle_ball_%d.stl" % n)
        implicit_surface(lambda x, y, z: x * x + y * y + z * z - 0.7, (-1, 1) * 3, n, stl)
        reader = vtkSTLReader()
        reader.SetFileName(stl)
        balls.append(labelled_surface(reader, "needle_ball_%d.vtp" % n, lambda n, c: cube_face(c)))
    out = stale_results("needle_patches")
    r = run(out, balls[0], "--patches", balls[0], "--until", "partition")
    assert r.returncode == 0, r.stderr
    # PillowPartition found every boundary triangle's label (else it refuses in one line).
    assert "TetGenMesh: relaxed " in r.stdout
    assert results_in(out) == ["partition", "partition.vtm", "report.json"]
    r = run(out, balls[0], "--patches", balls[1], "--until", "partition")
    assert r.returncode == 2 and r.stderr.count("\n") == 1, r.stderr
    assert "patch surface does not match the input surface" in r.stderr, r.stderr
    assert results_in(out) == [] and work_folders_in(out) == []


def small_cube_mesh():
    """The unit cube as 2^3 cells of 6 tets (Kuhn split), a .vtu file."""
    return write_vtu(kuhn_cube_grid(2), os.path.join(OUT, "cube.vtu"))

@pytest.mark.parametrize("mesh,problem", [
    ("torus.vtu", "partition failed: PillowPartition: boundary has genus 1"),
    ("garbage.vtu", "cannot read '%s': no reader accepts this file" % os.path.join(SRC, "Testing", "Data", "bad", "garbage.vtu")),
])
def test_bad_input_leaves_no_result(mesh, problem):
    out = stale_results("bad_" + mesh)
    r = run(out, os.path.join(SRC, "Testing", "Data", "bad", mesh))
    assert r.returncode == 2
    assert r.stderr.startswith("pillow: ") and r.stderr.count("\n") == 1 and problem in r.stderr, r.stderr
    assert results_in(out) == [] and work_folders_in(out) == []


def test_bad_option_touches_nothing():
    out = stale_results("bad_option")
    r = run(out, small_cube_mesh(), "--degree", "9")
    assert (r.returncode, r.stderr) == (2, "pillow: --degree must be in 1..5, got 9\n")
    # Options are checked before anything is touched.
    assert results_in(out) == [f for f in RESULTS]


def test_help_lists_every_option_with_its_default_and_touches_nothing():
    out = stale_results("help")
    r = run(out, "--help")
    assert r.returncode == 0 and r.stderr == "", r.stderr
    assert r.stdout.startswith("usage: pillow run MESH -o DIR [options]")
    text = " ".join(r.stdout.split())  # help lines wrap anywhere
    for action in pillow_pipeline.run_parser()._actions:
        for flag in action.option_strings:
            assert flag + " " in text or flag + "," in text, flag
        if action.option_strings and action.default is not None:
            assert "(default: %s)" % action.default in text, action.option_strings
    assert "(default: 300)" in text and "(default: least-crushed)" in text
    assert results_in(out) == [f for f in RESULTS]


def test_readme_options_table_is_runs():
    """README.md's table of run's options lists exactly the options run takes, with its defaults."""
    with open(os.path.join(SRC, "README.md"), encoding="utf-8") as f:
        rows = [line for line in f if line.startswith("| `--")]
    documented = {re.match(r"\| `(--[a-z-]+)", row).group(1): row.split(" | ")[1] for row in rows}
    parser = {a.option_strings[-1]: a.default for a in pillow_pipeline.run_parser()._actions
              if a.option_strings and a.option_strings[-1] != "--out"}
    assert sorted(documented) == sorted(parser)
    for flag, default in parser.items():
        if default is not None and flag != "--weights":
            expected = "%g" % default if isinstance(default, float) else str(default)
            assert documented[flag] == expected, flag


def bench(*args):
    # bench.py itself: `./pillow bench` would first bring its build up to date.
    cmd = ["python3", os.path.join(SRC, "Tools", "bench.py"), *args]
    return subprocess.run(cmd, capture_output=True, text=True, timeout=600)


def test_bench_takes_shared_models_by_name():
    shared = os.path.join(os.environ["PILLOW_SHARED_DIR"], "data", "models")
    files, problem = bench_tool.models_of(["spot", "hand"])
    assert problem is None
    assert os.path.samefile(files[0], os.path.join(shared, "spot.obj"))
    assert os.path.samefile(files[1], os.path.join(shared, "hand.vtu"))
    assert bench_tool.models_of(["no-such-model"])[0] is None
    assert len(bench_tool.models_of([])[0]) == len(bench_tool.shared_models()) > 0


def test_bench_never_reports_the_last_runs_results_as_this_ones(monkeypatch):
    # A `pillow run` that fails before run.py starts (here: its build) leaves no report; the
    # last run's report.json in the folder must not be read as this run's.
    out_dir = os.path.join(OUT, "bench_stale")
    out = os.path.join(out_dir, "spot-pillow")
    os.makedirs(out, exist_ok=True)
    with open(os.path.join(out, "report.json"), "w") as f:
        json.dump({"model": "spot", "method": "pillow", "status": "ok", "total_seconds": 1.0}, f)
    failing = os.path.join(out_dir, "pillow-build-fails")
    with open(failing, "w") as f:
        f.write("#!/bin/sh\necho 'pillow: build failed' >&2\nexit 2\n")
    os.chmod(failing, 0o755)
    monkeypatch.setattr(bench_tool, "PILLOW", failing)
    row = bench_tool.run_one(os.path.join(out_dir, "spot.obj"), "pillow", out_dir)
    assert row == {"model": "spot", "method": "pillow", "status": "failed", "exit_code": 2,
                   "error": "pillow: build failed"}
    assert not os.path.exists(os.path.join(out, "report.json"))


def test_bench_table_shows_the_certified_minimum():
    row = {"model": "spot", "method": "pillow", "quality": {
        "min_scaled_jacobian": 0.2351, "min_scaled_jacobian_lower": 0.2304, "avg_scaled_jacobian": 0.7}}
    lines = bench_tool.table_md([row]).splitlines()
    header = next(line for line in lines if line.startswith("| model | method |"))
    cells = next(line for line in lines if line.startswith("| spot |")).split(" | ")
    columns = header.split(" | ")
    assert len(cells) == len(columns)
    assert cells[columns.index("min SJ")] == "0.2351"
    assert cells[columns.index("min SJ lower")] == "0.2304"


def test_bench_refuses_what_is_not_a_model_before_running_anything():
    table = os.path.join(SRC, "out", "bench", "table.md")
    before = os.stat(table).st_mtime_ns if os.path.exists(table) else None
    for args, line in ((["--jobs", "2"], "pillow: bench: unknown option '--jobs' (usage: pillow bench [MODELS...])\n"),
                       ([os.path.join(SRC, "README.md")], "pillow: bench: '%s' is not a mesh "
                        "(.vtu .vtk .stl .ply .obj .vtp)\n" % os.path.join(SRC, "README.md"))):
        r = bench(*args)
        assert (r.returncode, r.stderr, r.stdout) == (2, line, ""), r.stderr
    missing = os.path.join(OUT, "missing.ply")
    r = bench(missing)
    assert r.returncode == 2 and r.stdout == "" and r.stderr.count("\n") == 1, r.stderr
    assert r.stderr.startswith("pillow: bench: cannot read '%s': no such file or shared model (" % missing)
    r = bench("--help")
    assert r.returncode == 0 and r.stdout.startswith("usage: pillow bench [MODELS...]"), r.stderr
    assert (os.stat(table).st_mtime_ns if os.path.exists(table) else None) == before


def test_partition_stage_writes_its_results_only():
    out = stale_results("until_partition")
    r = run(out, small_cube_mesh(), "--until", "partition")
    assert r.returncode == 0, r.stderr
    assert results_in(out) == ["partition", "partition.vtm", "report.json"]


def test_distortion_option_is_checked_and_runs():
    out = stale_results("distortion")
    r = run(out, small_cube_mesh(), "--distortion-iterations", "-1")
    assert (r.returncode, r.stderr) == (2, "pillow: --distortion-iterations must be in 0..100000, got -1\n")
    r = run(out, small_cube_mesh(), "--distortion-above", "1.5")
    assert (r.returncode, r.stderr) == (2, "pillow: --distortion-above must be in 0..1, got 1.5\n")
    # The cube's harmonic map crushes nothing: by default its distortion stays as it is, and
    # only with the share at 0 is it lowered (where the identity is the energy's minimum).
    for args, lowered in [((), False), (("--distortion-iterations", "50", "--distortion-above", "0"), True)]:
        r = run(out, small_cube_mesh(), "--until", "partition", *args)
        assert r.returncode == 0, r.stderr
        assert results_in(out) == ["partition", "partition.vtm", "report.json"]
        with open(os.path.join(out, "report.json")) as f:
            d = json.load(f)["distortion"]
        assert (d["iterations"], d["above"], d["crushed_share"], d["lowered"]) == (
            (50, 0.0, 0.0, True) if lowered else (300, 0.005, 0.0, False))
        # The identity gives every tet exactly its share of the cube's volume.
        assert d["min_volume_ratio_untangled"] == pytest.approx(1, abs=1e-9)
        assert d["min_volume_ratio"] == pytest.approx(1, abs=1e-9)


def test_partition_variants_are_checked_and_run():
    out = stale_results("variants")
    for args, message in [
            (("--snap-to-cut-planes", "sometimes"), "argument --snap-to-cut-planes: invalid choice: 'sometimes'"
                                                    " (choose from 'never', 'where-folded', 'always')"),
            (("--surface-relaxation", "often"), "argument --surface-relaxation: invalid choice: 'often'"
                                                " (choose from 'never', 'where-needles', 'always')"),
            (("--short-edge-share", "0.9"), "--short-edge-share must be in 0..0.5, got 0.9"),
            (("--parameter-correction", "11"), "--parameter-correction must be in 0..10, got 11"),
            (("--correction-reach", "0"), "--correction-reach must be in 0.0001..1, got 0"),
            (("--surface-hold", "2000"), "--surface-hold must be in 0..1000, got 2000"),
            (("--knot-uniform-share", "0"), "--knot-uniform-share must be in 0.01..1, got 0"),
            (("--stretch-rounds", "101"), "--stretch-rounds must be in 0..100, got 101"),
            (("--segmentation-choice", "best"), "argument --segmentation-choice: invalid choice: 'best'"
                                                " (choose from 'least-crushed', 'first')"),
            (("--surface-refit", "yes"), "argument --surface-refit: invalid choice: 'yes'"
                                         " (choose from 'on', 'off')")]:
        r = run(out, small_cube_mesh(), *args)
        assert (r.returncode, r.stderr) == (2, "pillow: %s\n" % message), args
    r = run(out, small_cube_mesh(), "--until", "partition", "--snap-to-cut-planes", "always",
            "--persistent-untangle", "off", "--segmentation-choice", "first")
    assert r.returncode == 0, r.stderr
    assert results_in(out) == ["partition", "partition.vtm", "report.json"]
    with open(os.path.join(out, "report.json")) as f:
        seg = json.load(f)["segmentation"]
    assert (seg["choice"], seg["candidate"], seg["candidates_measured"]) == ("first", 0, 1)
    reader = vtkXMLMultiBlockDataReader()
    reader.SetFileName(os.path.join(out, "partition.vtm"))
    reader.Update()
    assert reader.GetOutput().GetFieldData().GetArray("SnappedCut").GetValue(0) == 1


def test_a_run_dying_half_way_leaves_all_files_or_none():
    out = stale_results("no_display")
    r = run(out, small_cube_mesh(), "--method", "single", "--grid", "4,4,4,4", display=False)
    if r.returncode == 0:
        assert results_in(out) == RESULTS
    else:
        assert results_in(out) == [], r.stderr[-2000:]
    # The next run clears what a crash left.
    r = run(out, os.path.join(SRC, "Testing", "Data", "bad", "torus.vtu"))
    assert r.returncode == 2 and results_in(out) == [] and work_folders_in(out) == []


def test_a_chosen_segmentation_that_fails_is_followed_by_the_first():
    # The penguin with the paper's Prop. 3 as validity: no initial solids pass with either
    # segmentation. The one chosen by its harmonic map fails first, then the first segmentation
    # with the same (relocated) corners is tried, then the corners as segmented; one failure.
    out = stale_results("choice_fallback")
    penguin = os.path.join(os.environ["PILLOW_SHARED_DIR"], "data", "models", "penguin.obj")
    r = run(out, penguin, "--until", "curves", "--validity", "paper")
    assert r.returncode == 2
    lines = r.stderr.splitlines()
    assert lines.count("pillow: the chosen segmentation's initial solids failed; trying the first one") == 1
    assert lines[-1].startswith("pillow: curves stage failed: curves stage: no valid initial solids: ")
    assert " sub-grids fail Proposition 3" in lines[-1] and "as labelled (with relocated corners: " in lines[-1]
    assert results_in(out) == []


def test_report_targets_are_the_same_for_every_model():
    """`targets` in report.json: each target's value, bound and verdict, the one warning line run
    prints on a miss, and none where every target is met."""
    report = {"fitting_error_rms_rel": 0.004, "volume_rel_error": 0.012,
              "boundary_distance_rel": {"max": 0.019}, "quality": {"min_scaled_jacobian": 0.1, "certified_positive": True}}
    t = pillow_pipeline.targets_met(report)
    assert [t[k]["met"] for k in ("fit", "volume", "boundary", "min_scaled_jacobian")] == [True, False, True, True]
    assert t["volume"] == {"value": 0.012, "target": "<= 0.01", "met": False}
    assert t["certified"] and not t["all"]
    assert pillow_pipeline.missed_targets(t) == "misses the targets: volume 0.012 (target <= 0.01)"
    report["volume_rel_error"] = 0.01
    assert pillow_pipeline.targets_met(report)["all"]
    assert pillow_pipeline.missed_targets(pillow_pipeline.targets_met(report)) is None
    report["quality"]["certified_positive"] = False
    assert pillow_pipeline.missed_targets(pillow_pipeline.targets_met(report)) == "misses the targets: not certified"


def test_a_run_too_large_for_the_machine_stops_at_once_in_one_line():
    # Core's estimate (RunMemory.h) against MemAvailable, before the mesh is read; so is a mesh
    # file whose header VTK's readers must not trust (here: nesting that overflowed their stack).
    out = stale_results("too_large")
    mesh = small_cube_mesh()
    r = run(out, mesh, "--grid", "200,200,200,8")
    assert r.returncode == 2 and r.stderr.count("\n") == 1, r.stderr
    assert re.fullmatch(r"pillow: %s: too large for this machine: the run needs about 272\.8 GB of memory \(48 tets, "
                        r"27 vertices, grid 200,200,200,8 of degree 3: 9920000 control points\), [0-9.]+ GB are "
                        r"available\n" % re.escape(mesh), r.stderr), r.stderr
    assert results_in(out) == [] and work_folders_in(out) == []
    deep = os.path.join(OUT, "deep.vtu")
    with open(mesh) as f, open(deep, "w") as g:
        g.write(f.read().replace("<UnstructuredGrid>", "<UnstructuredGrid>" + "<a>" * 100000, 1))
    r = run(out, deep)
    assert (r.returncode, r.stderr) == (2, "pillow: %s: XML nested deeper than 32 levels\n" % deep)


def test_a_failed_run_leaves_no_folder_it_made():
    out = os.path.join(OUT, "never_made")
    if os.path.isdir(out):
        os.rmdir(out)
    r = run(out, os.path.join(SRC, "Testing", "Data", "bad", "garbage.vtu"))
    assert r.returncode != 0 and not os.path.exists(out), r.stderr
