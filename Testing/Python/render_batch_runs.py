"""`./pillow run` as a user with a batch of models runs it (pvbatch under Xvfb: the runs render
jacobian.png on its display). A run killed half-way (SIGKILL, SIGTERM) leaves no result in its
folder and the next run into it succeeds; four runs at once from this checkout (xargs -P 4)
all succeed with the same solids.xml bytes as a run alone, and the build folder they share is
left as it was (an up-to-date build writes no log)."""
import glob
import os
import shutil
import signal
import subprocess
import sys
import time

SRC = os.environ["PILLOW_SOURCE_DIR"]
sys.path.insert(0, os.path.join(SRC, "Testing", "Python"))
from pillow_test_meshes import kuhn_cube_grid, write_vtu  # noqa: E402

OUT = os.path.join(os.environ["PILLOW_TEST_OUT"], "batch_runs")
RESULTS = ("jacobian.png", "partition", "partition.vtm", "report.json", "solids.vtu", "solids.xml")
os.makedirs(OUT, exist_ok=True)
MESH = write_vtu(kuhn_cube_grid(4), os.path.join(OUT, "cube.vtu"))  # 384 tets: seconds a run


def check(cond, what):
    if not cond:
        print("FAILED:", what)
        sys.exit(1)


def start(out):
    cmd = [os.path.join(SRC, "pillow"), "run", MESH, "-o", out, "--grid", "4,4,4,4"]
    return subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            start_new_session=True)


def results_in(out):
    return sorted(f for f in os.listdir(out) if f in RESULTS) if os.path.isdir(out) else []


def work_folders(out):
    return glob.glob(os.path.join(out, ".pillow-run-*"))


def wait_for(what, deadline_s=120):
    end = time.time() + deadline_s
    while not what():
        check(time.time() < end, "waited %d s" % deadline_s)
        time.sleep(0.01)


def solids_of(out):
    with open(os.path.join(out, "solids.xml"), "rb") as f:
        return f.read()


# Killed runs: half-way (the partition written, the fitting running; jacobian.png takes seconds
# more), by SIGTERM and by SIGKILL, into a folder holding an earlier run's results.
killed = os.path.join(OUT, "killed")
shutil.rmtree(killed, ignore_errors=True)
os.makedirs(os.path.join(killed, "partition"), exist_ok=True)
for name in RESULTS:
    if name == "partition":
        continue
    with open(os.path.join(killed, name), "w") as f:
        f.write("an earlier run's\n")
for sig in (signal.SIGTERM, signal.SIGKILL):
    run = start(killed)
    wait_for(lambda: glob.glob(os.path.join(killed, ".pillow-run-*", "partition.vtm")) or run.poll() is not None)
    run.send_signal(sig)
    run.communicate()
    check(run.returncode == -sig, "%s: exit %s" % (sig.name, run.returncode))
    check(results_in(killed) == [], "%s left %s" % (sig.name, results_in(killed)))
    # Its work folder goes with it (a watcher removes it when the run's process ends).
    wait_for(lambda: not work_folders(killed), 30)
    check(results_in(killed) == [], "results after %s" % sig.name)

# The next run into the folder succeeds: the reference of the parallel runs.

def logs():
    """The build's logs and any log in the source folder, with their times of change."""
    paths = glob.glob(os.path.join(os.environ["PILLOW_BUILD_DIR"], "pillow-*.log")) + glob.glob(os.path.join(SRC, "*.log"))
    return {p: os.stat(p).st_mtime_ns for p in paths}


logs_before = logs()
run = start(killed)
_, err = run.communicate()
check(run.returncode == 0, "run after the kills: %s" % err)
check(results_in(killed) == sorted(RESULTS) and not work_folders(killed), "results %s" % results_in(killed))
alone = solids_of(killed)

# Four at once, each into its own folder.
outs = [os.path.join(OUT, "parallel_%d" % i) for i in range(4)]
runs = [start(out) for out in outs]
for out, run in zip(outs, runs):
    _, err = run.communicate()
    check(run.returncode == 0, "parallel run into %s: %s" % (out, err))
    check(results_in(out) == sorted(RESULTS), "%s holds %s" % (out, results_in(out)))
    check(solids_of(out) == alone, "%s/solids.xml differs from the run alone" % out)
check(logs() == logs_before, "logs written: %s, were %s" % (logs(), logs_before))
print("batch runs OK")
