"""Makes the README's picture of the lens profiles: the sample phantom's showcase pore (the main
job's scene, scripts/fisheye_scene.py) with the lens off, and under each profile at its defaults
(Radius, Inner Radius from the input; Magnification 2), side by side, each panel the central
WIDTH x HEIGHT pixels of a rendering with the profile's name written on it. Below each, the
same view coloured by FisheyeMagnification (SourceCoordinates on; log colour scale 1/4 .. 4:
white 1 = unchanged, red = magnified, blue = compressed).

    pvpython scripts/profile_figure.py --plugin PLUGIN.so --data PHANTOM.mhd --png OUT.png
        [--panel W H]

Needs a display (or xvfb-run).
"""

import argparse
import os
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import fisheye_scene  # noqa: E402
from paraview import simple  # noqa: E402
from vtkmodules.vtkFiltersCore import vtkImageAppend  # noqa: E402
from vtkmodules.vtkImagingCore import vtkExtractVOI  # noqa: E402
from vtkmodules.vtkIOImage import vtkPNGReader, vtkPNGWriter  # noqa: E402

PANELS = [("Lens off", None), ("Thesis TPS", "Thesis TPS"), ("Linear", "Linear"),
          ("Gaussian", "Gaussian"), ("Sarkar-Brown", "Sarkar-Brown")]


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--plugin", required=True)
    parser.add_argument("--data", required=True)
    parser.add_argument("--png", required=True)
    parser.add_argument("--panel", type=int, nargs=2, default=(540, 540))
    args = parser.parse_args(argv)
    width, height = args.panel
    size = (1000, 1000)
    scene = fisheye_scene.build_scene(args.data, args.plugin, lens_enabled=True,
                                      view_size=size, annotate=False, lens_marks=False)
    view, lens = scene["view"], scene["lens"]
    # The lens outline (Radius) on every panel, dimmed with the lens off; the thin ring (Inner
    # Radius) where the profile uses it: the thesis' input ring, the flat top of Linear and
    # Gaussian (Sarkar-Brown has none).
    spacing, _ = fisheye_scene.read_geometry(args.data)
    towards_camera = -0.5 * spacing[1]
    marks = []
    for radius, line_width in ((scene["radius"], 2.5), (scene["inner_radius"], 1.2)):
        shown = simple.Show(fisheye_scene._circle(scene["center"], radius, 1, towards_camera), view)
        shown.ColorArrayName = ["POINTS", ""]
        shown.AmbientColor = list(fisheye_scene.LENS_COLOR)
        shown.DiffuseColor = list(fisheye_scene.LENS_COLOR)
        shown.LineWidth = line_width
        marks.append(shown)
    label = simple.Text(registrationName="ProfileName")
    shown = simple.Show(label, view)
    # Inside the panel's crop (the central part of the view), near its upper left corner.
    shown.WindowLocation = "Any Location"
    shown.Position = [0.5 - 0.48 * width / size[0], 0.5 + 0.40 * height / size[1]]
    shown.FontSize = 24
    shown.Color = [1.0, 1.0, 1.0]
    display = simple.GetDisplayProperties(lens, view)
    array_name = display.ColorArrayName[1]
    rows = vtkImageAppend()
    rows.SetAppendAxis(1)
    rows.PreserveExtentsOff()
    keep = []
    with tempfile.TemporaryDirectory() as tmp:
        # vtkImageAppend along y puts its first input at the bottom: the magnification row first.
        for coloring in ("magnification", "image"):
            if coloring == "magnification":
                lens.SourceCoordinates = 1
                simple.ColorBy(display, ("POINTS", "FisheyeMagnification"))
                lut = simple.GetColorTransferFunction("FisheyeMagnification")
                lut.ApplyPreset("Cool to Warm", True)
                lut.AutomaticRescaleRangeMode = "Never"
                lut.UseLogScale = 1
                lut.RescaleTransferFunction(0.25, 4.0)
                display.SetScalarBarVisibility(view, False)
            else:
                lens.SourceCoordinates = 0
                simple.ColorBy(display, ("POINTS", array_name))
                grey = simple.GetColorTransferFunction(array_name)
                grey.RescaleTransferFunction(*fisheye_scene.COLOR_RANGE)
                simple.GetOpacityTransferFunction(array_name).RescaleTransferFunction(
                    *fisheye_scene.COLOR_RANGE)
            append = vtkImageAppend()
            append.SetAppendAxis(0)
            append.PreserveExtentsOff()
            for name, profile in PANELS:
                lens.LensEnabled = 0 if profile is None else 1
                if profile is not None:
                    lens.Profile = profile
                label.Text = name if coloring == "image" else name + ": magnification"
                marks[0].Opacity = 0.35 if profile is None else 1.0
                marks[1].Visibility = 0 if profile in (None, "Sarkar-Brown") else 1
                png = os.path.join(tmp, "%s-%s.png" % (coloring, name.replace(" ", "_")))
                simple.SaveScreenshot(png, view, ImageResolution=list(size))
                reader = vtkPNGReader()
                reader.SetFileName(png)
                reader.Update()
                crop = vtkExtractVOI()
                crop.SetInputConnection(reader.GetOutputPort())
                # The view's centre (the lens).
                x0, y0 = (size[0] - width) // 2, (size[1] - height) // 2
                crop.SetVOI(x0, x0 + width - 1, y0, y0 + height - 1, 0, 0)
                crop.Update()
                keep.append((reader, crop))
                append.AddInputConnection(crop.GetOutputPort())
            append.Update()
            keep.append(append)
            rows.AddInputConnection(append.GetOutputPort())
        rows.Update()
    append = rows
    writer = vtkPNGWriter()
    writer.SetInputConnection(append.GetOutputPort())
    writer.SetFileName(args.png)
    writer.Write()
    print(os.path.abspath(args.png))
    return 0


if __name__ == "__main__":
    status = main()
    simple.Disconnect()
    sys.exit(status)
