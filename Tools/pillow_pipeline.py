"""The PillowSplines filter chain as a ParaView pipeline (pvbatch/pvpython, builtin session).

reader -> [TetGenMesh] -> PillowStart (PillowPartition and CurveFit, the partition retried where
the curves cannot start) -> SurfaceFit -> TBSFit -> SmoothFair -> ScaledJacobian, or PillowStart
(the partition only) -> SingleSolidFit -> ScaledJacobian (--method single).
Used by run.py (./pillow run), demo.py and bench.py.
"""
import argparse
import json
import os
import resource
import shutil
import sys
import tempfile
import textwrap
import time

import pillow_progress
from pillow_outdir import RESULT_FILES, remove_results, run_into  # noqa: F401 (bench.py's)

STAGES = ["partition", "curves", "surfaces", "solids", "smooth"]
# --weights keys: the paper's symbols (Table 3) or their spelled-out names.
WEIGHT_KEYS = {
    "lambda_c": ("λc", "lambda_c", "LambdaC"),
    "lambda_s": ("λs", "lambda_s", "LambdaS"),
    "mu_s": ("μs", "mu_s", "MuS"),
    "lambda_h": ("λh", "lambda_h", "LambdaH"),
    "mu_h": ("μh", "mu_h", "MuH"),
    "lambda_f": ("λf", "lambda_f", "LambdaF"),
}
SURFACE_EXTENSIONS = (".stl", ".ply", ".obj", ".vtp", ".off", ".g")


class PillowError(Exception):
    """A failure to report as one line on stderr."""


def fail(message):
    print("pillow: " + message, file=sys.stderr)
    sys.stderr.flush()
    return 2


class _Parser(argparse.ArgumentParser):
    def error(self, message):
        raise PillowError(message)


def _grid(text):
    try:
        g = [int(v) for v in text.split(",")]
    except ValueError:
        raise PillowError("--grid must be four integers M,N,K,L, got '%s'" % text)
    if len(g) != 4:
        raise PillowError("--grid must be four integers M,N,K,L, got '%s'" % text)
    return g


SNAPPING = {"never": 0, "where-folded": 1, "always": 2}  # PillowPartition.SnapToCutPlanes
RELAXATION = {"never": 0, "where-needles": 1, "always": 2}  # TetGenMesh.SurfaceRelaxation
RELOCATION = {"never": 0, "always": 1, "auto": 2}  # PillowPartition.RelocateCorners
ON_OFF = {"off": 0, "on": 1}
FIT_STAGES = ("PillowStart", "SurfaceFit", "TBSFit", "SmoothFair")  # their common settings
# Each of run's options that sets filter properties: its dest, the proxies run gives it to, the
# property, and the property's value for the option's. run builds its filters from this table,
# and Testing/Python/test_defaults.py checks run's defaults against the filters' by it.
OPTION_PROPERTIES = [
    ("grid", ("PillowStart", "SingleSolidFit", "PolycubeFit"), "Grid", lambda g: list(g) if g else [0, 0, 0, 0]),
    ("degree", ("PillowStart", "SingleSolidFit", "PolycubeFit"), "Degree", int),
    ("validity", FIT_STAGES, "Validity", {"paper": 0, "certified": 1}.get),
    ("weight_search", FIT_STAGES, "WeightSearch", {"paper": 0, "violations": 1}.get),
    ("knot_uniform_share", ("PillowStart",), "KnotUniformShare", float),
    ("parameter_correction", ("PillowStart", "SurfaceFit"), "ParameterCorrection", int),
    ("correction_reach", ("PillowStart", "SurfaceFit"), "CorrectionReach", float),
    ("surface_hold", ("SmoothFair",), "SurfaceHold", float),
    ("surface_refit", ("TBSFit",), "SurfaceRefit", ON_OFF.get),
    ("relocate_corners", ("PillowStart",), "RelocateCorners", RELOCATION.get),
    ("segmentation_choice", ("PillowStart",), "ChooseSegmentation", {"first": 0, "least-crushed": 1}.get),
    ("stretch_rounds", ("PillowStart",), "StretchRounds", int),
    ("distortion_iterations", ("PillowStart",), "DistortionIterations", int),
    ("distortion_above", ("PillowStart",), "DistortionAbove", float),
    ("persistent_untangle", ("PillowStart",), "PersistentUntangle", ON_OFF.get),
    ("snap_to_cut_planes", ("PillowStart",), "SnapToCutPlanes", SNAPPING.get),
    ("short_edge_share", ("TetGenMesh",), "ShortEdgeShare", float),
    ("surface_relaxation", ("TetGenMesh",), "SurfaceRelaxation", RELAXATION.get),
]
WEIGHT_PROPERTIES = {"lambda_c": "LambdaC", "lambda_s": "LambdaS", "mu_s": "MuS",
                     "lambda_h": "LambdaH", "mu_h": "MuH", "lambda_f": "LambdaF"}
# PillowPartition's stages, its field data Seconds_<stage> (summed over the recipe's attempts).
PARTITION_STAGES = ("validation", "segmentation", "parameterization", "partition", "output")


def option_properties(proxy, opts):
    """The properties run sets on its filter `proxy` from its options."""
    return {prop: value(getattr(opts, dest)) for dest, proxies, prop, value in OPTION_PROPERTIES
            if proxy in proxies}


def weight_properties(weights, opts):
    """The --weights file's weights among `weights` (keys of WEIGHT_KEYS), as properties."""
    return {WEIGHT_PROPERTIES[w]: opts.weights[w] for w in weights if w in opts.weights}


class _DefaultsShown(argparse.HelpFormatter):
    """Each option's help with its default, where it has one."""

    def _get_help_string(self, action):
        if action.default is None or action.default is argparse.SUPPRESS or not action.option_strings:
            return action.help
        return action.help + " (default: %(default)s)"

    def _split_lines(self, text, width):
        # Never inside a value such as least-crushed.
        return textwrap.wrap(" ".join(text.split()), width, break_on_hyphens=False)


class HelpRequested(Exception):
    """`run -h`: the usage text to print (exit 0, nothing run)."""


def run_parser():
    """`run`'s options, each with its default and range (README.md says why each default)."""
    p = _Parser(prog="pillow run", add_help=False,
                usage="pillow run MESH -o DIR [options]",
                description="The whole PillowSplines chain on a tet mesh or closed surface; writes "
                            "DIR/solids.xml, solids.vtu, partition.vtm, report.json, jacobian.png, "
                            "jacobian_histogram.png, stage_seconds.png, and prints a line per stage.",
                formatter_class=_DefaultsShown)
    p.add_argument("mesh", metavar="MESH", help="tet mesh or closed surface (.vtu .vtk .stl .ply .obj .vtp ...)")
    p.add_argument("-o", "--out", required=True, metavar="DIR", help="output folder DIR")
    p.add_argument("-q", "--quiet", action="store_true", default=None,
                   help="no progress lines (one per stage) and no summary on stdout")
    a = p.add_argument_group("fitting")
    a.add_argument("--grid", type=str, default=None, metavar="M,N,K,L",
                   help="M,N,K,L control points (core M×N×K, pillow layers L); default from the mesh size")
    a.add_argument("--degree", type=int, default=3, metavar="D", help="B-spline degree, 1..5")
    a.add_argument("--method", choices=["pillow", "single"], default="pillow",
                   help="single: one unconstrained solid over the cube (the paper's ref. [20])")
    a.add_argument("--until", choices=STAGES, default="smooth", help="last stage run")
    a.add_argument("--weights", default=None, metavar="FILE", help="JSON file of λc, λs, μs, λh, μh, λf")
    a.add_argument("--validity", choices=["paper", "certified"], default="certified",
                   help="paper: Props. 1-3; certified: Bernstein coefficients of det J")
    a.add_argument("--weight-search", choices=["paper", "violations"], default="violations",
                   help="which points the GFD searches a weight τ for (paper: all)")
    a.add_argument("--knot-uniform-share", type=float, default=0.3, metavar="S",
                   help="0.01..1: knots follow the outer surface's area; 1: uniform knots")
    a.add_argument("--parameter-correction", type=int, default=2, metavar="N",
                   help="0..10 rounds of foot-point parameter correction of curves and faces")
    a.add_argument("--correction-reach", type=float, default=0.005, metavar="S",
                   help="0.0001..1: farthest foot point that moves a parameter (share of the data's extent)")
    a.add_argument("--surface-hold", type=float, default=1, metavar="W",
                   help="0..1000: weight holding the outer surface in the quality pass")
    a.add_argument("--surface-refit", choices=["on", "off"], default="off",
                   help="refit the faces SurfaceFit's validity held, after the solids")
    s = p.add_argument_group("segmentation and cube map")
    s.add_argument("--patches", default=None, metavar="FILE",
                   help="surface with cell array PatchId 0..5 (the six patches; with --layout polycube, each "
                        "triangle's direction -X +X -Y +Y -Z +Z); default: automatic")
    s.add_argument("--layout", choices=["pillow", "polycube"], default="pillow",
                   help="polycube: a pillowed polycube, a block per cell and per boundary square, of the "
                        "labelling --patches gives or found from the shape")
    s.add_argument("--relocate-corners", choices=["auto", "always", "never"], default="auto",
                   help="slide patch corners to an even layout (auto: without where it fails)")
    s.add_argument("--segmentation-choice", choices=["least-crushed", "first"], default="least-crushed",
                   help="which automatic segmentation is kept")
    s.add_argument("--stretch-rounds", type=int, default=10, metavar="N",
                   help="0..100 stretch-minimizing rounds of the face maps; 0: mean-value map")
    s.add_argument("--distortion-iterations", type=int, default=300, metavar="N",
                   help="0..100000 iterations lowering the cube map's distortion; 0: harmonic map")
    s.add_argument("--distortion-above", type=float, default=0.005, metavar="S",
                   help="0..1: lower it only where the harmonic map crushes this share of the volume")
    s.add_argument("--persistent-untangle", choices=["on", "off"], default="on",
                   help="retry untangling persistently where tets stay inverted")
    s.add_argument("--snap-to-cut-planes", choices=list(SNAPPING), default="where-folded",
                   help="snap vertices near the pillow cut planes onto them")
    m = p.add_argument_group("surface input (TetGen)")
    m.add_argument("--short-edge-share", type=float, default=0.0, metavar="S",
                   help="0..0.5: collapse surface edges shorter than this share of the mean")
    m.add_argument("--surface-relaxation", choices=list(RELAXATION), default="where-needles",
                   help="tangential relaxation of the surface before meshing")
    return p


def parse_run_args(argv, prog="run"):
    """run's options; `prog` names the command in the progress lines (run, demo)."""
    p = run_parser()
    if "-h" in argv or "--help" in argv:
        raise HelpRequested(p.format_help())
    try:
        opts = p.parse_args(argv)
    except SystemExit:
        raise PillowError("bad arguments: " + " ".join(argv))
    opts.argv = ["run"] + list(argv)
    opts.progress = pillow_progress.Progress(prog, bool(opts.quiet))
    if not 0 <= opts.stretch_rounds <= 100:
        raise PillowError("--stretch-rounds must be in 0..100, got %d" % opts.stretch_rounds)
    if not 0 <= opts.distortion_iterations <= 100000:
        raise PillowError("--distortion-iterations must be in 0..100000, got %d"
                          % opts.distortion_iterations)
    if not 0 <= opts.distortion_above <= 1:
        raise PillowError("--distortion-above must be in 0..1, got %g" % opts.distortion_above)
    if not 0 <= opts.short_edge_share <= 0.5:
        raise PillowError("--short-edge-share must be in 0..0.5, got %g" % opts.short_edge_share)
    if not 0 <= opts.parameter_correction <= 10:
        raise PillowError("--parameter-correction must be in 0..10, got %d" % opts.parameter_correction)
    if not 0.0001 <= opts.correction_reach <= 1:
        raise PillowError("--correction-reach must be in 0.0001..1, got %g" % opts.correction_reach)
    if not 0.01 <= opts.knot_uniform_share <= 1:
        raise PillowError("--knot-uniform-share must be in 0.01..1, got %g" % opts.knot_uniform_share)
    if not 0 <= opts.surface_hold <= 1000:
        raise PillowError("--surface-hold must be in 0..1000, got %g" % opts.surface_hold)
    if not 1 <= opts.degree <= 5:
        raise PillowError("--degree must be in 1..5, got %d" % opts.degree)
    if opts.grid is not None:
        opts.grid = _grid(opts.grid)
        for g in opts.grid:
            if g < opts.degree + 1 or g > 200:
                raise PillowError("--grid values must be in %d..200 for degree %d, got %s"
                                  % (opts.degree + 1, opts.degree, ",".join(map(str, opts.grid))))
    opts.weights = read_weights(opts.weights) if opts.weights else {}
    if not os.path.isfile(opts.mesh):
        raise PillowError("cannot read '%s': no such file" % opts.mesh)
    if opts.patches and not os.path.isfile(opts.patches):
        raise PillowError("cannot read patches '%s': no such file" % opts.patches)
    if opts.layout == "polycube":
        if opts.method != "pillow" or opts.until == "partition":
            raise PillowError("--layout polycube fits in one filter: it takes neither --method single nor "
                              "--until partition")
    return opts


def read_weights(path):
    try:
        with open(path, encoding="utf-8") as f:
            raw = json.load(f)
    except (OSError, ValueError) as e:
        raise PillowError("cannot read weights '%s': %s" % (path, e))
    if not isinstance(raw, dict):
        raise PillowError("weights '%s' must be a JSON object" % path)
    out = {}
    for key, value in raw.items():
        name = next((k for k, alias in WEIGHT_KEYS.items() if key in alias), None)
        if name is None:
            raise PillowError("weights '%s': unknown key '%s' (use %s)"
                              % (path, key, ", ".join(WEIGHT_KEYS)))
        if not isinstance(value, (int, float)) or not 0.0 <= value <= 1.0:
            raise PillowError("weights '%s': %s must be a number in [0, 1]" % (path, key))
        out[name] = float(value)
    if out.get("lambda_s", 0) + out.get("mu_s", 0) > 1 or out.get("lambda_h", 0) + out.get("mu_h", 0) > 1:
        raise PillowError("weights '%s': λ + μ must not exceed 1 (eqs. 20, 24)" % path)
    return out


OUR_CLASSES = ("vtkPillow", "vtkCurveFit", "vtkSurfaceFit", "vtkTBSFit", "vtkSmoothFair",
               "vtkSingleSolidFit", "vtkScaledJacobian", "vtkTetGenMesh", "vtkGismo")


class _Messages:
    """Collects VTK's errors in a log file instead of letting them print multi-line noise."""

    def __init__(self):
        from vtkmodules.vtkCommonCore import vtkLogger
        import atexit
        fd, self.path = tempfile.mkstemp(prefix="pillow-vtk-", suffix=".log")
        os.close(fd)
        atexit.register(lambda p=self.path: os.path.exists(p) and os.remove(p))
        vtkLogger.SetStderrVerbosity(vtkLogger.VERBOSITY_OFF)
        vtkLogger.LogToFile(self.path, vtkLogger.TRUNCATE, vtkLogger.VERBOSITY_WARNING)
        self.offset = 0
        self.warnings = []

    def _new_lines(self):
        with open(self.path, encoding="utf-8", errors="replace") as f:
            f.seek(self.offset)
            lines = f.readlines()
            self.offset = f.tell()
        self.warnings += [l.split("WARN| ", 1)[1].strip() for l in lines if "WARN| " in l]
        return lines

    def take_warnings(self, cls):
        """The new warnings of the filter class cls, their text."""
        self._new_lines()
        ours = [w.split("): ", 1)[1] for w in self.warnings if w.startswith(cls + " (") and "): " in w]
        self.warnings = []
        return ours

    def take_error(self):
        """The most telling new error: the first from one of our filters, else the first one."""
        lines = self._new_lines()
        errors = [l.split("ERR| ", 1)[1].strip() for l in lines if "ERR| " in l]
        ours = [e for e in errors if e.startswith(OUR_CLASSES)]
        chosen = (ours or errors or [None])[0]
        if chosen and "): " in chosen:
            chosen = chosen.split("): ", 1)[1]
        return chosen


_loaded_plugins = set()


def load_plugin(ns):
    """Loads the plugin once per process (a second LoadPlugin logs a spurious error)."""
    from paraview.simple import LoadPlugin
    plugin = os.environ.get("PILLOW_PLUGIN")
    if plugin in _loaded_plugins:
        return
    if not plugin or not os.path.isfile(plugin):
        raise PillowError("plugin not found (PILLOW_PLUGIN=%s); build with ./pillow test first" % plugin)
    LoadPlugin(plugin, remote=False, ns=ns)
    _loaded_plugins.add(plugin)


def _update(proxy, messages, what, port=0):
    """Updates proxy; its error as PillowError "what: error", or as the filter words it where
    what is None (PillowStart names the part that failed)."""
    proxy.UpdatePipeline()
    err = messages.take_error()
    info = proxy.GetDataInformation(port)
    if err or info.GetNumberOfPoints() == 0:
        raise PillowError(err if err and what is None else "%s: %s" % (what or "partition failed", err or "empty output"))
    return info


def _field(data, name, default=None):
    arr = data.GetFieldData().GetAbstractArray(name)
    if arr is None:
        return default
    if arr.IsA("vtkStringArray"):
        return arr.GetValue(0)
    if arr.GetNumberOfTuples() * arr.GetNumberOfComponents() == 1:
        return arr.GetTuple1(0)
    return [arr.GetComponent(0, c) for c in range(arr.GetNumberOfComponents())]


def _solids_of(proxy):
    """A fitting filter's solids: block 0 of its first output."""
    return proxy.GetClientSideObject().GetOutputDataObject(0).GetBlock(0)


def peak_rss_mb():
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0


def _open(pv, path, what):
    """ParaView's reader of the file; OpenDataFile returns None for unknown extensions and
    raises for files no reader of the extension accepts."""
    try:
        reader = pv.OpenDataFile(path)
    except RuntimeError:
        reader = None
    if reader is None:
        raise PillowError("cannot read %s'%s': no reader accepts this file" % (what, path))
    return reader


def run_chain(opts):
    """Runs the chain, writes the contract files into opts.out, returns the report dict. The
    files are written into a hidden folder of opts.out first and moved in when the run ends, so
    that a run that fails, crashes or is killed half-way leaves nothing that looks like a
    result (pillow_outdir)."""
    return run_into(opts.out, lambda work: _run_chain_into(opts, work))


def check_size(opts):
    """Refuses at once, in one line, a mesh file whose header a reader must not trust or a run
    too large for this machine's memory (Core's estimate: `pillow-cli fits`, RunMemory.h)."""
    import subprocess
    cli = os.path.join(os.environ.get("PILLOW_BIN", ""), "pillow-cli")
    if not os.path.isfile(cli):
        return  # the filters check the sizes again, with the mesh read
    blocks = 0 if opts.until == "partition" else 1 if opts.method == "single" else 7
    cmd = [cli, "fits", opts.mesh, "--degree", str(opts.degree), "--blocks", str(blocks)]
    if opts.grid:
        cmd += ["--grid", ",".join(map(str, opts.grid))]
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        raise PillowError((r.stderr.strip().splitlines() or ["size check failed"])[-1].replace("pillow: ", "", 1))


def _run_chain_into(opts, work):
    check_size(opts)
    import paraview.simple as pv
    from paraview import servermanager as sm

    ns = vars(pv)
    load_plugin(ns)
    messages = _Messages()
    t0 = time.time()
    stage_seconds = {}
    model = os.path.splitext(os.path.basename(opts.mesh))[0]

    def timed(name, fn, key=None):
        """Runs stage `name`, adds its seconds; its progress line with key(its result)."""
        start = time.time()
        try:
            result = fn()
        finally:
            stage_seconds[name] = round(stage_seconds.get(name, 0) + time.time() - start, 3)
        if key is not None:
            opts.progress.stage(name, time.time() - start, key(result))
        return result

    reader = _open(pv, opts.mesh, "")
    info = timed("read", lambda: _update(reader, messages, "cannot read '%s'" % opts.mesh),
                 lambda i: "%d points, %d cells" % (i.GetNumberOfPoints(), i.GetNumberOfCells()))
    mesh = reader
    patches = None
    if opts.patches:
        patches = _open(pv, opts.patches, "patches ")
        _update(patches, messages, "cannot read patches '%s'" % opts.patches)
    if info.GetDataSetTypeAsString() == "vtkPolyData" or opts.mesh.lower().endswith(SURFACE_EXTENSIONS):
        # The patches label the surface as given; TetGenMesh carries them through its repairs
        # and relaxation to its Boundary output, the mesh's boundary.
        mesh = ns["TetGenMesh"](Input=reader, **option_properties("TetGenMesh", opts),
                                **({"Patches": patches} if patches else {}))
        timed("tetgen", lambda: _update(mesh, messages, "tetrahedralization failed"),
              lambda i: "%d tets, %d vertices" % (i.GetNumberOfCells(), i.GetNumberOfPoints()))
        if patches:
            patches = pv.OutputPort(mesh, 1)
    # The stages after PillowStart's curves.
    chain = [("surfaces", "SurfaceFit", ("lambda_s", "mu_s")),
             ("solids", "TBSFit", ("lambda_h", "mu_h")),
             ("smooth", "SmoothFair", ("lambda_f",))]

    def stage_proxy(stage, proxy_name, weights, upstream):
        return ns[proxy_name](Input=upstream, **option_properties(proxy_name, opts),
                              **weight_properties(weights, opts))

    kinks = {}  # stage -> [mean, max] G1 kink angle after it (the smoothing must lower them)
    held = {}   # stage -> faces whose fit the validity held (SurfaceFit; TBSFit: still held)

    def record_stage(stage, solids):
        kinks[stage] = [_field(solids, "G1KinkMean"), _field(solids, "G1KinkMax")]
        faces = solids.GetFieldData().GetArray("HeldFaces")
        held[stage] = [int(faces.GetTuple1(i)) for i in range(faces.GetNumberOfTuples())] if faces else []

    def fit_key(proxy):
        return lambda _: pillow_progress.fit_key(_solids_of(proxy), _field)

    def run_stage(stage, proxy):
        timed(stage, lambda: _update(proxy, messages, "%s stage failed" % stage), fit_key(proxy))
        record_stage(stage, _solids_of(proxy))
        return proxy

    report = {
        "model": model,
        "method": opts.method,
        "input_vertices": int(mesh.GetDataInformation().GetNumberOfPoints()),
        "input_tets": int(mesh.GetDataInformation().GetNumberOfCells()),
        "degree": opts.degree,
        "validity": opts.validity,
        "weight_search": opts.weight_search,
        "parameter_correction": opts.parameter_correction,
        "surface_hold": opts.surface_hold,
        "correction_reach": opts.correction_reach,
        "knot_uniform_share": opts.knot_uniform_share,
    }
    if opts.layout == "polycube":
        # The whole chain on the polycube of the given labelling or of one found, one filter (Core's recipe).
        last, port = ns["PolycubeFit"](Input=mesh, **({"Labels": patches} if patches else {}), Until=STAGES.index(opts.until) - 1,
                                       **option_properties("PolycubeFit", opts)), 0
        timed("polycube", lambda: _update(last, messages, "polycube fit failed"), fit_key(last))
        solids = _solids_of(last)
        report["layout"] = _field_json(solids, "Layout", None)
        record_stage(opts.until, solids)
    else:
        # The partition and the curves stage in one filter: its recipe (Core's runPartition) tries
        # the corners relocated first, then as labelled, and a segmentation chosen by its harmonic map
        # before the first one, where the partition or the curves stage (its initial solids) fails.
        fits_pillow = opts.method != "single" and opts.until != "partition"
        partition = ns["PillowStart"](Input=mesh, FitCurves=int(fits_pillow), **({"Patches": patches} if patches else {}),
                                      **option_properties("PillowStart", opts), **weight_properties(("lambda_c",), opts))
        wall = time.time()
        try:
            _update(partition, messages, None)
        finally:
            for note in messages.take_warnings("vtkPillowStart"):  # a chosen segmentation that failed
                print("pillow: " + note, file=sys.stderr)
        # The partition's stages (summed over its attempts) and the rest, the curves stage's.
        blocks = partition.GetClientSideObject().GetOutputDataObject(0)
        stage_seconds["partition"] = round(sum(_field(blocks, "Seconds_" + s, 0) for s in PARTITION_STAGES), 3)
        opts.progress.stage("partition", stage_seconds["partition"], "%d blocks, %d tets" % (
            blocks.GetNumberOfBlocks(), partition.GetDataInformation(0).GetNumberOfCells()))
        if fits_pillow:
            stage_seconds["curves"] = round(time.time() - wall - stage_seconds["partition"], 3)
            curves = partition.GetClientSideObject().GetOutputDataObject(3).GetBlock(0)
            opts.progress.stage("curves", stage_seconds["curves"], pillow_progress.fit_key(curves, _field))
            record_stage("curves", curves)
        pv.SaveData(os.path.join(work, "partition.vtm"), proxy=partition)

        report.update({
            "corners_relocated": bool(_field(blocks, "CornersRelocated", 0)),
            "stretch_rounds": opts.stretch_rounds,
            "boundary_map": _boundary_map(partition, opts.stretch_rounds),
            "distortion": _distortion(partition, opts),
            "segmentation": _segmentation(partition, "given" if patches else
                                          ("least-crushed" if _field(blocks, "SegmentationChosen", 0) else "first")),
        })
        if opts.method == "pillow":
            report["layout"] = {"kind": "pillow", "blocks": 7, "interfaces": 18, "cells": [[0, 0, 0]],
                                "why": "--layout pillow: the seven-block pillowed cube"}
        if opts.until == "partition":
            report.update(status="ok", stage_seconds=stage_seconds,
                          total_seconds=round(time.time() - t0, 3), peak_rss_mb=round(peak_rss_mb(), 1))
            _write_json(os.path.join(work, "report.json"), report)
            return report

        last, port = partition, 3  # the solids: PillowStart's curves, or the last stage's
        if opts.method == "single":
            last, port = ns["SingleSolidFit"](Input=pv.OutputPort(partition, 1),
                                              **option_properties("SingleSolidFit", opts)), 0
            timed("single", lambda: _update(last, messages, "single-solid fit failed"), fit_key(last))
        elif opts.until != "curves":
            for stage, proxy_name, weights in chain:
                last = run_stage(stage, stage_proxy(stage, proxy_name, weights, pv.OutputPort(last, port)))
                port = 0
                if stage == opts.until:
                    break
    sj = ns["ScaledJacobian"](Input=pv.OutputPort(last, port))
    timed("quality", lambda: _update(sj, messages, "quality analysis failed"),
          lambda i: pillow_progress.quality_key(_table_row(sm.Fetch(sj, idx=1))))

    # The input's volume (tets, or the surface TetGen meshed), for the solids' volume error.
    integral = pv.IntegrateVariables(Input=mesh)
    volume_array = sm.Fetch(integral).GetCellData().GetArray("Volume")
    input_volume = volume_array.GetValue(0) if volume_array else None
    pv.Delete(integral)

    fit_data = sm.Fetch(last, idx=port)
    solids_block = fit_data.GetBlock(0) if fit_data.IsA("vtkMultiBlockDataSet") else fit_data
    if fit_data.IsA("vtkMultiBlockDataSet") and fit_data.GetNumberOfBlocks() > 1:
        _write_partition(fit_data.GetBlock(1), os.path.join(work, "partition.vtm"))
    stats = sm.Fetch(sj, idx=1)
    quality = _table_row(stats)
    report.update({
        "grid": _field(solids_block, "Grid", opts.grid),
        "weights": _field_json(solids_block, "Weights", opts.weights),
        "fitting_error_rms_rel": _field(solids_block, "FittingErrorRMS"),
        "fitting_error_max_rel": _field(solids_block, "FittingErrorMax"),
        "quality": {
            "min_scaled_jacobian": quality.get("MinScaledJacobian"),
            "min_scaled_jacobian_lower": quality.get("MinScaledJacobianLower"),
            "min_scaled_jacobian_at": _minimum_at(quality),
            "avg_scaled_jacobian": quality.get("AvgScaledJacobian"),
            "low_sj_volume_ratio": quality.get("LowSJVolumeRatio"),
            "certified_positive": bool(quality.get("CertifiedPositive")),
            "uncertified_elements": int(quality.get("UncertifiedElements", 0)),
            "volume": quality.get("Volume"),
            "elements": int(quality.get("Elements", 0)),
        },
        "scaled_jacobian_histogram": {"from": -1.0, "bin_width": 0.05,
                                      "volume_share": quality.get("ScaledJacobianHistogram")},
        "input_volume": input_volume,
        "volume_rel_error": (abs(quality.get("Volume") - input_volume) / input_volume
                             if input_volume and quality.get("Volume") is not None else None),
        "boundary_distance_rel": _boundary_distance(solids_block),
        "boundary_distance_at": _boundary_distance_at(solids_block),
        "boundary_distance_seconds": _field(solids_block, "BoundaryDistanceSeconds"),
        "g1_kink_mean_deg": _field(solids_block, "G1KinkMean"),
        "g1_kink_max_deg": _field(solids_block, "G1KinkMax"),
        "g1_kink_by_stage": kinks,
        "surface_refit": {"mode": opts.surface_refit, "held_faces": held.get("surfaces", []),
                          "held_after_refit": held.get("solids")},
        "solver_seconds": _field_json(solids_block, "StageSeconds", {}),
    })
    if report["grid"] is not None:
        report["grid"] = [int(g) for g in report["grid"]]

    timed("write", lambda: _write_vtu(sm.Fetch(sj, idx=0), os.path.join(work, "solids.vtu")),
          lambda _: "solids.vtu, partition.vtm")
    try:
        import pillow_render
        timed("render", lambda: pillow_render.render_jacobian(sj, os.path.join(work, "jacobian.png"), title=model),
              lambda _: "jacobian.png")
    except Exception as e:  # a picture must not hide the numbers; say it
        print("pillow: warning: jacobian.png not rendered (%s)" % e, file=sys.stderr)
    certified = report["quality"]["certified_positive"]
    report["status"] = "ok" if certified else "invalid"
    stage_seconds["total_wall"] = round(time.time() - t0, 3)
    report["stage_seconds"] = stage_seconds
    report["total_seconds"] = round(time.time() - t0, 3)
    report["peak_rss_mb"] = round(peak_rss_mb(), 1)
    report["targets"] = targets_met(report)
    report["provenance"] = provenance(opts)
    _draw_charts(report, work)
    if certified:
        writer = ns["GismoWriter"](Input=pv.OutputPort(last, port), FileName=os.path.join(work, "solids.xml"))
        writer.UpdatePipeline()
        err = messages.take_error()
        if err or not os.path.isfile(os.path.join(work, "solids.xml")):
            raise PillowError("writing solids.xml failed: %s" % (err or "no file written"))
    _write_json(os.path.join(work, "report.json"), report)
    if not certified:
        remove_results(work, keep=("report.json",))
        fail("result NOT certified valid: %d Bézier elements without a proof of det J > 0, "
             "min scaled Jacobian %.4g; no solids written (see report.json)"
             % (report["quality"]["uncertified_elements"], report["quality"]["min_scaled_jacobian"] or 0))
    return report


# The targets every report is held to, the same for every model: fit, volume error and two-sided
# boundary distance as shares of the bounding-box diagonal (the volume of the input's), the
# least scaled Jacobian, and the certificate.
TARGETS = (("fit", "fitting_error_rms_rel", "<=", 0.01), ("volume", "volume_rel_error", "<=", 0.01),
           ("boundary", ("boundary_distance_rel", "max"), "<=", 0.02),
           ("min_scaled_jacobian", ("quality", "min_scaled_jacobian"), ">=", 0.1))


def targets_met(report):
    """Per target its value, bound and whether it is met; `certified`, and `all` of them."""
    out = {}
    for name, key, sense, bound in TARGETS:
        value = report
        for k in (key if isinstance(key, tuple) else (key,)):
            value = value.get(k) if isinstance(value, dict) else None
        met = value is not None and (value <= bound if sense == "<=" else value >= bound)
        out[name] = {"value": value, "target": "%s %g" % (sense, bound), "met": met}
    out["certified"] = bool(report.get("quality", {}).get("certified_positive"))
    out["all"] = all(t["met"] for t in out.values() if isinstance(t, dict)) and out["certified"]
    return out


def missed_targets(targets):
    """The one warning line of a report that misses targets, or None."""
    missed = ["%s %.4g (target %s)" % (name, t["value"] if t["value"] is not None else float("nan"), t["target"])
              for name, t in targets.items() if isinstance(t, dict) and not t["met"]]
    if not targets.get("certified"):
        missed.append("not certified")
    return "misses the targets: " + ", ".join(missed) if missed else None


def provenance(opts):
    """Where the result came from: the source's commit, the input file and its SHA-256, the
    command line, the time (UTC)."""
    import datetime
    import hashlib
    import subprocess
    src = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    try:
        commit = subprocess.run(["git", "-C", src, "rev-parse", "HEAD"], capture_output=True, text=True,
                                timeout=10).stdout.strip() or None
    except (OSError, subprocess.SubprocessError):
        commit = None
    digest = hashlib.sha256()
    with open(opts.mesh, "rb") as f:
        for chunk in iter(lambda: f.read(1 << 20), b""):
            digest.update(chunk)
    return {"commit": commit, "input": os.path.abspath(opts.mesh), "input_sha256": digest.hexdigest(),
            "command_line": " ".join(getattr(opts, "argv", [])),
            "time": datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%dT%H:%M:%SZ")}


def _draw_charts(report, work):
    """The histogram of the scaled Jacobian by volume and the stages' times, as PNGs
    (pillow_charts); like jacobian.png, a chart that fails is a warning, not a failed run."""
    import pillow_charts
    for name, chart in (("jacobian_histogram.png", pillow_charts.volume_histogram),
                        ("stage_seconds.png", pillow_charts.stage_times)):
        try:
            chart(report, os.path.join(work, name))
        except Exception as e:  # noqa: BLE001
            print("pillow: warning: %s not drawn (%s)" % (name, e), file=sys.stderr)


def _table_row(table):
    """The first row of a table by column name: a number, or a list for a column of tuples."""
    row = {}
    for c in range(table.GetNumberOfColumns()):
        col = table.GetColumn(c)
        if not col.GetNumberOfTuples():
            row[col.GetName()] = None
        elif col.GetNumberOfComponents() > 1:
            row[col.GetName()] = [col.GetComponent(0, k) for k in range(col.GetNumberOfComponents())]
        else:
            row[col.GetName()] = col.GetVariantValue(0).ToDouble()
    return row


def _minimum_at(quality):
    """Where the least scaled Jacobian is (the ScaledJacobian filter's table): patch, element
    (index per direction) and the patch's parameters uvw."""
    if quality.get("MinScaledJacobianPatch") is None:
        return None
    return {"patch": int(quality["MinScaledJacobianPatch"]),
            "element": [int(e) for e in quality["MinScaledJacobianElement"]],
            "uvw": quality["MinScaledJacobianAt"]}


def _boundary_distance(solids):
    """The two sides of the distance between the solids' outer boundary and the input's boundary
    triangles, over the input's bbox diagonal (the fit filters' field data). The mesh side is
    ‖H(u_i) − V_i‖ at the boundary vertices, an upper bound of their distance to the solids'
    boundary; `max` is the two-sided (Hausdorff) estimate."""
    sides = {"mesh_to_solid_max": _field(solids, "BoundaryDistanceMeshToSolid"),
             "solid_to_mesh_max": _field(solids, "BoundaryDistanceSolidToMesh"),
             "solid_to_mesh_rms": _field(solids, "BoundaryDistanceSolidToMeshRMS")}
    if None in sides.values():
        return None
    sides["max"] = max(sides["mesh_to_solid_max"], sides["solid_to_mesh_max"])
    return sides


def _boundary_distance_at(solids):
    """Where each side's max is reached, in the input's coordinates: the input boundary vertex
    farthest from the solids' boundary and the sample of the solids' boundary farthest from the
    input's boundary triangles (BoundaryDistance.h)."""
    at = {"mesh_to_solid": _field(solids, "BoundaryDistanceMeshToSolidAt"),
          "solid_to_mesh": _field(solids, "BoundaryDistanceSolidToMeshAt")}
    if None in at.values():
        return None
    # NaN (a side without points) is not JSON: null instead.
    return {k: None if any(c != c for c in v) else v for k, v in at.items()}


def _boundary_map(partition, stretch_rounds):
    """Which map of the patches onto the cube faces the partition kept (PillowPartition's
    StretchRounds, falling back to the mean-value map where the stretched one fails)."""
    blocks = partition.GetClientSideObject().GetOutputDataObject(0)
    fallback = _field(blocks, "MeanValueFallback", 0)
    return "stretch-minimized" if stretch_rounds > 0 and not fallback else "mean-value"


def _distortion(partition, opts):
    """Whether the partition lowered the map's distortion (PillowPartition's
    DistortionIterations, where the harmonic map of the boundary map kept crushes at least
    DistortionAbove of the volume: crushed_share), and the least parameter volume of a tet over
    its physical share before and after."""
    blocks = partition.GetClientSideObject().GetOutputDataObject(0)
    return {"iterations": opts.distortion_iterations, "above": opts.distortion_above,
            "crushed_share": _field(blocks, "CrushedShareKept"),
            "lowered": bool(_field(blocks, "DistortionLowered", 0)),
            "min_volume_ratio_untangled": _field(blocks, "MinVolumeRatioUntangled"),
            "min_volume_ratio": _field(blocks, "MinVolumeRatio")}


def _segmentation(partition, choice):
    """How the boundary was segmented: the construction kept, and what the harmonic map crushes
    (PillowPartition's ChooseSegmentation)."""
    blocks = partition.GetClientSideObject().GetOutputDataObject(0)
    return {"method": _field(blocks, "SegmentationMethod"), "choice": choice,
            "candidate": int(_field(blocks, "SegmentationCandidate", 0)),
            "candidates_measured": int(_field(blocks, "SegmentationCandidates", 1)),
            "crushed_share_first": _field(blocks, "CrushedShareFirst"),
            "crushed_share": _field(blocks, "CrushedShare")}


def _field_json(data, name, default):
    value = _field(data, name)
    if isinstance(value, str):
        try:
            return json.loads(value)
        except ValueError:
            return default
    return default if value is None else value


def _write_partition(blocks, path):
    """The last fitting stage's partition in place of the one saved before the fit: the same
    sub-volumes with point data BoundaryDistance (each outer vertex's distance to the solids'
    boundary; NaN inside) and FitError (every vertex's |H(u_i) - V_i|), so partition.vtm
    coloured by them shows where the fit misses."""
    from vtkmodules.vtkIOXML import vtkXMLMultiBlockDataWriter
    pieces = os.path.splitext(path)[0]
    if os.path.isdir(pieces):
        shutil.rmtree(pieces)
    w = vtkXMLMultiBlockDataWriter()
    w.SetFileName(path)
    w.SetInputData(blocks)
    w.SetDataModeToBinary()
    w.SetHeaderTypeToUInt64()  # as pv.SaveData writes the partition before the fit
    w.SetCompressorTypeToNone()
    if not w.Write():
        raise PillowError("cannot write '%s'" % path)


def _write_vtu(grid, path):
    from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridWriter
    w = vtkXMLUnstructuredGridWriter()
    w.SetFileName(path + ".tmp")
    w.SetInputData(grid)
    w.SetDataModeToBinary()
    if not w.Write():
        raise PillowError("cannot write '%s'" % path)
    os.replace(path + ".tmp", path)


def _write_json(path, obj):
    with open(path + ".tmp", "w", encoding="utf-8") as f:
        json.dump(obj, f, indent=2, sort_keys=False)
        f.write("\n")
    os.replace(path + ".tmp", path)
