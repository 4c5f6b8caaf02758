"""ParaView GUI start-up script for TestFisheyeRealInput.py: the main job's scene
(scripts/fisheye_gui.py) plus a probe that answers the test driver's questions while real X
input drives the GUI.

The driver writes a command into $FISHEYE_PROBE_DIR/command; a repeating timer of the view's
interactor (Qt's event loop, so the probe runs between real input events) executes it and writes
a JSON reply to $FISHEYE_PROBE_DIR/reply:
  state    the filter's applied lens values, the last mouse event
           position in the view, the labels of the undo stack's sets, the camera's world units per pixel, and whether the image the
           view shows is up to date: the filter's current output (not updated again here)
           compared value by value with a fresh FisheyeSliceFilter on the same input with the
           applied lens values.
"""
import json
import os

from paraview import servermanager, simple
from vtkmodules.util import numpy_support

import fisheye_gui  # noqa: F401  (builds the main job's scene)

PROBE_DIR = os.environ["FISHEYE_PROBE_DIR"]
LENS_PROPERTIES = ("Center", "Radius", "InnerRadius", "LensEnabled")

view = simple.GetActiveView()
lens = simple.FindSource("FisheyeSliceFilter")
reader = lens.Input


def _values(proxy):
    return {name: list(proxy.GetPropertyValue(name)) if name == "Center"
            else proxy.GetPropertyValue(name) for name in LENS_PROPERTIES}


def _scalars(algorithm):
    data = algorithm.GetOutputDataObject(0)
    array = data.GetPointData().GetScalars() if data else None
    return numpy_support.vtk_to_numpy(array) if array else None


def state():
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
            "world_per_pixel": 2.0 * camera.GetParallelScale() / view.GetRenderWindow().GetSize()[1]}


def on_timer(caller, event):
    command_path = os.path.join(PROBE_DIR, "command")
    if not os.path.exists(command_path):
        return
    with open(command_path) as handle:
        command = handle.read().strip()
    os.remove(command_path)
    try:
        reply = state() if command == "state" else {"error": "unknown command " + command}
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
