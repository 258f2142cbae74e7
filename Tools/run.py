"""`./pillow run MESH -o DIR [options]`: the whole PillowSplines chain through ParaView.

Runs under pvbatch with the plugin (env PILLOW_PLUGIN). Writes DIR/partition.vtm,
DIR/solids.xml, DIR/solids.vtu, DIR/report.json and DIR/jacobian.png (see the contract), and
beside it jacobian_histogram.png and stage_seconds.png. Prints a line per stage as it ends, a
summary and the targets met (pillow_progress; --quiet: none of them).
`-h`/`--help` prints the options and their defaults. Any failure: one line "pillow: ..." on
stderr, a non-zero exit, and no result file in DIR (a result not certified valid leaves only
report.json, with status "invalid").
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import pillow_pipeline as pp  # noqa: E402
import pillow_progress  # noqa: E402


def main(argv):
    try:
        opts = pp.parse_run_args(argv)
    except pp.HelpRequested as h:
        sys.stdout.write(str(h))
        return 0
    except pp.PillowError as e:
        return pp.fail(str(e))
    try:
        report = pp.run_chain(opts)
    except Exception as e:  # noqa: BLE001 (one line, not a traceback, whatever went wrong)
        return pp.fail(str(e) if isinstance(e, pp.PillowError) else "internal error: %r" % e)
    if "targets" in report:  # not after --until partition: no solids, no targets
        opts.progress.say(pillow_progress.summary(report, opts.out))  # as demo (not --quiet)
        opts.progress.say(pillow_progress.targets(report["targets"]))
        missed = pp.missed_targets(report["targets"])
        if report.get("status") == "ok" and missed:
            print("pillow: warning: " + missed, file=sys.stderr)
    return 0 if report.get("status") == "ok" else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
