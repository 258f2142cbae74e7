"""A pvserver on a free localhost port for client-server tests, which never outlives its test:
killed on exit of the `with` block (also on failure), by the kernel if the test process dies
(PR_SET_PDEATHSIG), and by its own --timeout otherwise."""
import contextlib
import ctypes
import os
import queue
import signal
import socket
import subprocess
import threading
import time

STARTUP_SECONDS = 60
SESSION_MINUTES = 10
PR_SET_PDEATHSIG = 1


def free_port():
    """A port nobody listens on now (another process may take it before pvserver does: retried)."""
    with socket.socket() as s:
        s.bind(("localhost", 0))
        return s.getsockname()[1]


def _die_with_parent():
    ctypes.CDLL(None, use_errno=True).prctl(PR_SET_PDEATHSIG, signal.SIGKILL)


def _lines(stream, sink):
    for line in stream:
        sink.put(line)
    sink.put(None)


def _start(port):
    """The pvserver process once it accepts connections, or None with its output if it quit."""
    server = subprocess.Popen(
        [os.environ.get("PILLOW_PVSERVER", "pvserver"), "--server-port=%d" % port,
         "--timeout=%d" % SESSION_MINUTES],
        stdout=subprocess.PIPE, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL, text=True,
        preexec_fn=_die_with_parent)
    lines = queue.Queue()
    threading.Thread(target=_lines, args=(server.stdout, lines), daemon=True).start()
    output, deadline = [], time.monotonic() + STARTUP_SECONDS
    while True:
        try:
            line = lines.get(timeout=max(0.0, deadline - time.monotonic()))
        except queue.Empty:
            _stop(server)
            raise RuntimeError("pvserver did not accept connections within %d s:\n%s"
                               % (STARTUP_SECONDS, "".join(output)))
        if line is None:
            server.wait()
            return None, "".join(output)
        output.append(line)
        if "Accepting connection" in line:
            return server, ""


def _stop(server):
    """SIGKILL: pvserver keeps running after pvpython's Disconnect, and SIGTERM makes it print
    a stack trace."""
    server.kill()
    server.wait(timeout=30)


@contextlib.contextmanager
def running(attempts=3):
    """Yields the port of a running pvserver; stops it afterwards."""
    problems = []
    for _ in range(attempts):
        port = free_port()
        server, output = _start(port)
        if server is not None:
            break
        problems.append("port %d: %s" % (port, output.strip()))
    else:
        raise RuntimeError("pvserver did not start:\n" + "\n".join(problems))
    try:
        yield port
    finally:
        _stop(server)
