"""pvpython test: the lens profiles and the measurement-true output, as a script user meets them.

    pvpython --dr TestFisheyeProfiles.py PLUGIN.so PHANTOM.mhd

On the phantom's XZ slice through the showcase pore, lens centred on the pore:
- Profile's names are exactly 'Thesis TPS' (default), 'Linear', 'Gaussian', 'Sarkar-Brown';
  Magnification defaults to 2, SourceCoordinates to 0;
- for each radial profile (Magnification 3): every output point at or beyond Radius equals the
  lens-off output exactly; FisheyeSourcePoint equals the source position an independent numpy
  formula of the profile gives (the issue's definitions), FisheyeMagnification is M^2 at the
  centre and exactly 1 outside; for Linear and Gaussian the pore (inside the flat top) covers
  M^2 times its unlensed pixel count (within 10 %);
- the thesis spline with SourceCoordinates gives the same image as without (the arrays add,
  they change nothing);
- ProbeResult (pvpython: set ProbePoint, UpdatePropertyInformation) reports the source of the
  point under the probe and the magnification there;
- with the lens off the arrays are still there, as the identity.
"""

import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import fisheye_testing as ft  # noqa: E402
from paraview import simple  # noqa: E402
from vtkmodules.util.numpy_support import vtk_to_numpy  # noqa: E402

plugin_path, phantom_path = sys.argv[1:3]
FisheyeSliceFilter = ft.load_plugin(plugin_path)
phantom = ft.Phantom(phantom_path)
reader = ft.open_phantom(phantom)

pore = phantom.showcase
index = [int(round(pore["cx"])), int(round(pore["cy"])), int(round(pore["cz"]))]
center = phantom.world(index)

lens = FisheyeSliceFilter(Input=reader, SliceOrientation="XZ")
ft.check(lens.Profile == "Thesis TPS", "Profile defaults to 'Thesis TPS' (got %r)" % lens.Profile)
names = list(lens.GetProperty("Profile").Available)
ft.check(names == ["Thesis TPS", "Linear", "Gaussian", "Sarkar-Brown"],
         "Profile names exactly as specified (got %r)" % names)
ft.check(lens.Magnification == 2.0, "Magnification defaults to 2 (got %r)" % lens.Magnification)
ft.check(lens.SourceCoordinates == 0, "SourceCoordinates defaults to 0")

lens.SliceIndex = index[1]
lens.Center = center
radius = lens.Radius
inner = lens.InnerRadius
magnification = 3.0


def output(**properties):
    for key, value in properties.items():
        setattr(lens, key, value)
    image = ft.fetched_image(lens)
    return image


def array(image, name):
    a = image.GetPointData().GetArray(name)
    return None if a is None else vtk_to_numpy(a)


def points(image):
    n = image.GetNumberOfPoints()
    return np.array([image.GetPoint(i) for i in range(n)])


def pore_pixels(values, image):
    """Pixels below the pore threshold 4-connected to the pixel nearest the lens centre."""
    dims = image.GetDimensions()  # XZ slice: (nx, 1, nz)
    grid = values.reshape(dims[2], dims[0])  # [z, x]
    origin, spacing = image.GetOrigin(), image.GetSpacing()
    ci = int(round((center[0] - origin[0]) / spacing[0]))
    cj = int(round((center[2] - origin[2]) / spacing[2]))
    seen = np.zeros(grid.shape, dtype=bool)
    stack = [(cj, ci)]
    count = 0
    while stack:
        j, i = stack.pop()
        if j < 0 or i < 0 or j >= grid.shape[0] or i >= grid.shape[1] or seen[j, i]:
            continue
        seen[j, i] = True
        if grid[j, i] >= ft.PORE_THRESHOLD:
            continue
        count += 1
        stack += [(j + 1, i), (j - 1, i), (j, i + 1), (j, i - 1)]
    return count


def source_radius(profile, r, R, Ri, M):
    """The issue's definitions, independently of the C++ code."""
    r = np.asarray(r, dtype=float)
    s = r.copy()
    inside = r < R
    x = r / R
    if profile == "Sarkar-Brown":
        d = M - 1.0
        s[inside] = R * x[inside] / (d + 1.0 - d * x[inside])
        return s
    top = inside & (r <= Ri)
    s[top] = r[top] / M
    ramp = inside & (r > Ri)
    if profile == "Linear":
        s[ramp] = Ri / M + (r[ramp] - Ri) * (R - Ri / M) / (R - Ri)
    else:  # Gaussian: gain raised cosine from M at Ri to 1 at R, s = r / gain
        t = (r[ramp] - Ri) / (R - Ri)
        gain = 0.5 * (1.0 + M) + 0.5 * (M - 1.0) * np.cos(np.pi * t)
        s[ramp] = r[ramp] / gain
    return s


off = output(LensEnabled=0, SourceCoordinates=0)
off_values = ft.scalars(off).copy()
xyz = points(off)
du, dv = xyz[:, 0] - center[0], xyz[:, 2] - center[2]
r = np.hypot(du, dv)
outside = r >= radius
base_pore = pore_pixels(off_values, off)
ft.check(base_pore > 10, "the showcase pore covers %d pixels unlensed" % base_pore)

for profile in ("Linear", "Gaussian", "Sarkar-Brown"):
    image = output(LensEnabled=1, Profile=profile, Magnification=magnification, SourceCoordinates=1)
    values = ft.scalars(image)
    ft.check(np.array_equal(values[outside], off_values[outside]),
             "%s: every point at or beyond Radius is the lens-off value" % profile)
    ft.check(np.count_nonzero(values[~outside] != off_values[~outside]) > 0,
             "%s: the lens changes the slice inside Radius" % profile)
    source = array(image, "FisheyeSourcePoint")
    mag = array(image, "FisheyeMagnification")
    if not ft.check(source is not None and mag is not None, "%s: arrays present" % profile):
        continue
    s = source_radius(profile, r, radius, inner, magnification)
    scale = np.where(r > 0, s / np.where(r > 0, r, 1.0), 1.0 / magnification)
    expected = np.stack([center[0] + du * scale, xyz[:, 1], center[2] + dv * scale], axis=1)
    error = np.max(np.abs(source - expected))
    ft.check(error < 1e-3 * phantom.spacing[0],
             "%s: FisheyeSourcePoint = the profile's source position (max error %.3g)"
             % (profile, error))
    ft.check(np.all(mag[outside] == 1.0), "%s: FisheyeMagnification exactly 1 outside" % profile)
    nearest = np.argmin(r)
    ft.check_close(float(mag[nearest]), magnification ** 2, 0.05,
                   "%s: FisheyeMagnification at the centre pixel" % profile)
    if profile != "Sarkar-Brown":
        area = pore_pixels(values, image)
        ft.check_close(area / base_pore, magnification ** 2, 0.10,
                       "%s: pore area factor in the flat top" % profile)
    # The probe at the centre and at a pixel of the drop-off.
    lens.ProbePoint = center
    lens.UpdatePropertyInformation()
    probe = list(lens.GetProperty("ProbeResult"))
    ft.check(probe[0] == 1.0, "%s: probe on the slice" % profile)
    ft.check_close(probe[8], magnification ** 2, 1e-9, "%s: probe magnification at the centre"
                   % profile)
    ring = int(np.argmin(np.abs(r - 0.5 * (inner + radius)) + (np.abs(dv) > 1e-9) * 1e9))
    lens.ProbePoint = list(xyz[ring])
    lens.UpdatePropertyInformation()
    probe = list(lens.GetProperty("ProbeResult"))
    ft.check(np.max(np.abs(np.array(probe[1:4]) - source[ring])) < 1e-3 * phantom.spacing[0],
             "%s: probe source = FisheyeSourcePoint at a drop-off pixel" % profile)

# Thesis TPS: the arrays add, they change nothing.
plain = ft.scalars(output(Profile="Thesis TPS", SourceCoordinates=0)).copy()
with_arrays = output(SourceCoordinates=1)
ft.check(np.array_equal(ft.scalars(with_arrays), plain),
         "Thesis TPS: the same image with SourceCoordinates on")
mag = array(with_arrays, "FisheyeMagnification")
ft.check(mag is not None and mag[np.argmin(r)] > 1.5,
         "Thesis TPS: FisheyeMagnification > 1.5 at the centre")

# Lens off: the same arrays, as the identity.
image = output(LensEnabled=0)
source = array(image, "FisheyeSourcePoint")
mag = array(image, "FisheyeMagnification")
ft.check(source is not None and np.max(np.abs(source - xyz)) == 0.0 and np.all(mag == 1.0),
         "lens off: FisheyeSourcePoint is each point itself, FisheyeMagnification 1")
ft.check(np.array_equal(ft.scalars(image), off_values), "lens off: the unlensed slice")

ft.finish()
