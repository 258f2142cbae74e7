"""The two charts `run` writes beside jacobian.png, from report.json's numbers (matplotlib, which
Debian's paraview package depends on; no display needed):

  jacobian_histogram.png  the shares of the solids' volume by scaled Jacobian (bins of 0.05),
                          the min SJ and the 0.1 target marked;
  stage_seconds.png       a bar per stage of `run`, its seconds.
"""
SIZE = (8.0, 4.5)  # inches at 100 dpi: 800 x 450 pixels


def _figure():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=SIZE, dpi=100)
    return plt, fig, ax


def volume_histogram(report, path):
    """report["scaled_jacobian_histogram"] as bars over SJ, percent of the volume."""
    h = report["scaled_jacobian_histogram"]
    q = report["quality"]
    width = h["bin_width"]
    starts = [h["from"] + k * width for k in range(len(h["volume_share"]))]
    first = next((k for k, s in enumerate(h["volume_share"]) if s > 0), 0)
    low = min(0.0, starts[first])
    plt, fig, ax = _figure()
    ax.bar(starts, [100 * s for s in h["volume_share"]], width=width, align="edge",
           color="#3b6fb6", edgecolor="white")
    ax.axvline(q["min_scaled_jacobian"], color="#c0392b", linestyle="--",
               label="min %.3f (certified %s)" % (q["min_scaled_jacobian"], "yes" if q["certified_positive"] else "NO"))
    ax.axvline(0.1, color="#7f7f7f", linestyle=":", label="target min ≥ 0.1")
    ax.set_xlim(low, 1.0)
    ax.set_xlabel("scaled Jacobian")
    ax.set_ylabel("share of the volume (%)")
    ax.set_title("%s: scaled Jacobian by volume (mean %.3f)" % (report["model"], q["avg_scaled_jacobian"]))
    ax.legend(loc="upper left")
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)


def stage_times(report, path):
    """report["stage_seconds"] as one horizontal bar per stage, in the order they ran."""
    stages = [(name, s) for name, s in report["stage_seconds"].items() if name != "total_wall"]
    plt, fig, ax = _figure()
    names = [name for name, _ in stages][::-1]
    seconds = [s for _, s in stages][::-1]
    bars = ax.barh(names, seconds, color="#3b6fb6")
    for bar, s in zip(bars, seconds):
        ax.text(bar.get_width(), bar.get_y() + bar.get_height() / 2, " %.1f s" % s, va="center")
    ax.set_xlim(0, 1.15 * max(seconds + [1e-3]))
    ax.set_xlabel("seconds")
    ax.set_title("%s: time per stage (total %.1f s)" % (report["model"], report["total_seconds"]))
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)
