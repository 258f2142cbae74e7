"""What `pillow run` prints as it goes: one stdout line per stage (its name, seconds and key
number), nothing with --quiet; and `pillow help`, plain usage. The whole chain's lines, the
summary and the targets line are checked on the demo (render_demo.py: it renders)."""
import json
import os
import re
import subprocess

from pillow_test_meshes import kuhn_cube_grid, write_vtu

SRC = os.environ["PILLOW_SOURCE_DIR"]
OUT = os.path.join(os.environ["PILLOW_TEST_OUT"], "run_progress")
os.makedirs(OUT, exist_ok=True)
STAGE_LINE = re.compile(r"^pillow run: (\w+) +(\d+\.\d) s  (.+)$")


def run(*args):
    cmd = ["pvbatch", os.path.join(SRC, "Tools", "run.py"), *args]
    return subprocess.run(cmd, capture_output=True, text=True, timeout=600)


def test_run_prints_one_line_per_stage_and_nothing_when_quiet():
    mesh = write_vtu(kuhn_cube_grid(2), os.path.join(OUT, "cube.vtu"))
    out = os.path.join(OUT, "loud")
    r = run(mesh, "-o", out, "--until", "partition")
    assert r.returncode == 0 and r.stderr == "", r.stderr
    lines = r.stdout.splitlines()
    stages = [STAGE_LINE.match(line) for line in lines]
    assert all(stages), lines
    assert [m.group(1) for m in stages] == ["read", "partition"]
    with open(os.path.join(out, "report.json")) as f:
        report = json.load(f)
    # The cube of 2^3 Kuhn cells: 27 points, 48 tets; the partition's seven blocks.
    assert stages[0].group(3) == "27 points, 48 cells"
    assert re.fullmatch(r"7 blocks, \d+ tets", stages[1].group(3)), stages[1].group(3)
    assert abs(float(stages[1].group(2)) - report["stage_seconds"]["partition"]) <= 0.05
    quiet = os.path.join(OUT, "quiet")
    for flag in ("--quiet", "-q"):
        r = run(mesh, "-o", quiet, "--until", "partition", flag)
        assert (r.returncode, r.stdout, r.stderr) == (0, "", ""), r.stderr
        assert os.path.isfile(os.path.join(quiet, "report.json"))


def test_help_is_plain_usage():
    r = subprocess.run([os.path.join(SRC, "pillow"), "help"], capture_output=True, text=True, timeout=60)
    assert r.returncode == 0 and r.stderr == ""
    assert r.stdout.startswith("usage: ./pillow COMMAND [arguments]\n")
    for command in ("demo", "test", "run MESH -o DIR", "check SOLIDS.xml", "bench"):
        assert "\n  " + command in r.stdout, command
    # No markdown: no table rows, code quotes, headings or emphasis.
    assert not re.search(r"[`|*#]", r.stdout), r.stdout
