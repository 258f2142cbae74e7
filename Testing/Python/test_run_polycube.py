"""`pillow run --layout polycube` refuses to stop where its one filter cannot: one line, non-zero
exit (the runs, from a labelling and from the shape alone: render_run_polycube.py, under Xvfb)."""
import os
import subprocess

from pillow_test_meshes import ball_with_finger_inputs

SRC = os.environ["PILLOW_SOURCE_DIR"]
OUT = os.path.join(os.environ["PILLOW_TEST_OUT"], "run_polycube")
os.makedirs(OUT, exist_ok=True)


def test_polycube_layout_refuses_what_it_cannot_stop_at():
    mesh, labels = ball_with_finger_inputs(OUT)
    cmd = ["pvbatch", os.path.join(SRC, "Tools", "run.py"), mesh, "--layout", "polycube", "--patches", labels,
           "--until", "partition", "-o", os.path.join(OUT, "partition_only")]
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=600)
    assert r.returncode != 0 and "--until partition" in r.stderr, r.stderr
