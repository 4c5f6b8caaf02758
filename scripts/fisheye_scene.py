"""The FisheyeLens sample scene, shared by the ParaView GUI and the headless (pvpython) path.

The scene: the CT-like phantom read from a MetaImage file, one XZ slice of it through
FisheyeSliceFilter with the lens centred on the phantom's "showcase" pore (the first data row of
the phantom's .pores.csv), shown as a Slice representation in a render view with a 2D camera
looking along +y, a grey colormap with a fixed range and the lens outline: an orange circle of
radius Radius and a thinner one of radius InnerRadius around Center, in the slice plane.

GUI (run-fisheye.sh does this):
    FISHEYE_PLUGIN=... FISHEYE_DATA=data/pores-phantom.mhd PYTHONPATH=scripts \
        paraview --script=scripts/fisheye_gui.py
Headless:
    pvpython scripts/fisheye_scene.py --plugin PLUGIN.so --data PHANTOM.mhd --png OUT.png
        [--no-lens] [--size W H]
"""

import argparse
import csv
import os
import sys

from paraview import simple

# Grey levels of the phantom: pores 4000, matrix 18000, fibres 27000 (Testing/Phantom).
COLOR_RANGE = (2000.0, 30000.0)
LENS_COLOR = (1.0, 0.55, 0.0)  # orange, as open_iA draws the lens outline
# Half-width of the region around the lens shown by the camera, in lens radii. The whole slice
# of the sample data is 800 voxels wide and the lens 160; at this zoom the lens fills about half
# the view's height and the slice around it stays visible as context.
VIEW_HALF_HEIGHT_IN_RADII = 2.2


def load_plugin(plugin_path):
    """Loads FisheyeLens.so into this (builtin) session once; returns the filter's constructor."""
    if not hasattr(simple, "FisheyeSliceFilter"):
        simple.LoadPlugin(plugin_path, remote=False, ns=vars(simple))
    return simple.FisheyeSliceFilter


def read_pores(mhd_path):
    """Pores of a phantom (voxel units) from the .pores.csv next to its .mhd; [0] is the showcase."""
    stem, _ = os.path.splitext(mhd_path)
    with open(stem + ".pores.csv", newline="") as handle:
        rows = list(csv.DictReader(handle))
    if not rows:
        raise RuntimeError("no pores in %s.pores.csv" % stem)
    return [{key: float(value) for key, value in row.items()} for row in rows]


def read_geometry(mhd_path):
    """(spacing, origin) of a MetaImage file, from its header (ElementSpacing, Offset)."""
    header = {}
    with open(mhd_path) as handle:
        for line in handle:
            if "=" in line:
                key, value = line.split("=", 1)
                header[key.strip()] = value.split()
    spacing = [float(v) for v in header.get("ElementSpacing", ["1", "1", "1"])]
    origin = [float(v) for v in header.get("Offset", header.get("Origin", ["0", "0", "0"]))]
    return spacing, origin


def _circle(center, radius, normal_axis, offset):
    """An Ellipse source (a circle) of the given radius around center, in the slice plane."""
    normal = [0.0, 0.0, 0.0]
    normal[normal_axis] = 1.0
    major = [0.0, 0.0, 0.0]
    major[(normal_axis + 1) % 3] = radius
    c = list(center)
    c[normal_axis] += offset  # a little towards the camera, so the slice never hides it
    return simple.Ellipse(Center=c, Normal=normal, MajorRadiusVector=major, Ratio=1.0,
                          Resolution=180, Close=1)


def _show_lens_marks(view, center, radius, inner, spacing, lens_enabled):
    """Lens outline: thick at Radius, thin at InnerRadius (the input disc shown inside Radius)."""
    towards_camera = -0.5 * spacing[1]
    outer = _circle(center, radius, 1, towards_camera)
    inner_circle = _circle(center, inner, 1, towards_camera)
    for source, width, opacity in ((outer, 3.0, 1.0), (inner_circle, 1.5, 0.8)):
        shown = simple.Show(source, view)
        shown.ColorArrayName = ["POINTS", ""]
        shown.AmbientColor = list(LENS_COLOR)
        shown.DiffuseColor = list(LENS_COLOR)
        shown.LineWidth = width
        shown.Opacity = opacity
        if not lens_enabled:
            shown.Opacity = 0.35 * opacity


def build_scene(data_path, plugin_path, view=None, lens_enabled=True, view_size=(1200, 1000),
                annotate=True, lens_marks=True):
    """Builds the sample scene in view (a new render view if None); returns a dict of proxies.

    lens_marks: draw the lens outline (two Ellipse sources) and a caption with the lens values,
    for pictures without the interactive lens widget (pvpython). The GUI shows the widget
    instead, which follows the lens; static marks would stay behind after the first drag."""
    FisheyeSliceFilter = load_plugin(plugin_path)
    pore = read_pores(data_path)[0]

    reader = simple.MetaFileSeriesReader(registrationName=os.path.basename(data_path),
                                         FileNames=[os.path.abspath(data_path)])
    reader.UpdatePipeline()
    info = reader.GetDataInformation()
    if info.GetNumberOfPoints() == 0:
        raise RuntimeError("%s: the reader produced no data" % data_path)
    array_name = info.GetPointDataInformation().GetArrayInformation(0).GetName()
    spacing, origin = read_geometry(data_path)

    # The showcase pore: y index of its slice, world centre = origin + index * spacing.
    slice_index = int(round(pore["cy"]))
    center = [origin[0] + pore["cx"] * spacing[0],
              origin[1] + slice_index * spacing[1],
              origin[2] + pore["cz"] * spacing[2]]

    lens = FisheyeSliceFilter(registrationName="FisheyeSliceFilter", Input=reader,
                              SliceOrientation="XZ")
    lens.SliceIndex = slice_index
    lens.Center = center
    lens.LensEnabled = 1 if lens_enabled else 0
    radius, inner = float(lens.Radius), float(lens.InnerRadius)  # the input-derived defaults

    if view is None:
        view = simple.CreateView("RenderView")
    simple.SetActiveView(view)
    if view_size:
        view.ViewSize = list(view_size)
    view.OrientationAxesVisibility = 0
    view.Background = [0.1, 0.1, 0.12]
    if hasattr(view, "UseColorPaletteForBackground"):
        view.UseColorPaletteForBackground = 0
    view.InteractionMode = "2D"
    view.CameraParallelProjection = 1

    display = simple.Show(lens, view)
    display.SetRepresentationType("Slice")
    simple.ColorBy(display, ("POINTS", array_name))
    lut = simple.GetColorTransferFunction(array_name)
    lut.ApplyPreset("Grayscale", True)
    lut.AutomaticRescaleRangeMode = "Never"
    lut.RescaleTransferFunction(*COLOR_RANGE)
    pwf = simple.GetOpacityTransferFunction(array_name)
    pwf.RescaleTransferFunction(*COLOR_RANGE)
    if annotate:
        bar = simple.GetScalarBar(lut, view)
        bar.Title = "CT value"
        bar.ComponentTitle = ""
        bar.WindowLocation = "Lower Right Corner"
        display.SetScalarBarVisibility(view, True)
    else:
        display.SetScalarBarVisibility(view, False)

    if lens_marks:
        _show_lens_marks(view, center, radius, inner, spacing, lens_enabled)
    if annotate and lens_marks:
        text = simple.Text(registrationName="Caption")
        state = "on" if lens_enabled else "off (LensEnabled 0), outline around"
        text.Text = ("FisheyeSliceFilter, XZ slice %d, lens %s the showcase pore\n"
                     "Radius %.1f, Inner Radius %.2f (world units; voxel %.1f)" %
                     (slice_index, state, radius, inner, spacing[0]))
        caption = simple.Show(text, view)
        caption.WindowLocation = "Upper Left Corner"
        caption.FontSize = 16
        caption.Color = [1.0, 1.0, 1.0]

    # 2D camera looking along +y at the slice: x to the right, z up. (paraview.simple resets
    # the camera on a view's first render, so render once before placing it.)
    simple.Render(view)
    camera = view.GetActiveCamera()
    camera.SetFocalPoint(center[0], center[1], center[2])
    camera.SetPosition(center[0], center[1] - 10000.0, center[2])
    camera.SetViewUp(0.0, 0.0, 1.0)
    view.CameraParallelScale = VIEW_HALF_HEIGHT_IN_RADII * radius
    view.CenterOfRotation = center
    simple.Render(view)
    return {"view": view, "reader": reader, "lens": lens, "center": center,
            "radius": radius, "inner_radius": inner, "slice_index": slice_index}


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--plugin", required=True, help="path of FisheyeLens.so")
    parser.add_argument("--data", required=True, help="phantom .mhd (with its .pores.csv)")
    parser.add_argument("--png", required=True, help="screenshot to write")
    parser.add_argument("--no-lens", action="store_true", help="LensEnabled = 0")
    parser.add_argument("--size", type=int, nargs=2, default=(1200, 1000))
    args = parser.parse_args(argv)
    scene = build_scene(args.data, args.plugin, lens_enabled=not args.no_lens,
                        view_size=tuple(args.size))
    simple.SaveScreenshot(args.png, scene["view"], ImageResolution=list(args.size))
    if not os.path.isfile(args.png) or os.path.getsize(args.png) == 0:
        print("fisheye_scene: no screenshot written to %s" % args.png, file=sys.stderr)
        return 1
    print(os.path.abspath(args.png))
    return 0


def exit_session(status):
    """Ends pvpython with status. Disconnect first: sys.exit() with a render window still alive
    dies in an X error (GLXBadContext) under Xvfb and turns a success into exit status 1."""
    simple.Disconnect()
    sys.exit(status)


if __name__ == "__main__":
    exit_session(main())
