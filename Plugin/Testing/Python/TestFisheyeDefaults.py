"""pvpython test: FisheyeSliceFilter's input-derived defaults, its output geometry, LensEnabled 0
and that the input is never modified.

    pvpython --dr TestFisheyeDefaults.py PLUGIN.so PHANTOM.mhd TEMPDIR

Expected values are computed here from the phantom's .mhd header (not from the filter):
SliceIndex = (first + last) // 2 along the normal, Center = centre of the input's bounds,
Radius = min(80 s, 0.4 L) with s the smaller in-plane spacing and L the smaller in-plane side
(n - 1) * spacing, InnerRadius = Radius * 70 / 80. Floating-point defaults must agree to 1e-12
(relative); everything else exactly. The same checks run on a copy of the header with
anisotropic spacing and a non-zero origin (same voxels).
"""

import os
import sys

import numpy as np
from paraview import simple

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import fisheye_testing as ft  # noqa: E402

plugin_path, phantom_path, temp_dir = sys.argv[1:4]
FisheyeSliceFilter = ft.load_plugin(plugin_path)
phantom = ft.Phantom(phantom_path)

AXES = {"XY": (0, 1, 2), "YZ": (1, 2, 0), "XZ": (0, 2, 1)}  # (u, v, normal)
REL = 1e-12


def expected_defaults(dims, spacing, origin, orientation):
    u, v, n = AXES[orientation]
    bounds = [(origin[a], origin[a] + (dims[a] - 1) * spacing[a]) for a in range(3)]
    s = min(abs(spacing[u]), abs(spacing[v]))
    side = min((dims[u] - 1) * abs(spacing[u]), (dims[v] - 1) * abs(spacing[v]))
    radius = min(80.0 * s, 0.4 * side)
    return {
        "SliceIndex": (0 + dims[n] - 1) // 2,
        "Center": [0.5 * (lo + hi) for lo, hi in bounds],
        "Radius": radius,
        "InnerRadius": radius * 70.0 / 80.0,
    }


def scalar(value):
    return value[0] if hasattr(value, "__getitem__") and not isinstance(value, str) else value


def check_orientation(reader, dims, spacing, origin, orientation, label):
    print("--- %s, SliceOrientation %s" % (label, orientation))
    u, v, n = AXES[orientation]
    if orientation == "XY":
        lens = FisheyeSliceFilter(Input=reader)  # XY is the default
    else:
        lens = FisheyeSliceFilter(Input=reader, SliceOrientation=orientation)
    exp = expected_defaults(dims, spacing, origin, orientation)

    ft.check(lens.SliceOrientation == orientation,
             "%s: SliceOrientation %r" % (label, lens.SliceOrientation))
    ft.check(scalar(lens.SliceIndex) == exp["SliceIndex"],
             "%s %s: SliceIndex %r == %r" % (label, orientation, scalar(lens.SliceIndex),
                                             exp["SliceIndex"]))
    center = list(lens.Center)
    ft.check(len(center) == 3 and all(abs(c - e) <= REL * max(1.0, abs(e))
                                      for c, e in zip(center, exp["Center"])),
             "%s %s: Center %r == %r" % (label, orientation, center, exp["Center"]))
    ft.check_close(float(scalar(lens.Radius)), exp["Radius"], REL,
                   "%s %s: Radius" % (label, orientation))
    ft.check_close(float(scalar(lens.InnerRadius)), exp["InnerRadius"], REL,
                   "%s %s: InnerRadius" % (label, orientation))
    ft.check(lens.Interpolation == "Linear", "%s: Interpolation %r" % (label, lens.Interpolation))
    ft.check(lens.OutputMode == "Slice", "%s: OutputMode %r" % (label, lens.OutputMode))
    ft.check(scalar(lens.LensEnabled) == 1, "%s: LensEnabled %r" % (label, lens.LensEnabled))
    ft.check(scalar(lens.NumberOfThreads) == 0,
             "%s: NumberOfThreads %r" % (label, lens.NumberOfThreads))

    # Output: one slice at SliceIndex, lying where it lies in the input.
    out = ft.fetched_image(lens)
    ext = list(out.GetExtent())
    exp_ext = [0, dims[0] - 1, 0, dims[1] - 1, 0, dims[2] - 1]
    exp_ext[2 * n] = exp_ext[2 * n + 1] = exp["SliceIndex"]
    ft.check(ext == exp_ext, "%s %s: output extent %r == %r" % (label, orientation, ext, exp_ext))
    ft.check(all(abs(a - b) <= 1e-12 * max(1.0, abs(b)) for a, b in zip(out.GetOrigin(), origin)),
             "%s %s: output origin %r == input %r" % (label, orientation, out.GetOrigin(), origin))
    ft.check(all(abs(a - b) <= 1e-12 * abs(b) for a, b in zip(out.GetSpacing(), spacing)),
             "%s %s: output spacing %r == input %r" % (label, orientation, out.GetSpacing(),
                                                        spacing))
    npts = dims[u] * dims[v]
    ft.check(out.GetNumberOfPoints() == npts,
             "%s %s: %d output points == %d" % (label, orientation, out.GetNumberOfPoints(), npts))
    arr = out.GetPointData().GetScalars()
    ft.check(arr is not None and arr.GetName() == "MetaImage" and arr.GetDataType() == 5,
             "%s %s: output scalars 'MetaImage', unsigned short, active" % (label, orientation))

    # Volume mode: the input's extent.
    lens.OutputMode = "Volume"
    vol = ft.fetched_image(lens)
    vext = list(vol.GetExtent())
    full = [0, dims[0] - 1, 0, dims[1] - 1, 0, dims[2] - 1]
    ft.check(vext == full, "%s %s: Volume output extent %r == %r" % (label, orientation, vext, full))
    simple.Delete(lens)


# 1. The phantom as written (isotropic spacing, origin 0).
reader = ft.open_phantom(phantom)
in_image = ft.server_image(reader)
ft.check(in_image.GetNumberOfPoints() == int(np.prod(phantom.dims)),
         "reader produced the whole phantom (%d points)" % in_image.GetNumberOfPoints())
input_before = ft.scalars(in_image).copy()
ft.check(np.array_equal(input_before, phantom.voxels.ravel()), "reader's voxels == the .raw file")

for orientation in ("XY", "YZ", "XZ"):
    check_orientation(reader, phantom.dims, phantom.spacing, phantom.origin, orientation,
                      "phantom")

# 2. LensEnabled 0 on the showcase pore's XZ slice: the output is the input slice.
pore = phantom.showcase
j = int(round(pore["cy"]))
center = phantom.world([pore["cx"], j, pore["cz"]])
lens = FisheyeSliceFilter(Input=reader, SliceOrientation="XZ")
lens.SliceIndex = j
lens.Center = center
lens.LensEnabled = 0
off = ft.xz_slice(ft.fetched_image(lens))
truth = phantom.voxels[:, j, :]
ft.check(off.dtype == truth.dtype and np.array_equal(off, truth),
         "LensEnabled 0: output == input XZ slice %d (%d pixels)" % (j, truth.size))
lens.LensEnabled = 1
on = ft.xz_slice(ft.fetched_image(lens))
changed = int(np.count_nonzero(on != truth))
ft.check(changed > 0.2 * truth.size,
         "LensEnabled 1: the lens changes the slice (%d of %d pixels differ)" % (changed, truth.size))
lens.Interpolation = "Cubic"
ft.fetched_image(lens)
simple.Delete(lens)

# 3. The input was not modified by any of the runs above (lens on, off, volume, cubic).
input_after = ft.scalars(ft.server_image(reader))
ft.check(np.array_equal(input_after, input_before), "input array unchanged after the filter ran")
ft.check(np.array_equal(input_after, phantom.voxels.ravel()), "input array still == the .raw file")
simple.Delete(reader)

# 4. Anisotropic spacing and a non-zero origin: a second header on the same voxels.
os.makedirs(temp_dir, exist_ok=True)
aniso_path = os.path.join(temp_dir, "TestFisheyeDefaults-aniso.mhd")
aniso_spacing = [10.5, 7.0, 12.0]
aniso_origin = [-100.0, 50.0, 3.0]
header = ft.read_mhd_header(phantom.path)
header["ElementSpacing"] = " ".join(repr(s) for s in aniso_spacing)
header["Offset"] = " ".join(repr(o) for o in aniso_origin)
header["ElementDataFile"] = os.path.join(os.path.dirname(phantom.path), header["ElementDataFile"])
with open(aniso_path, "w") as handle:
    for key in ("ObjectType", "NDims", "BinaryData", "BinaryDataByteOrderMSB", "CompressedData",
                "Offset", "ElementSpacing", "DimSize", "ElementType", "ElementDataFile"):
        handle.write("%s = %s\n" % (key, header[key]))
aniso_reader = simple.MetaFileSeriesReader(FileNames=[aniso_path])
aniso_image = ft.server_image(aniso_reader)
ft.check(np.allclose(aniso_image.GetSpacing(), aniso_spacing) and
         np.allclose(aniso_image.GetOrigin(), aniso_origin) and
         aniso_image.GetNumberOfPoints() == int(np.prod(phantom.dims)),
         "anisotropic copy read back (spacing %r, origin %r)" % (aniso_image.GetSpacing(),
                                                              aniso_image.GetOrigin()))
for orientation in ("XY", "YZ", "XZ"):
    check_orientation(aniso_reader, phantom.dims, aniso_spacing, aniso_origin, orientation,
                      "anisotropic")

ft.finish()
