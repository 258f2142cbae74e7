"""Regression image: the cut-away of the "ball" sample (Tools/pillow_samples.py) coloured by
scaled Jacobian (Tools/pillow_render.py), against Testing/Baselines/jacobian.png.

pvbatch under Tools/with-xvfb. Exit 0 when at most MAX_BAD_PIXELS of the pixels differ by more than
PIXEL_TOLERANCE in some channel; otherwise the new image and a difference image are written to
PILLOW_TEST_OUT and the exit code is 1. `--update` rewrites the baseline.
"""
import os
import sys

import numpy as np

SOURCE = os.environ["PILLOW_SOURCE_DIR"]
sys.path.insert(0, os.path.join(SOURCE, "Tools"))
import pillow_render  # noqa: E402
import pillow_samples  # noqa: E402

from paraview.simple import LoadPlugin, ProgrammableSource  # noqa: E402

BASELINE = os.path.join(SOURCE, "Testing", "Baselines", "jacobian.png")
PIXEL_TOLERANCE = 40   # of 255, per channel: anti-aliasing and rasterization noise
MAX_BAD_PIXELS = 0.005  # share of the image


def read_png(path):
    from vtkmodules.vtkIOImage import vtkPNGReader
    from vtkmodules.util.numpy_support import vtk_to_numpy
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutput()
    w, h, _ = image.GetDimensions()
    pixels = vtk_to_numpy(image.GetPointData().GetScalars())
    return pixels.reshape(h, w, -1)[:, :, :3].astype(np.int16)


def write_png(path, rgb):
    from vtkmodules.vtkIOImage import vtkPNGWriter
    from vtkmodules.vtkCommonDataModel import vtkImageData
    from vtkmodules.util.numpy_support import numpy_to_vtk
    h, w, _ = rgb.shape
    image = vtkImageData()
    image.SetDimensions(w, h, 1)
    image.GetPointData().SetScalars(numpy_to_vtk(rgb.reshape(-1, 3).astype(np.uint8), deep=1))
    writer = vtkPNGWriter()
    writer.SetFileName(path)
    writer.SetInputData(image)
    writer.Write()


def main(argv):
    LoadPlugin(os.environ["PILLOW_PLUGIN"], remote=False, ns=globals())
    out_dir = os.environ.get("PILLOW_TEST_OUT", ".")
    os.makedirs(out_dir, exist_ok=True)
    image_path = BASELINE if "--update" in argv else os.path.join(out_dir, "jacobian.png")
    ball = ProgrammableSource(OutputDataSetType="vtkMultiblockDataSet",
                              Script=pillow_samples.source_script("ball"))
    sj = ScaledJacobian(Input=ball)  # noqa: F821 (defined by LoadPlugin)
    sj.UpdatePipeline()
    pillow_render.render_jacobian(sj, image_path)
    if "--update" in argv:
        print("baseline written: %s" % BASELINE)
        return 0

    new, old = read_png(image_path), read_png(BASELINE)
    if new.shape != old.shape:
        print("image size %s differs from the baseline's %s; new image: %s"
              % (new.shape[1::-1], old.shape[1::-1], image_path), file=sys.stderr)
        return 1
    diff = np.abs(new - old).max(axis=2)
    bad = float((diff > PIXEL_TOLERANCE).mean())
    print("pixels differing by more than %d: %.4f%% (allowed %.2f%%)"
          % (PIXEL_TOLERANCE, 100 * bad, 100 * MAX_BAD_PIXELS))
    if bad > MAX_BAD_PIXELS:
        diff_path = os.path.join(out_dir, "jacobian-diff.png")
        write_png(diff_path, np.repeat(np.minimum(255, 4 * diff)[:, :, None], 3, axis=2))
        print("render differs from %s; new image %s, difference %s"
              % (BASELINE, image_path, diff_path), file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
