"""ParaView GUI start-up script for TestFisheyeRealInput.py: the main job's scene
(scripts/fisheye_gui.py) plus a probe that answers the test driver's questions while real X
input drives the GUI.

The driver writes a command into $FISHEYE_PROBE_DIR/command; a repeating timer of the view's
interactor (Qt's event loop, so the probe runs between real input events) executes it and writes
a JSON reply to $FISHEYE_PROBE_DIR/reply:
  state    the filter's applied lens values (Center, Radius, InnerRadius, LensEnabled, Profile,
           Magnification), the last mouse event position in the view, the labels of the undo
           stack's sets, the camera's world units per pixel, and whether the image the view
           shows is up to date: the filter's current output (not updated again here) compared
           value by value with a fresh FisheyeSliceFilter on the same input with the applied
           lens values. With PyQt5 / PyQt6 (python3-pyqt5 or -pyqt6: the GUI's own Qt) also "panel": the Lens
           group's read-out texts, which fields are enabled, their screen positions and whether
           Apply is enabled (None without PyQt5).
  readout  state, plus "cursor_point": the output point nearest to the cursor's world position
           on the slice (from the view's camera, independently of the plugin; None off the
           slice) and "reference_probe": the ProbeResult of the fresh filter for that point.
"""
import json
import os

from paraview import servermanager, simple
from vtkmodules.util import numpy_support

import fisheye_gui  # noqa: F401  (builds the main job's scene)

PROBE_DIR = os.environ["FISHEYE_PROBE_DIR"]
LENS_PROPERTIES = ("Center", "Radius", "InnerRadius", "LensEnabled", "Profile", "Magnification")
PANEL_LABELS = ("readoutSource", "readoutVoxel", "readoutValue", "readoutMagnification")
PANEL_FIELDS = ("profile", "radius", "innerRadius", "magnification")



def _gui_qt_major():
    """The Qt the GUI runs on (ParaView 5.11: Qt 5, Debian trixie's 5.13: Qt 6), from the
    libraries loaded in this process: importing the other PyQt would load a second Qt."""
    with open("/proc/self/maps") as maps:
        return 6 if "libQt6Core" in maps.read() else 5


try:  # the GUI's own Qt, seen from Python (Debian's python3-pyqt5/6 use the same libQt)
    if _gui_qt_major() == 6:
        from PyQt6 import QtWidgets
    else:
        from PyQt5 import QtWidgets
except ImportError:
    QtWidgets = None

view = simple.GetActiveView()
lens = simple.FindSource("FisheyeSliceFilter")
reader = lens.Input


def _values(proxy):
    values = {name: proxy.GetPropertyValue(name) for name in LENS_PROPERTIES}
    values["Center"] = list(values["Center"])
    profile = values["Profile"]  # the enumeration's text, e.g. "Gaussian"
    values["Profile"] = profile.GetData() if hasattr(profile, "GetData") else str(profile)
    return values


def _scalars(algorithm):
    data = algorithm.GetOutputDataObject(0)
    array = data.GetPointData().GetScalars() if data else None
    return numpy_support.vtk_to_numpy(array) if array else None


def _panel():
    """The Lens group as the user sees it (None without PyQt5)."""
    if QtWidgets is None:
        return None
    app = QtWidgets.QApplication.instance()
    widgets = {}
    for widget in app.allWidgets():
        name = widget.objectName()
        if name in PANEL_LABELS + PANEL_FIELDS and widget.isVisible():
            widgets[name] = widget
    apply_buttons = [w for w in app.allWidgets()
                     if w.objectName() == "Accept" and isinstance(w, QtWidgets.QPushButton)]
    panel = {"apply_enabled": bool(apply_buttons) and apply_buttons[0].isEnabled()}
    for name in PANEL_LABELS:
        panel[name] = widgets[name].text() if name in widgets else None
    for name in PANEL_FIELDS:
        widget = widgets.get(name)
        if widget is None:
            panel[name] = None
            continue
        centre = widget.mapToGlobal(widget.rect().center())
        text = widget.currentText() if isinstance(widget, QtWidgets.QComboBox) else widget.text()
        panel[name] = {"enabled": widget.isEnabled(), "text": text,
                       "centre": [centre.x(), centre.y()]}
    return panel


def _cursor_point():
    """The output point (world) nearest to where the cursor is on the slice plane, or None."""
    x, y = view.GetInteractor().GetEventPosition()
    renderer = view.GetRenderer()
    ends = []
    for depth in (0.0, 1.0):
        renderer.SetDisplayPoint(x, y, depth)
        renderer.DisplayToWorld()
        w = renderer.GetWorldPoint()
        ends.append([w[i] / w[3] for i in range(3)])
    info = lens.GetDataInformation()
    bounds, extent = info.GetBounds(), info.GetExtent()
    normal = {0: 2, 1: 0, 2: 1}[lens.SliceOrientation if isinstance(lens.SliceOrientation, int)
                                else ("XY", "YZ", "XZ").index(lens.SliceOrientation)]
    direction = [b - a for a, b in zip(*ends)]
    if abs(direction[normal]) < 1e-12:
        return None
    t = (bounds[2 * normal] - ends[0][normal]) / direction[normal]
    point = [a + t * d for a, d in zip(ends[0], direction)]
    point[normal] = bounds[2 * normal]
    for axis in range(3):
        if axis == normal:
            continue
        count = extent[2 * axis + 1] - extent[2 * axis]
        spacing = (bounds[2 * axis + 1] - bounds[2 * axis]) / count
        index = (point[axis] - bounds[2 * axis]) / spacing
        if not -0.5 <= index <= count + 0.5:
            return None
        point[axis] = bounds[2 * axis] + min(max(int(round(index)), 0), count) * spacing
    return point


def state(with_probe=False):
    applied = _values(lens)
    shown = _scalars(lens.GetClientSideObject())
    # The reference filter is the probe's, not the user's: keep it off the undo stack.
    builder = servermanager.vtkSMProxyManager.GetProxyManager().GetUndoStackBuilder()
    ignored = builder.GetIgnoreAllChanges()
    builder.SetIgnoreAllChanges(True)
    try:
        reference = servermanager.filters.FisheyeSliceFilter(
            Input=reader, SliceOrientation=lens.SliceOrientation, SliceIndex=lens.SliceIndex,
            Interpolation=lens.Interpolation, **applied)
        reference.UpdatePipeline()
        expected = _scalars(reference.GetClientSideObject())
        cursor_point = probe = None
        if with_probe:
            cursor_point = _cursor_point()
            if cursor_point is not None:
                reference.ProbePoint = cursor_point
                reference.SMProxy.UpdatePropertyInformation()
                result = reference.SMProxy.GetProperty("ProbeResult")
                probe = [result.GetElement(i) for i in range(result.GetNumberOfElements())]
        del reference
    finally:
        builder.SetIgnoreAllChanges(ignored)
    up_to_date = (shown is not None and expected is not None and shown.shape == expected.shape
                  and bool((shown == expected).all()))
    differing = -1 if shown is None or expected is None or shown.shape != expected.shape \
        else int((shown != expected).sum())
    interactor = view.GetInteractor()
    camera = view.GetActiveCamera()
    stack = servermanager.vtkSMProxyManager.GetProxyManager().GetUndoStackBuilder().GetUndoStack()
    undo = [stack.GetUndoSetLabel(i) for i in range(stack.GetNumberOfUndoSets())]
    return {"applied": applied, "undo_sets": undo,
            "up_to_date": up_to_date, "differing_values": differing,
            "event_position": list(interactor.GetEventPosition()),
            "view_size": list(view.GetRenderWindow().GetSize()),
            "world_per_pixel": 2.0 * camera.GetParallelScale() / view.GetRenderWindow().GetSize()[1],
            "panel": _panel(), "cursor_point": cursor_point, "reference_probe": probe}


def on_timer(caller, event):
    command_path = os.path.join(PROBE_DIR, "command")
    if not os.path.exists(command_path):
        return
    with open(command_path) as handle:
        command = handle.read().strip()
    os.remove(command_path)
    try:
        if command in ("state", "readout"):
            reply = state(with_probe=command == "readout")
        else:
            reply = {"error": "unknown command " + command}
    except Exception as error:  # the driver reports it
        reply = {"error": repr(error)}
    temporary = os.path.join(PROBE_DIR, "reply.tmp")
    with open(temporary, "w") as handle:
        json.dump(reply, handle)
    os.rename(temporary, os.path.join(PROBE_DIR, "reply"))


# Room for every step the driver makes (ParaView keeps 10 by default, dropping the oldest).
servermanager.vtkSMProxyManager.GetProxyManager().GetUndoStackBuilder().GetUndoStack() \
    .SetStackDepth(100)
view.GetInteractor().AddObserver("TimerEvent", on_timer)
view.GetInteractor().CreateRepeatingTimer(100)
print("fisheye_gui_probe: ready")
