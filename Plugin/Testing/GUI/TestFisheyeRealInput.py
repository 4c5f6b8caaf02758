"""The lens in the ParaView GUI driven by real X input (xdotool), as a user meets it.

    python3 TestFisheyeRealInput.py PARAVIEW PLUGIN_DIR PHANTOM.mhd SCRIPTS_DIR WORK_DIR

Starts the main job's GUI scene (scripts/fisheye_gui.py through fisheye_gui_probe.py, by
fisheye_gui_driver.Session) on the display in $DISPLAY, then with real key presses and a real mouse drag (xdotool: the X server's
input path, which ParaView's own XML test playback does not take) checks that
  - + (Shift =), keypad +, - and Ctrl - change Radius / Inner Radius by the documented steps
    (10 px for Radius, with Inner Radius moving along; Ctrl -: Inner Radius 2 px larger): they
    are not taken by ParaView's own + / - shortcuts;
  - a left drag inside the lens moves Center by the dragged distance;
  - after each, without Apply, the image is up to date: the filter's output equals a fresh
    filter's output for the same lens (the probe in the GUI compares every value);
  - each key and the whole drag are one undo step each ("Change Fisheye Lens"), and Ctrl+Z
    (ParaView's Undo) takes the whole drag back in one step;
  - O turns the lens off and on again at the cursor, the lens then follows the mouse live, and
    the followed moves with their drop (a click) are one undo step that Ctrl+Z takes back.
Prints "FAIL: ..." for each failed check and exits non-zero.
"""
import os
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from fisheye_gui_driver import Session, finish, xdotool  # noqa: E402

paraview, plugin_dir, phantom, scripts_dir, work = sys.argv[1:6]
failures = []


def check(condition, message):
    print(("ok: " if condition else "FAIL: ") + message, flush=True)
    if not condition:
        failures.append(message)


session = Session(paraview, plugin_dir, phantom, scripts_dir, work)
settle, to_screen, to_world = session.settle, session.to_screen, session.to_world
try:
    state = state0 = session.place_window()
    px = session.px
    spacing = 10.5  # the phantom's voxel size: 1 lens px
    r0, ri0 = state["applied"]["Radius"], state["applied"]["InnerRadius"]
    check(state["up_to_date"], "start: the view shows the filter's output for its lens")

    # Focus the view: a click outside the lens (left to the camera).
    corner = to_screen(state0["applied"]["Center"][0] - 1.8 * r0,
                       state0["applied"]["Center"][2] - 1.5 * r0)
    xdotool("mousemove", *corner)
    xdotool("click", 1)
    settle()

    steps = [("plus", 10, 10), ("KP_Add", 10, 10), ("minus", -10, -10), ("ctrl+minus", 0, 2),
             ("shift+equal", 10, 10)]
    radius, inner = r0, ri0
    for key, d_radius, d_inner in steps:
        xdotool("key", key)
        state = settle()
        radius += d_radius * spacing
        inner += d_inner * spacing
        got_r, got_ri = state["applied"]["Radius"], state["applied"]["InnerRadius"]
        check(abs(got_r - radius) < 1e-6 and abs(got_ri - inner) < 1e-6,
              "key %s: Radius %g, Inner Radius %g (expected %g, %g)"
              % (key, got_r, got_ri, radius, inner))
        check(state["up_to_date"],
              "key %s: the image is up to date without Apply (%d values differ)"
              % (key, state["differing_values"]))

    # A real drag inside the lens: press at the centre, move in steps, release.
    c0 = state["applied"]["Center"]
    start = to_screen(c0[0], c0[2])
    du, dv = 60, -40  # screen pixels: right and down
    xdotool("mousemove", *start)
    settle()
    xdotool("mousedown", 1)
    for i in range(1, 11):
        xdotool("mousemove", start[0] + du * i // 10, start[1] + dv * i // 10)
        time.sleep(0.05)
    xdotool("mouseup", 1)
    state = settle()
    c1 = state["applied"]["Center"]
    moved = (c1[0] - c0[0], c1[2] - c0[2])
    expected = (du * px, -dv * px)
    check(abs(moved[0] - expected[0]) <= 1.5 * px and abs(moved[1] - expected[1]) <= 1.5 * px,
          "drag: Center moved by (%.1f, %.1f), expected (%.1f, %.1f) world units"
          % (moved[0], moved[1], expected[0], expected[1]))
    check(abs(c1[1] - c0[1]) < 1e-9, "drag: Center stays on the slice")
    check(state["up_to_date"],
          "drag: the image is up to date without Apply (%d values differ)"
          % state["differing_values"])

    lens_sets = state["undo_sets"].count("Change Fisheye Lens")
    check(lens_sets == len(steps) + 1,
          "one undo step per key and one for the whole drag (%d lens steps of %s)"
          % (lens_sets, state["undo_sets"]))

    # Ctrl+Z: the whole drag is one undo step.
    xdotool("key", "ctrl+z")
    state = settle()
    check(max(abs(a - b) for a, b in zip(state["applied"]["Center"], c0)) < 1e-9,
          "Ctrl+Z: one undo step takes the whole drag back (Center %s, before the drag %s)"
          % (state["applied"]["Center"], c0))
    check(state["up_to_date"], "Ctrl+Z: the image follows the undo")

    # Follow-cursor: O turns the lens off, O again puts it on at the cursor and follows it; the
    # followed moves and the drop are one stroke: one undo step, live all along.
    c0 = state["applied"]["Center"]
    lens_sets = state["undo_sets"].count("Change Fisheye Lens")
    xdotool("mousemove", *to_screen(c0[0] + 0.5 * r0, c0[2]))
    settle()
    xdotool("key", "o")
    state = settle()
    check(state["applied"]["LensEnabled"] == 0 and state["up_to_date"],
          "O: the lens off, the image unwarped without Apply")
    p1 = to_screen(c0[0] - 0.3 * r0, c0[2] + 0.2 * r0)
    xdotool("mousemove", *p1)
    settle()
    xdotool("key", "o")
    state = settle()
    on_at = state["applied"]["Center"]
    check(state["applied"]["LensEnabled"] == 1 and state["up_to_date"],
          "O again: the lens on, the image warped without Apply")
    check(abs(on_at[0] - to_world(*p1)[0]) <= 1.5 * px and
          abs(on_at[2] - to_world(*p1)[1]) <= 1.5 * px,
          "O again: the lens at the cursor (%s, cursor at %s)" % (on_at, to_world(*p1)))
    for i in range(1, 9):
        xdotool("mousemove", p1[0] + 6 * i, p1[1] - 4 * i)
        time.sleep(0.05)
    state = settle()
    followed = state["applied"]["Center"]
    target = to_world(p1[0] + 48, p1[1] - 32)
    check(abs(followed[0] - target[0]) <= 1.5 * px and abs(followed[2] - target[1]) <= 1.5 * px
          and state["up_to_date"],
          "follow-cursor: the lens follows the mouse live (%s, cursor at %s; %d values differ)"
          % (followed, target, state["differing_values"]))
    xdotool("click", 1)
    state = settle()
    check(state["undo_sets"].count("Change Fisheye Lens") == lens_sets + 3,
          "O, O and the followed stroke with its drop are one undo step each (%s)"
          % state["undo_sets"])
    xdotool("key", "ctrl+z")
    state = settle()
    back = state["applied"]["Center"]
    check(max(abs(a - b) for a, b in zip(back, on_at)) < 1e-9 and state["up_to_date"],
          "Ctrl+Z: one undo step takes the whole followed stroke back (Center %s, at O %s)"
          % (back, on_at))
except Exception as error:  # a broken GUI or probe is a failure, not a crash of the driver
    check(False, "driver: %s" % error)
finally:
    session.close()

finish(session, failures, "TestFisheyeRealInput")
