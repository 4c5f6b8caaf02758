"""Lens profiles and the read-out under the cursor in the ParaView GUI, driven by real X input
(xdotool), as a user meets them.

    python3 TestFisheyeProfilesRealInput.py PARAVIEW PLUGIN_DIR PHANTOM.mhd SCRIPTS_DIR WORK_DIR

Starts the main job's GUI scene (fisheye_gui_driver.Session) on the display in $DISPLAY and, with
real clicks, keys and mouse moves, checks that
  - the Lens group shows Profile "Thesis TPS" with Magnification disabled; a click on the
    Profile combo box and Down, Down, Return switch it to Gaussian: applied at once (one undo
    step, Apply stays disabled), Magnification enabled, the image up to date (the filter's
    output equals a fresh filter's with the same lens, Profile and Magnification included);
  - in the view Ctrl + multiplies Magnification by 1.25 (2 -> 2.5), Ctrl - divides it, one undo
    step each, the image up to date without Apply, Radius and Inner Radius unchanged;
  - hovering over the slice shows in the read-out exactly the probe of a fresh filter for the
    output point under the cursor (computed here from the view's camera, not by the plugin),
    that point within a pixel of the cursor: at the lens centre the source is the centre and
    the areal magnification 2.5^2 = 6.25 (1 %), outside the lens the source is the point itself
    with magnification 1; hovering adds no undo step and lights no Apply;
  - off the slice (the view's background) and outside the view the read-out shows "—";
  - Sarkar-Brown disables Inner Radius and keeps the image up to date.
The Lens group is read with PyQt5 or PyQt6 (python3-pyqt5 on bookworm, python3-pyqt6 on trixie: the GUI's own Qt; scripts/setup-deps.sh).
Prints "FAIL: ..." for each failed check and exits non-zero.
"""
import math
import os
import re
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from fisheye_gui_driver import Session, finish, xdotool  # noqa: E402

paraview, plugin_dir, phantom, scripts_dir, work = sys.argv[1:6]
failures = []
NONE = "\u2014"


def check(condition, message):
    print(("ok: " if condition else "FAIL: ") + message, flush=True)
    if not condition:
        failures.append(message)


def lens_steps(state):
    return state["undo_sets"].count("Change Fisheye Lens")


def numbers(text):
    return [float(t) for t in re.findall(r"[-+]?\d+(?:\.\d*)?(?:[eE][-+]?\d+)?", text or "")]


def same(a, b, relative=2e-6):
    return abs(a - b) <= relative * max(1.0, abs(a), abs(b))


def hover(session, sx, sy):
    """Moves the cursor to (sx, sy) in two steps (a real move event there) and reads the GUI."""
    xdotool("mousemove", sx - 1, sy)
    xdotool("mousemove", sx, sy)
    # Longer than the read-out's throttle (50 ms) and the probe's 100 ms timer.
    time.sleep(0.4)
    return session.settle("readout")


def check_readout(session, state, where, sx, sy):
    """The read-out equals the reference probe for the output point under the cursor."""
    panel, point, probe = state["panel"], state["cursor_point"], state["reference_probe"]
    check(point is not None and probe is not None and probe[0] == 1.0,
          "%s: the cursor is on the slice (output point %s)" % (where, point))
    if point is None or probe is None:
        return None
    u, v = session.to_world(sx, sy)
    check(abs(point[0] - u) <= 1.5 * session.px + 10.5 and abs(point[2] - v) <=
          1.5 * session.px + 10.5, "%s: the probed output point %s is the pixel under the "
          "cursor (%.1f, %.1f)" % (where, point, u, v))
    source, voxel = numbers(panel["readoutSource"]), numbers(panel["readoutVoxel"])
    value, magnification = numbers(panel["readoutValue"]), numbers(panel["readoutMagnification"])
    check(len(source) == 3 and all(same(a, b) for a, b in zip(source, probe[1:4])),
          "%s: read-out Source %s == probe %s" % (where, panel["readoutSource"], probe[1:4]))
    check(len(voxel) == 3 and voxel == probe[4:7],
          "%s: read-out Voxel %s == probe %s" % (where, panel["readoutVoxel"], probe[4:7]))
    check(len(value) == 1 and same(value[0], probe[7]),
          "%s: read-out Value %s == probe %s" % (where, panel["readoutValue"], probe[7]))
    check(len(magnification) == 2 and abs(magnification[0] - probe[8]) <= 5e-4 and
          abs(magnification[1] - math.sqrt(probe[8])) <= 5e-4,
          "%s: read-out Magnification %s == probe %.4f (area)"
          % (where, panel["readoutMagnification"], probe[8]))
    return probe


session = Session(paraview, plugin_dir, phantom, scripts_dir, work)
try:
    state = session.place_window()
    panel = state["panel"]
    check(panel is not None, "PyQt reads the Lens group (python3-pyqt5 or -pyqt6 installed)")
    if panel is None:
        raise RuntimeError("no PyQt: install python3-pyqt5 (bookworm) or python3-pyqt6 (trixie): scripts/setup-deps.sh")
    check(panel["profile"] is not None and panel["profile"]["text"] == "Thesis TPS" and
          not panel["magnification"]["enabled"] and panel["innerRadius"]["enabled"],
          "start: Profile Thesis TPS, Magnification disabled (%s)" % panel["profile"])
    c0 = state["applied"]["Center"]
    r0, ri0 = state["applied"]["Radius"], state["applied"]["InnerRadius"]
    steps = lens_steps(state)

    # The Profile combo box, with real input: click, Down, Down, Return.
    xdotool("mousemove", *panel["profile"]["centre"])
    xdotool("click", 1)
    time.sleep(0.7)
    xdotool("key", "Down", "Down", "Return")
    state = session.settle()
    panel = state["panel"]
    check(state["applied"]["Profile"] == "Gaussian",
          "combo box: Profile %s applied (expected Gaussian)" % state["applied"]["Profile"])
    check(lens_steps(state) == steps + 1, "combo box: one undo step (%s)" % state["undo_sets"])
    check(not panel["apply_enabled"], "combo box: applied live, Apply stays disabled")
    check(panel["magnification"]["enabled"] and panel["innerRadius"]["enabled"],
          "Gaussian: Magnification and Inner Radius enabled")
    check(state["up_to_date"], "Gaussian: the image is up to date without Apply (%d differ)"
          % state["differing_values"])
    check(abs(state["applied"]["Magnification"] - 2.0) < 1e-12, "Gaussian: Magnification 2")

    # Focus the view with a click outside the lens, then Ctrl + / Ctrl - over the lens centre.
    xdotool("mousemove", *session.to_screen(c0[0] - 1.8 * r0, c0[2] - 1.5 * r0))
    xdotool("click", 1)
    session.settle()
    centre = session.to_screen(c0[0], c0[2])
    xdotool("mousemove", *centre)
    steps = lens_steps(session.settle())
    for key, expect in (("ctrl+plus", 2.5), ("ctrl+minus", 2.0), ("ctrl+plus", 2.5)):
        xdotool("key", key)
        state = session.settle()
        got = state["applied"]["Magnification"]
        steps += 1
        check(abs(got - expect) < 1e-12, "%s: Magnification %g (expected %g)" % (key, got, expect))
        check(state["up_to_date"], "%s: the image is up to date without Apply (%d differ)"
              % (key, state["differing_values"]))
        check(lens_steps(state) == steps, "%s: one undo step" % key)
        check(state["applied"]["Radius"] == r0 and state["applied"]["InnerRadius"] == ri0,
              "%s: Radius and Inner Radius unchanged" % key)
        check(state["panel"]["magnification"]["text"] == "%g" % expect,
              "%s: the Magnification field shows %s" % (key, state["panel"]["magnification"]))

    # The read-out under the cursor.
    state = hover(session, *centre)
    probe = check_readout(session, state, "lens centre", *centre)
    if probe:
        check(abs(probe[1] - c0[0]) <= 10.5 and abs(probe[3] - c0[2]) <= 10.5,
              "lens centre: the source is the centre (%s)" % probe[1:4])
        check(abs(probe[8] / 6.25 - 1.0) < 0.01, "lens centre: areal magnification %.4f = 2.5^2"
              % probe[8])
    # Inner Radius is 0.875 R: the drop-off is between 0.875 R and R.
    for where, du, dv in (("flat top", 0.3, 0.2), ("drop-off", -0.66, 0.66),
                          ("outside the lens", -0.9, -0.9)):
        position = session.to_screen(c0[0] + du * r0, c0[2] + dv * r0)
        state = hover(session, *position)
        probe = check_readout(session, state, where, *position)
        if probe and where == "drop-off":
            check(0.0 < probe[8] < 6.25 and abs(probe[8] - 1.0) > 1e-3,
                  "drop-off: areal magnification between the flat top's and the rim's, not 1 "
                  "(%.4f)" % probe[8])
        if probe and where == "outside the lens":
            point = state["cursor_point"]
            check(all(abs(a - b) < 1e-9 for a, b in zip(probe[1:4], point)) and
                  probe[8] == 1.0, "outside the lens: the source is the point itself, "
                  "magnification 1 (%s, %s)" % (probe[1:4], probe[8]))
    check(lens_steps(state) == steps and not state["panel"]["apply_enabled"],
          "hovering: no undo step, Apply stays disabled (%s)" % state["undo_sets"][:3])
    # Off the slice, then outside the view.
    off = session.to_screen(c0[0], c0[2] + 1.6 * r0)  # in the view, beyond the slice's edge
    state = hover(session, *off)
    check(state["cursor_point"] is None and
          all(state["panel"][n] == NONE for n in ("readoutSource", "readoutVoxel",
                                                  "readoutValue", "readoutMagnification")),
          "off the slice: the read-out shows %s (%s)" % (NONE, state["panel"]["readoutSource"]))
    xdotool("mousemove", *centre)
    time.sleep(0.4)
    state = hover(session, *state["panel"]["radius"]["centre"])
    check(state["panel"]["readoutSource"] == NONE,
          "outside the view: the read-out shows %s (%s)" % (NONE, state["panel"]["readoutSource"]))

    # Sarkar-Brown: Inner Radius unused.
    xdotool("mousemove", *state["panel"]["profile"]["centre"])
    xdotool("click", 1)
    time.sleep(0.7)
    xdotool("key", "Down", "Return")
    state = session.settle()
    check(state["applied"]["Profile"] == "Sarkar-Brown" and
          not state["panel"]["innerRadius"]["enabled"] and
          state["panel"]["magnification"]["enabled"] and state["up_to_date"],
          "Sarkar-Brown: applied, Inner Radius disabled, image up to date (%d differ)"
          % state["differing_values"])
except Exception as error:  # a broken GUI or probe is a failure, not a crash of the driver
    check(False, "driver: %s" % error)
finally:
    session.close()

finish(session, failures, "TestFisheyeProfilesRealInput")
