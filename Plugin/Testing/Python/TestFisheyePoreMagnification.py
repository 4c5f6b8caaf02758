"""pvpython test: the lens on the phantom's showcase pore makes the pore cover more pixels, by
about the factor an independent thin-plate-spline solution predicts.

    pvpython --dr TestFisheyePoreMagnification.py PLUGIN.so PHANTOM.mhd [TOLERANCE]

The lens: XZ slice at the showcase pore's y index, Center on the pore (world = index * spacing
+ origin), default Radius / InnerRadius. The pore's area is the number of pixels below the
phantom's pore threshold 4-connected to the centre pixel, in the input slice and in the output.

Expected factor, computed here in numpy without VTK: the 2D thin-plate spline T with kernel
U(r) = r^2 ln r plus an affine part through the 32 landmarks of the thesis (LENS.md): slice
corners and edge midpoints, rings of 8 at R + 15 px and R + 80 px (fixed), and 8 on the ring R
moved to Ri, every 45 degrees from +u towards +v; px = the smaller in-plane spacing. T maps an
output point to the input point it shows, so an output area is the input area / det J(T):
expected factor = 1 / det J at the lens centre. The measured ratio must lie within TOLERANCE
(default 0.10, relative) of it, and be > 1.5.
"""

import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import fisheye_testing as ft  # noqa: E402

plugin_path, phantom_path = sys.argv[1:3]
tolerance = float(sys.argv[3]) if len(sys.argv) > 3 else 0.10
FisheyeSliceFilter = ft.load_plugin(plugin_path)
phantom = ft.Phantom(phantom_path)


# ---------------------------------------------------------------- independent TPS (numpy)
def thesis_landmarks(bounds_uv, center, radius, inner_radius, px):
    """(source, target) arrays of shape (32, 2): the thesis' landmarks in slice coordinates."""
    umin, umax, vmin, vmax = bounds_uv
    mu, mv = 0.5 * (umin + umax), 0.5 * (vmin + vmax)
    border = [(umin, vmin), (mu, vmin), (umax, vmin), (umax, mv),
              (umax, vmax), (mu, vmax), (umin, vmax), (umin, mv)]
    source, target = list(border), list(border)
    angles = np.arange(8) * np.pi / 4.0
    ring = np.stack([np.cos(angles), np.sin(angles)], axis=1)
    for r in (radius + 15.0 * px, radius + 80.0 * px):
        fixed = [tuple(center + r * d) for d in ring]
        source += fixed
        target += fixed
    source += [tuple(center + radius * d) for d in ring]
    target += [tuple(center + inner_radius * d) for d in ring]
    return np.array(source, dtype=float), np.array(target, dtype=float)


def kernel(r):
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(r > 0.0, r * r * np.log(r), 0.0)


def solve_tps(source, target):
    """Weights W (n, 2) and affine A (3, 2) of T(p) = [1, p] A + sum_i W_i U(|p - s_i|)."""
    n = len(source)
    d = np.linalg.norm(source[:, None, :] - source[None, :, :], axis=2)
    system = np.zeros((n + 3, n + 3))
    system[:n, :n] = kernel(d)
    system[:n, n] = 1.0
    system[:n, n + 1:] = source
    system[n, :n] = 1.0
    system[n + 1:, :n] = source.T
    rhs = np.zeros((n + 3, 2))
    rhs[:n] = target
    solution = np.linalg.solve(system, rhs)
    return solution[:n], solution[n:]


def tps_map(p, source, weights, affine):
    r = np.linalg.norm(p[None, :] - source, axis=1)
    return affine[0] + p @ affine[1:] + kernel(r) @ weights


def tps_jacobian(p, source, weights, affine):
    """dT/dp: grad U(|p - s|) = (2 ln r + 1) (p - s)."""
    delta = p[None, :] - source
    r = np.linalg.norm(delta, axis=1)
    with np.errstate(divide="ignore", invalid="ignore"):
        g = np.where(r > 0.0, 2.0 * np.log(r) + 1.0, 0.0)
    # J[a, b] = dT_a / dp_b
    return affine[1:].T + (weights.T * g) @ delta


# ---------------------------------------------------------------- the lens in ParaView
pore = phantom.showcase
i, j, k = int(round(pore["cx"])), int(round(pore["cy"])), int(round(pore["cz"]))
center = phantom.world([pore["cx"], j, pore["cz"]])
reader = ft.open_phantom(phantom)
lens = FisheyeSliceFilter(Input=reader, SliceOrientation="XZ")
lens.SliceIndex = j
lens.Center = center
radius, inner = float(lens.Radius), float(lens.InnerRadius)
print("phantom %s, showcase pore at voxel (%g, %g, %g), semi-axes (%g, %g, %g)"
      % (phantom.dims, pore["cx"], pore["cy"], pore["cz"], pore["ax"], pore["ay"], pore["az"]))
print("lens: XZ slice %d, Center %r, Radius %g, InnerRadius %g" % (j, center, radius, inner))
ft.check(radius > 0 and 0 < inner < radius, "Radius > InnerRadius > 0 (the lens magnifies)")

out_image = ft.fetched_image(lens)
output = ft.xz_slice(out_image)
ft.check(list(out_image.GetExtent()) == [0, phantom.dims[0] - 1, j, j, 0, phantom.dims[2] - 1],
         "output is XZ slice %d: extent %r" % (j, out_image.GetExtent()))
original = phantom.voxels[:, j, :]

# Pore areas: component below threshold connected to the centre pixel; the window is made
# large enough for the magnified pore and must not cut the component.
half = int(np.ceil(4.0 * max(pore["ax"], pore["az"]))) + 4
area_in, cut_in = ft.pore_area(original, (k, i), half)
area_out, cut_out = ft.pore_area(output, (k, i), half)
ft.check(area_in > 0 and not cut_in, "input pore: %d pixels (window %d px)" % (area_in, 2 * half + 1))
ft.check(area_out > 0 and not cut_out, "output pore: %d pixels" % area_out)
ellipse = np.pi * pore["ax"] * pore["az"]
ft.check(abs(area_in - ellipse) <= 0.35 * ellipse,
         "input pore area %d is about pi ax az = %.1f (the pore is where the csv says)"
         % (area_in, ellipse))

# Expected factor, in slice-local pixel units (u = x, v = z).
px = min(phantom.spacing[0], phantom.spacing[2])
b = phantom.bounds()
bounds_uv = np.array([b[0], b[1], b[4], b[5]]) / px
c_uv = np.array([center[0], center[2]]) / px
source, target = thesis_landmarks(bounds_uv, c_uv, radius / px, inner / px, 1.0)
weights, affine = solve_tps(source, target)
residual = max(np.linalg.norm(tps_map(s, source, weights, affine) - t)
               for s, t in zip(source, target))
ft.check(residual < 1e-6, "numpy TPS interpolates its landmarks (max residual %.2e px)" % residual)
jac = tps_jacobian(c_uv, source, weights, affine)
step = 1e-3
numeric = np.stack([(tps_map(c_uv + step * e, source, weights, affine) -
                     tps_map(c_uv - step * e, source, weights, affine)) / (2 * step)
                    for e in np.eye(2)], axis=1)
ft.check(np.allclose(jac, numeric, atol=1e-6), "analytic Jacobian == finite differences")
expected = 1.0 / np.linalg.det(jac)
print("J(T) at the centre = %s, det %.5f, linear magnification ~ %.4f"
      % (np.array2string(jac, precision=5), np.linalg.det(jac), np.sqrt(expected)))
print("lens centre maps to %s px (centre %s px)" % (tps_map(c_uv, source, weights, affine), c_uv))

ratio = area_out / float(area_in)
print("pore area: input %d px, output %d px, measured factor %.4f, expected %.4f (%+.1f %%)"
      % (area_in, area_out, ratio, expected, 100.0 * (ratio / expected - 1.0)))
ft.check(expected > 1.5, "expected area factor %.4f > 1.5" % expected)
ft.check(ratio > 1.5, "measured area factor %.4f > 1.5" % ratio)
ft.check(abs(ratio - expected) <= tolerance * expected,
         "measured factor %.4f within %.0f %% of expected %.4f" % (ratio, 100 * tolerance, expected))

# The pore stays where it is: T moves the lens centre by well under a pixel.
zz, xx = np.nonzero(ft.connected_component(output < ft.PORE_THRESHOLD, (k, i)))
ft.check(abs(zz.mean() - pore["cz"]) < 1.0 and abs(xx.mean() - pore["cx"]) < 1.0,
         "output pore centroid (%.2f, %.2f) within 1 px of the pore centre (%g, %g)"
         % (xx.mean(), zz.mean(), pore["cx"], pore["cz"]))

ft.finish()
