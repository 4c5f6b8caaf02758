"""pvpython test: a new SliceOrientation of an existing FisheyeSliceFilter brings that
orientation's lens defaults (vtkSMFisheyeSliceFilterProxy), unless the script set them.

    pvpython --dr TestFisheyeOrientationDefaults.py PLUGIN.so PHANTOM.mhd TEMPDIR

On a small anisotropic volume written here (64 x 48 x 20 voxels, spacing 0.5 / 0.75 / 2.0, a
non-zero origin: every orientation has its own middle slice, XY and XZ another Radius than YZ)
and on the phantom:
- XY -> YZ -> XZ -> XY: SliceIndex, Center, Radius and InnerRadius after each change are
  vtkFisheyeSliceFilter::GetLensDefaults' values, computed here from the volume's dimensions,
  spacing and origin: SliceIndex = (first + last) // 2 along the normal; Center = the centre of
  the bounds in the slice plane, along the normal the position of that slice; R = min(80 px,
  0.4 L) (px the smaller in-plane spacing, L the shorter in-plane side); Ri = R * 70 / 80. The
  output is that slice and no SliceIndex is clamped (no warning);
- a Radius (and a SliceIndex, a Center) set by the script survives an orientation change while
  the others follow;
- keyword arguments win: FisheyeSliceFilter(Input=r, SliceOrientation='YZ', Radius=...) in either
  order;
- a saved state (.pvsm) loads with its values, and an orientation change after loading follows
  the same rule;
- a filter without input takes an orientation change without an error;
- undo / redo of an orientation change give back the values as they were.
"""

import os
import sys

import numpy as np
from paraview import servermanager, simple
from paraview.modules.vtkRemotingServerManager import (
    vtkSMPropertyHelper,
    vtkSMProxyManager,
    vtkSMUndoStack,
    vtkSMUndoStackBuilder,
)
from vtkmodules.util.misc import calldata_type
from vtkmodules.util.vtkConstants import VTK_STRING
from vtkmodules.vtkCommonCore import vtkOutputWindow

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import fisheye_testing as ft  # noqa: E402

plugin_path, phantom_path, temp_dir = sys.argv[1:4]
FisheyeSliceFilter = ft.load_plugin(plugin_path)
os.makedirs(temp_dir, exist_ok=True)

AXES = {"XY": (0, 1, 2), "YZ": (1, 2, 0), "XZ": (0, 2, 1)}  # (u, v, normal)
REL = 1e-12

# Warnings and errors (a clamped SliceIndex, a missing input) are collected as well as shown
# (pvpython's own output window also shows print(), so it stays in place).
_messages = []


@calldata_type(VTK_STRING)
def _collect(caller, event, text):
    _messages.append("%s: %s" % (event, text))


for _event in ("WarningEvent", "ErrorEvent"):
    vtkOutputWindow.GetInstance().AddObserver(_event, _collect)


def take_messages():
    text = "".join(_messages)
    del _messages[:]
    return text


class Volume:
    def __init__(self, dims, spacing, origin):
        self.dims, self.spacing, self.origin = list(dims), list(spacing), list(origin)

    def defaults(self, orientation):
        """vtkFisheyeSliceFilter::GetLensDefaults' rule, from dimensions, spacing and origin."""
        u, v, n = AXES[orientation]
        d, s, o = self.dims, self.spacing, self.origin
        index = (0 + d[n] - 1) // 2
        center = [o[a] + 0.5 * (d[a] - 1) * s[a] for a in range(3)]
        center[n] = o[n] + index * s[n]
        px = min(abs(s[u]), abs(s[v]))
        side = min((d[u] - 1) * abs(s[u]), (d[v] - 1) * abs(s[v]))
        radius = min(80.0 * px, 0.4 * side)
        return {"SliceIndex": index, "Center": center, "Radius": radius,
                "InnerRadius": radius * 70.0 / 80.0}

    def bounds_center(self):
        return [self.origin[a] + 0.5 * (self.dims[a] - 1) * self.spacing[a] for a in range(3)]


def write_volume(path, volume):
    """A MetaImage of deterministic uint16 values (no phantom structure needed here)."""
    nx, ny, nz = volume.dims
    z, y, x = np.mgrid[0:nz, 0:ny, 0:nx]
    values = ((x * 37 + y * 101 + z * 1009) % 30000 + 1000).astype("<u2")
    raw = os.path.splitext(path)[0] + ".raw"
    values.tofile(raw)
    with open(path, "w") as handle:
        handle.write("ObjectType = Image\nNDims = 3\nBinaryData = True\n"
                     "BinaryDataByteOrderMSB = False\nCompressedData = False\n")
        handle.write("Offset = %s\n" % " ".join(repr(v) for v in volume.origin))
        handle.write("ElementSpacing = %s\n" % " ".join(repr(v) for v in volume.spacing))
        handle.write("DimSize = %d %d %d\n" % (nx, ny, nz))
        handle.write("ElementType = MET_USHORT\nElementDataFile = %s\n" % os.path.basename(raw))


def scalar(value):
    return value[0] if hasattr(value, "__getitem__") and not isinstance(value, str) else value


def close(a, b):
    return abs(a - b) <= REL * max(1.0, abs(a), abs(b))


def lens_values(lens):
    return {"SliceIndex": int(scalar(lens.SliceIndex)), "Center": [float(c) for c in lens.Center],
            "Radius": float(scalar(lens.Radius)), "InnerRadius": float(scalar(lens.InnerRadius))}


def check_values(label, lens, expected, center_axes=(0, 1, 2)):
    """The four values against `expected`; Center only on center_axes."""
    got = lens_values(lens)
    ft.check(got["SliceIndex"] == expected["SliceIndex"],
             "%s: SliceIndex %r == %r" % (label, got["SliceIndex"], expected["SliceIndex"]))
    ft.check(all(close(got["Center"][a], expected["Center"][a]) for a in center_axes),
             "%s: Center %r == %r (axes %r)" % (label, got["Center"], expected["Center"],
                                                tuple(center_axes)))
    for name in ("Radius", "InnerRadius"):
        ft.check(close(got[name], expected[name]),
                 "%s: %s %r == %r" % (label, name, got[name], expected[name]))


def check_output_slice(label, lens, volume, orientation, index):
    out = ft.fetched_image(lens)
    n = AXES[orientation][2]
    ext = list(out.GetExtent())
    exp = [0, volume.dims[0] - 1, 0, volume.dims[1] - 1, 0, volume.dims[2] - 1]
    exp[2 * n] = exp[2 * n + 1] = index
    ft.check(ext == exp, "%s: output extent %r == %r" % (label, ext, exp))


def check_quiet(label):
    text = take_messages()
    ft.check(not text, "%s: no warning or error (%r)" % (label, text))


def change_orientation(lens, orientation):
    lens.SliceOrientation = orientation
    ft.check(lens.SliceOrientation == orientation,
             "SliceOrientation is %r" % lens.SliceOrientation)


volume = Volume([64, 48, 20], [0.5, 0.75, 2.0], [-3.0, 7.5, 100.0])
volume_path = os.path.join(temp_dir, "TestFisheyeOrientationDefaults.mhd")
write_volume(volume_path, volume)
reader = simple.MetaFileSeriesReader(FileNames=[volume_path])
image = ft.server_image(reader)
ft.check(list(image.GetDimensions()) == volume.dims and
         np.allclose(image.GetSpacing(), volume.spacing) and
         np.allclose(image.GetOrigin(), volume.origin),
         "volume read back (dims %r, spacing %r, origin %r)" % (
             image.GetDimensions(), image.GetSpacing(), image.GetOrigin()))
for o in AXES:
    print("GetLensDefaults rule, %s: %r" % (o, volume.defaults(o)))

# 1. XY -> YZ -> XZ -> XY: every value follows.
print("--- 1. orientation changes")
lens = FisheyeSliceFilter(Input=reader)
lens.UpdatePipeline()
created = volume.defaults("XY")
created["Center"] = volume.bounds_center()  # the Center domain: the bounds' centre
check_values("created XY", lens, created)
take_messages()
for orientation in ("YZ", "XZ", "XY"):
    change_orientation(lens, orientation)
    expected = volume.defaults(orientation)
    check_values("-> %s" % orientation, lens, expected)
    check_output_slice("-> %s" % orientation, lens, volume, orientation, expected["SliceIndex"])
    info = vtkSMPropertyHelper(lens.SMProxy, "SliceIndexRangeInfo")
    info_range = [info.GetAsInt(0), info.GetAsInt(1)]
    ft.check(info_range == [0, volume.dims[AXES[orientation][2]] - 1],
             "-> %s: SliceIndexRangeInfo %r is the new orientation's" % (orientation, info_range))
    check_quiet("-> %s" % orientation)

# 2. What the script set survives; the others follow.
print("--- 2. script-set values")
kept_radius = 1.5 * volume.defaults("XY")["Radius"]
lens.Radius = kept_radius
change_orientation(lens, "YZ")
expected = dict(volume.defaults("YZ"), Radius=kept_radius)
check_values("Radius set, -> YZ", lens, expected)
check_output_slice("Radius set, -> YZ", lens, volume, "YZ", expected["SliceIndex"])
change_orientation(lens, "XZ")
check_values("Radius set, -> XZ", lens, dict(volume.defaults("XZ"), Radius=kept_radius))
lens.SliceIndex = 3
kept_center = [1.0, 20.0, 110.0]
lens.Center = kept_center
change_orientation(lens, "XY")
check_values("SliceIndex, Center, Radius set, -> XY", lens,
             dict(volume.defaults("XY"), SliceIndex=3, Center=kept_center, Radius=kept_radius))
check_output_slice("SliceIndex set, -> XY", lens, volume, "XY", 3)
check_quiet("script-set values")
simple.Delete(lens)

# 3. Keyword arguments win (in either order); the others are the orientation's defaults.
print("--- 3. keyword arguments")
yz = volume.defaults("YZ")
u, v, n = AXES["YZ"]
for label, kwargs in (("orientation first", dict(SliceOrientation="YZ", Radius=50.0)),
                      ("Radius first", dict(Radius=50.0, SliceOrientation="YZ"))):
    kw = FisheyeSliceFilter(Input=reader, **kwargs)
    ft.check(kw.SliceOrientation == "YZ", "%s: SliceOrientation %r" % (label, kw.SliceOrientation))
    check_values("keywords, %s" % label, kw, dict(yz, Radius=50.0), center_axes=(u, v))
    simple.Delete(kw)
kw = FisheyeSliceFilter(Input=reader, SliceIndex=5, SliceOrientation="XZ", InnerRadius=4.0)
check_values("keywords SliceIndex, InnerRadius", kw,
             dict(volume.defaults("XZ"), SliceIndex=5, InnerRadius=4.0),
             center_axes=AXES["XZ"][:2])
simple.Delete(kw)
check_quiet("keyword arguments")

# 4. A saved state keeps its values; after loading, a new orientation follows the rule.
print("--- 4. state")
saved = FisheyeSliceFilter(registrationName="SavedLens", Input=reader)
saved.SliceOrientation = "YZ"
saved.Radius = 20.0
saved_values = lens_values(saved)
state_path = os.path.join(temp_dir, "TestFisheyeOrientationDefaults.pvsm")
simple.SaveState(state_path)
for source in sorted(simple.GetSources().values(), key=lambda p: p.GetProperty("Input") is None):
    simple.Delete(source)  # consumers first
ft.check(simple.FindSource("SavedLens") is None, "state saved, pipeline deleted")
simple.LoadState(state_path)
loaded = simple.FindSource("SavedLens")
ft.check(loaded is not None, "state loaded")
if loaded is not None:
    ft.check(loaded.SliceOrientation == "YZ", "loaded SliceOrientation %r" % loaded.SliceOrientation)
    check_values("loaded", loaded, saved_values)
    check_output_slice("loaded", loaded, volume, "YZ", saved_values["SliceIndex"])
    change_orientation(loaded, "XZ")
    check_values("loaded, -> XZ", loaded, dict(volume.defaults("XZ"), Radius=20.0))
    check_quiet("state")

# 5. A filter without input: no error, and the lens follows once it has data and changes again.
print("--- 5. no input")
simple.SetActiveSource(None)
orphan = FisheyeSliceFilter()
ft.check(not orphan.Input, "filter created without input")
take_messages()  # creation itself: ParaView's pipeline information without an input
change_orientation(orphan, "YZ")
check_quiet("no input, -> YZ")
simple.Delete(orphan)

# 6. The phantom, XY -> XZ (the main job's orientation).
print("--- 6. phantom")
phantom = ft.Phantom(phantom_path)
phantom_volume = Volume(phantom.dims, phantom.spacing, phantom.origin)
phantom_reader = ft.open_phantom(phantom)
plens = FisheyeSliceFilter(Input=phantom_reader)
change_orientation(plens, "XZ")
check_values("phantom -> XZ", plens, phantom_volume.defaults("XZ"))
check_output_slice("phantom -> XZ", plens, phantom_volume, "XZ",
                   phantom_volume.defaults("XZ")["SliceIndex"])
check_quiet("phantom")

# 7. Undo / redo (as pqUndoStack does them: restore the states, then push the modified proxies)
# give back the values as they were, even one equal to the other orientation's default.
print("--- 7. undo / redo")
undo_stack = vtkSMUndoStack()
builder = vtkSMUndoStackBuilder()
builder.SetUndoStack(undo_stack)
vtkSMProxyManager.GetProxyManager().SetUndoStackBuilder(builder)  # before the proxies exist
ureader = simple.MetaFileSeriesReader(FileNames=[volume_path])
ulens = FisheyeSliceFilter(Input=ureader)
ulens.Radius = volume.defaults("YZ")["Radius"]  # set in XY: the YZ default, by chance
before = lens_values(ulens)
builder.Begin("SliceOrientation YZ")
change_orientation(ulens, "YZ")
builder.End()
builder.PushToStack()
after = lens_values(ulens)
check_values("undo set: -> YZ", ulens, volume.defaults("YZ"))


def replay(action):
    builder.SetIgnoreAllChanges(True)
    action()
    servermanager.ProxyManager().SMProxyManager.UpdateRegisteredProxies(0)
    builder.SetIgnoreAllChanges(False)


for step, action, orientation, values in (("undo", undo_stack.Undo, "XY", before),
                                          ("redo", undo_stack.Redo, "YZ", after),
                                          ("undo again", undo_stack.Undo, "XY", before)):
    replay(action)
    ft.check(ulens.SliceOrientation == orientation,
             "%s: SliceOrientation %r" % (step, ulens.SliceOrientation))
    check_values(step, ulens, values)
    check_output_slice(step, ulens, volume, orientation, values["SliceIndex"])
vtkSMProxyManager.GetProxyManager().SetUndoStackBuilder(None)
check_quiet("undo / redo")

ft.finish()
