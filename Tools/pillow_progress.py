"""What `run` and `demo` print as they go (stdout): one line per stage when it ends (its name,
its seconds, its key number) and, at the end, a summary line and which targets the result met.
`run --quiet` prints none of it; warnings and the one error line go to stderr either way."""
import sys


class Progress:
    """Prints "pillow PROG: STAGE  SECONDS s  KEY" lines, or nothing when quiet."""

    def __init__(self, prog, quiet):
        self.prefix = "pillow %s: " % prog
        self.quiet = quiet

    def say(self, text):
        if not self.quiet:
            sys.stdout.write(self.prefix + text + "\n")
            sys.stdout.flush()  # as it goes, also into a pipe

    def stage(self, name, seconds, key):
        self.say("%-9s %6.1f s  %s" % (name, seconds, key))


def fit_key(solids, field):
    """A fitting stage's key number: its RMS fitting error (field data FittingErrorRMS)."""
    rms = field(solids, "FittingErrorRMS")
    return "fitting error %.2f%% of the diagonal" % (100 * rms) if rms is not None else "fitted"


def quality_key(row):
    """The quality stage's key numbers: the least scaled Jacobian and the certificate."""
    return "min scaled Jacobian %.4f, %s" % (
        row.get("MinScaledJacobian") or 0.0,
        "certified det J > 0" if row.get("CertifiedPositive") else "NOT certified")


def summary(report, out):
    """The end's line: the model, the elements, the fit, the quality, the time, where."""
    q = report["quality"]
    return ("%s, %d Bézier elements, fitting error %.2g of the diagonal, min scaled Jacobian %.4f, "
            "mean %.3f, %s, %.0f s; files in %s"
            % (report["model"], q["elements"], report["fitting_error_rms_rel"] or 0.0,
               q["min_scaled_jacobian"] or 0.0, q["avg_scaled_jacobian"] or 0.0,
               "certified det J > 0" if q["certified_positive"] else "NOT certified",
               report["total_seconds"], out))


LABELS = {"fit": ("fit", True), "volume": ("volume", True), "boundary": ("boundary", True),
          "min_scaled_jacobian": ("min SJ", False)}


def targets(targets_met):
    """Which of report.json's `targets` the result met and which it missed, with the values."""
    met, missed = [], []
    for name, (label, share) in LABELS.items():
        t = targets_met.get(name)
        if t is None:
            continue
        value = "n/a" if t["value"] is None else ("%.2f%%" % (100 * t["value"]) if share else "%.3f" % t["value"])
        bound = t["target"].split()
        limit = "%g%%" % (100 * float(bound[1])) if share else bound[1]
        (met if t["met"] else missed).append("%s %s (target %s %s)" % (label, value, "≤" if bound[0] == "<=" else "≥", limit))
    (met if targets_met.get("certified") else missed).append("certified")
    return "meets " + (", ".join(met) or "no target") + ("; misses " + ", ".join(missed) if missed else "")
