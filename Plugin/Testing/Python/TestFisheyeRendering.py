"""pvpython rendering regression test: the small phantom's XZ slice through the lens on the
showcase pore, compared with a committed baseline PNG.

    pvpython --dr TestFisheyeRendering.py PLUGIN.so PHANTOM.mhd -V BASELINE.png -T TEMPDIR
        [--threshold T] [--lens-off]

Fixed view: 400 x 400 pixels, parallel projection looking along +y at the whole slice (x to the
right, z up), grey colormap 2000..30000, no orientation axes, no scalar bar, the lens outline
(radius Radius) in orange. The comparison is
ParaView's (vtkSMTesting -> vtkTesting::RegressionTest, threshold T, default 10). A missing
baseline fails the test and leaves the rendered image in TEMPDIR for copying.
--lens-off renders with LensEnabled 0 (to show that the test fails against the lens baseline).
Needs an X display (scripts/test.sh runs ctest under xvfb-run); baselines come from Mesa
llvmpipe under Xvfb.
"""

import os
import sys

from paraview import simple
from paraview import smtesting

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import fisheye_testing as ft  # noqa: E402

plugin_path, phantom_path = sys.argv[1:3]
smtesting.ProcessCommandLineArguments()
if not smtesting.BaselineImage or not smtesting.TempDir:
    raise SystemExit("usage: TestFisheyeRendering.py PLUGIN PHANTOM -V BASELINE -T TEMPDIR")
if not os.environ.get("DISPLAY"):
    raise SystemExit("TestFisheyeRendering needs an X display: run ctest under xvfb-run "
                     "(scripts/test.sh does)")
lens_off = "--lens-off" in sys.argv
os.makedirs(smtesting.TempDir, exist_ok=True)

FisheyeSliceFilter = ft.load_plugin(plugin_path)
phantom = ft.Phantom(phantom_path)
pore = phantom.showcase
j = int(round(pore["cy"]))
center = phantom.world([pore["cx"], j, pore["cz"]])

reader = ft.open_phantom(phantom)
lens = FisheyeSliceFilter(Input=reader, SliceOrientation="XZ")
lens.SliceIndex = j
lens.Center = center
lens.LensEnabled = 0 if lens_off else 1
lens.UpdatePipeline()

view = simple.CreateView("RenderView")
view.ViewSize = [400, 400]
view.OrientationAxesVisibility = 0
if hasattr(view, "UseColorPaletteForBackground"):
    view.UseColorPaletteForBackground = 0
view.Background = [0.0, 0.0, 0.0]
view.CameraParallelProjection = 1
view.InteractionMode = "2D"

display = simple.Show(lens, view)
display.SetRepresentationType("Slice")
simple.ColorBy(display, ("POINTS", "MetaImage"))
lut = simple.GetColorTransferFunction("MetaImage")
lut.ApplyPreset("Grayscale", True)
lut.AutomaticRescaleRangeMode = "Never"
lut.RescaleTransferFunction(2000.0, 30000.0)
display.SetScalarBarVisibility(view, False)

# The lens outline (so that a person looking at the baseline sees where the lens is): an orange
# circle of radius Radius around Center, half a voxel in front of the slice.
radius = float(lens.Radius)
outline = simple.Ellipse(Center=[center[0], center[1] - 0.5 * phantom.spacing[1], center[2]],
                         Normal=[0.0, 1.0, 0.0], MajorRadiusVector=[0.0, 0.0, radius], Ratio=1.0,
                         Resolution=120, Close=1)
outline_display = simple.Show(outline, view)
outline_display.ColorArrayName = ["POINTS", ""]
outline_display.AmbientColor = outline_display.DiffuseColor = [1.0, 0.55, 0.0]
outline_display.LineWidth = 2.0
simple.Render(view)  # the first render resets the camera; place it afterwards

b = phantom.bounds()
mid = [0.5 * (b[0] + b[1]), center[1], 0.5 * (b[4] + b[5])]
camera = view.GetActiveCamera()
camera.SetFocalPoint(*mid)
camera.SetPosition(mid[0], mid[1] - 10000.0, mid[2])
camera.SetViewUp(0.0, 0.0, 1.0)
view.CameraParallelScale = 0.5 * (b[5] - b[4]) * 1.02
simple.Render(view)

print("baseline %s, threshold %g, lens %s" % (smtesting.BaselineImage, smtesting.Threshold,
                                              "off" if lens_off else "on"))
ft.check(os.path.isfile(smtesting.BaselineImage),
         "baseline exists (if not, copy the image written to %s)" % smtesting.TempDir)
ft.check(smtesting.DoRegressionTesting(view.SMProxy),
         "rendered view matches %s" % os.path.basename(smtesting.BaselineImage))
ft.finish()
