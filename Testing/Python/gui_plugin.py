"""Run inside the ParaView GUI (paraview --script=... --exit under Xvfb): the plugin loads in
the GUI application, its reader and ScaledJacobian run on the bundled sample, and the
Trivariate Splines filters are registered. Prints GUI-OK <elements> on success."""
import os
import sys

from paraview.simple import *  # noqa: F401,F403
from paraview import servermanager

LoadPlugin(os.environ["PILLOW_PLUGIN"], remote=False, ns=globals())
for name in ("PillowPartition", "CurveFit", "SurfaceFit", "TBSFit", "SmoothFair",
             "ScaledJacobian", "TetGenMesh", "SingleSolidFit"):
    if servermanager.ProxyManager().GetPrototypeProxy("filters", name) is None:
        print("GUI-MISSING", name)
        sys.stdout.flush()
        raise SystemExit(1)
reader = GSmoXMLReader(FileName=os.path.join(os.environ["PILLOW_SOURCE_DIR"], "Data", "sample_solids.xml"))
sj = ScaledJacobian(Input=reader)
sj.UpdatePipeline()
print("GUI-OK", sj.GetDataInformation().GetNumberOfCells())
sys.stdout.flush()
