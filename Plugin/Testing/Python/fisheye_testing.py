"""Helpers shared by the FisheyeLens pvpython tests (Plugin/Testing/Python/Test*.py).

Every test is run as `pvpython --dr TestX.py PLUGIN.so PHANTOM.mhd [options]`; the phantom is
written into the build tree by the ctest fixture that runs fisheye-phantom.
"""

import csv
import os
import sys

import numpy as np
from paraview import simple
from paraview import servermanager
from vtkmodules.util.numpy_support import vtk_to_numpy

# Testing/Phantom/FisheyePhantom.h
PORE_VALUE = 4000
MATRIX_VALUE = 18000
PORE_THRESHOLD = 11000

_failures = []


def check(condition, message):
    """Records a failed assertion (the test goes on, to report everything) and prints it."""
    if condition:
        print("ok:   " + message)
    else:
        print("FAIL: " + message)
        _failures.append(message)
    return condition


def check_close(actual, expected, rel, message):
    ok = abs(actual - expected) <= rel * max(abs(expected), 1e-300)
    return check(ok, "%s: %r vs expected %r (rel. tol. %g)" % (message, actual, expected, rel))


def finish():
    """Ends the test: status 1 if any check failed. Disconnects first (sys.exit() with live
    render windows dies in an X error under Xvfb)."""
    simple.Disconnect()
    if _failures:
        print("%d check(s) failed:" % len(_failures))
        for message in _failures:
            print("  - " + message)
        sys.exit(1)
    print("all checks passed")
    sys.exit(0)


def load_plugin(plugin_path):
    if not os.path.isfile(plugin_path):
        raise RuntimeError("plugin not found: %s" % plugin_path)
    simple.LoadPlugin(plugin_path, remote=False, ns=vars(simple))
    if not hasattr(simple, "FisheyeSliceFilter"):
        raise RuntimeError("LoadPlugin(%s) did not define FisheyeSliceFilter" % plugin_path)
    return simple.FisheyeSliceFilter


def read_mhd_header(mhd_path):
    header = {}
    with open(mhd_path) as handle:
        for line in handle:
            if "=" in line:
                key, value = line.split("=", 1)
                header[key.strip()] = value.strip()
    return header


class Phantom:
    """The phantom as the files say it is (independent of ParaView's reader)."""

    def __init__(self, mhd_path):
        self.path = os.path.abspath(mhd_path)
        header = read_mhd_header(mhd_path)
        self.dims = [int(v) for v in header["DimSize"].split()]
        self.spacing = [float(v) for v in header["ElementSpacing"].split()]
        self.origin = [float(v) for v in header.get("Offset", "0 0 0").split()]
        if header.get("ElementType") != "MET_USHORT":
            raise RuntimeError("unexpected ElementType %s" % header.get("ElementType"))
        raw = os.path.join(os.path.dirname(self.path), header["ElementDataFile"])
        nx, ny, nz = self.dims
        self.voxels = np.fromfile(raw, dtype="<u2").reshape(nz, ny, nx)  # [z, y, x]
        stem = os.path.splitext(self.path)[0]
        with open(stem + ".pores.csv", newline="") as handle:
            self.pores = [{k: float(v) for k, v in row.items()} for row in csv.DictReader(handle)]
        self.showcase = self.pores[0]

    def bounds(self):
        b = []
        for a in range(3):
            b += [self.origin[a], self.origin[a] + (self.dims[a] - 1) * self.spacing[a]]
        return b

    def world(self, index):
        return [self.origin[a] + index[a] * self.spacing[a] for a in range(3)]


def open_phantom(phantom):
    reader = simple.MetaFileSeriesReader(FileNames=[phantom.path])
    reader.UpdatePipeline()
    return reader


def server_image(proxy):
    """The vtkImageData a proxy produced, in this builtin session (no copy)."""
    proxy.UpdatePipeline()
    return proxy.GetClientSideObject().GetOutputDataObject(0)


def fetched_image(proxy):
    """A copy of the proxy's output, as a client would see it."""
    proxy.UpdatePipeline()
    return servermanager.Fetch(proxy)


def scalars(image):
    array = image.GetPointData().GetScalars()
    if array is None:
        raise RuntimeError("image has no active point scalars")
    return vtk_to_numpy(array)


def xz_slice(image):
    """An XZ slice image (extent y0 == y1) as a [z, x] numpy array."""
    e = image.GetExtent()
    if e[2] != e[3]:
        raise RuntimeError("not a single XZ slice: extent %r" % (e,))
    return scalars(image).reshape(e[5] - e[4] + 1, e[1] - e[0] + 1)


def connected_component(mask, seed):
    """The pixels of a 2D boolean array 4-connected to seed (all False if seed is False)."""
    component = np.zeros_like(mask, dtype=bool)
    if not mask[seed]:
        return component
    rows, cols = mask.shape
    stack = [seed]
    component[seed] = True
    while stack:
        r, c = stack.pop()
        for rr, cc in ((r + 1, c), (r - 1, c), (r, c + 1), (r, c - 1)):
            if 0 <= rr < rows and 0 <= cc < cols and mask[rr, cc] and not component[rr, cc]:
                component[rr, cc] = True
                stack.append((rr, cc))
    return component


def pore_area(slice_zx, center_zx, half_window):
    """Pixels below the pore threshold 4-connected to the centre pixel, in a window of
    2 * half_window + 1 pixels around it. Returns (area, touches_border): a component that
    touches the window's border was cut off (the window is too small)."""
    cz, cx = center_zx
    z0, z1 = max(0, cz - half_window), min(slice_zx.shape[0], cz + half_window + 1)
    x0, x1 = max(0, cx - half_window), min(slice_zx.shape[1], cx + half_window + 1)
    window = slice_zx[z0:z1, x0:x1] < PORE_THRESHOLD
    component = connected_component(window, (cz - z0, cx - x0))
    touches = bool(component[0, :].any() or component[-1, :].any() or component[:, 0].any()
                   or component[:, -1].any())
    return int(component.sum()), touches
