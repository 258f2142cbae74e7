"""The output folder of a run: nothing in it ever looks like a result unless the run finished.

A run writes into a hidden work folder of DIR and moves its files in at the end, report.json
last (and removes an earlier run's report.json first): a run that fails, is killed (SIGTERM,
SIGINT, SIGKILL) or crashes at any stage leaves no result file, and the next run into DIR clears
what it left. A killed run's work folder is removed by a watcher process that outlives it.
"""
import glob
import os
import shutil
import signal
import subprocess
import tempfile

RESULT_FILES = ("report.json", "solids.xml", "solids.vtu", "partition.vtm", "jacobian.png",
                "jacobian_histogram.png", "stage_seconds.png")
WORK_PREFIX = ".pillow-run-"
# Signals that end a run at once, in the middle of a filter's C++ too (Python's own handlers
# would wait for it to return; ParaView's logger would print a stack trace first).
STOP_SIGNALS = (signal.SIGTERM, signal.SIGINT, signal.SIGHUP)


def remove_results(out, keep=()):
    """Deletes the result files of a run from out (partition.vtm with its folder of pieces;
    report.json first) and the work folders of killed or crashed runs."""
    for work in glob.glob(os.path.join(out, WORK_PREFIX + "*")):
        shutil.rmtree(work, ignore_errors=True)
    for name in RESULT_FILES:
        path = os.path.join(out, name)
        if name not in keep and os.path.exists(path):
            os.remove(path)
    pieces = os.path.join(out, "partition")
    if "partition.vtm" not in keep and os.path.isdir(pieces):
        shutil.rmtree(pieces)


def _watch(work):
    """A shell that removes work once this process has ended, however it ended: it waits for
    the end of a pipe only this process holds (closed by the kernel, SIGKILL included)."""
    read_end, write_end = os.pipe()
    subprocess.Popen(["/bin/sh", "-c", 'read _ ; rm -rf -- "$1"', "pillow-watch", work],
                     stdin=read_end, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                     start_new_session=True)  # a Ctrl-C to the run's group must not end it first
    os.close(read_end)
    return write_end  # kept open (not inherited: os.pipe's ends are close-on-exec) until exit


def _move_in(work, out):
    """Moves work's files into out, report.json last, with the stop signals held back meanwhile
    (only SIGKILL can leave a part of them)."""
    names = sorted(os.listdir(work), key=lambda n: (n == "report.json", n))
    held = signal.pthread_sigmask(signal.SIG_BLOCK, STOP_SIGNALS)
    try:
        for name in names:
            os.replace(os.path.join(work, name), os.path.join(out, name))
    finally:
        signal.pthread_sigmask(signal.SIG_SETMASK, held)


def run_into(out, write):
    """Calls write(work) with a hidden work folder of out and moves what it wrote into out
    when it returns; returns its value. On any failure nothing is moved, and a folder out
    that the run made is removed again."""
    for s in STOP_SIGNALS:
        signal.signal(s, signal.SIG_DFL)
    created = not os.path.isdir(out)
    os.makedirs(out, exist_ok=True)
    remove_results(out)
    work = tempfile.mkdtemp(prefix=WORK_PREFIX, dir=out)
    watcher = _watch(work)
    try:
        value = write(work)
        _move_in(work, out)
        return value
    except BaseException:
        shutil.rmtree(work, ignore_errors=True)
        if created and not os.listdir(out):  # a failed run leaves no folder it made
            os.rmdir(out)
        raise
    finally:
        shutil.rmtree(work, ignore_errors=True)
        os.close(watcher)
