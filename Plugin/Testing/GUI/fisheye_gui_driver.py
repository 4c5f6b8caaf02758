"""Shared driver of the real-input GUI tests (TestFisheyeRealInput.py and
TestFisheyeProfilesRealInput.py): starts the main job's GUI scene with the probe
(fisheye_gui_probe.py) on the display in $DISPLAY, asks the probe for the GUI's state, sends real
X input with xdotool and maps between screen and view positions.
"""
import json
import os
import sys
import shutil
import subprocess
import time

HERE = os.path.dirname(os.path.abspath(__file__))


def xdotool(*args):
    return subprocess.run(["xdotool"] + [str(a) for a in args], check=True,
                          capture_output=True, text=True).stdout


class Session:
    """One ParaView GUI with the main job's scene on `phantom` and the probe."""

    def __init__(self, paraview, plugin_dir, phantom, scripts_dir, work):
        self.work = work
        self.probe_dir = os.path.join(work, "probe")
        shutil.rmtree(work, ignore_errors=True)
        os.makedirs(self.probe_dir)
        # Fresh user settings with the welcome dialog off (its modal window would take the input).
        config = os.path.join(work, "config")
        os.makedirs(os.path.join(config, "ParaView"))
        # pqSettings' file is ParaView<full version>.ini ("paraview version 5.11.0").
        version = subprocess.run([paraview, "--version"], capture_output=True, text=True,
                                 env=dict(os.environ, QT_QPA_PLATFORM="offscreen")
                                 ).stdout.split()[-1]
        with open(os.path.join(config, "ParaView", "ParaView%s.ini" % version), "w") as handle:
            handle.write("[General]\nGeneralSettings.ShowWelcomeDialog=0\n")
        env = dict(os.environ, XDG_CONFIG_HOME=config, HOME=work, PV_PLUGIN_PATH=plugin_dir,
                   PYTHONPATH=scripts_dir + os.pathsep + HERE,
                   FISHEYE_PLUGIN=os.path.join(plugin_dir, "FisheyeLens.so"),
                   FISHEYE_DATA=phantom, FISHEYE_PROBE_DIR=self.probe_dir)
        self.log_path = os.path.join(work, "paraview.log")
        self.log = open(self.log_path, "w")
        self.gui = subprocess.Popen(
            [paraview, "--script=" + os.path.join(HERE, "fisheye_gui_probe.py")],
            env=env, stdout=self.log, stderr=subprocess.STDOUT)

    def ask(self, command="state", timeout=60.0):
        """The probe's JSON reply to a command (see fisheye_gui_probe.py)."""
        reply_path = os.path.join(self.probe_dir, "reply")
        if os.path.exists(reply_path):
            os.remove(reply_path)
        with open(os.path.join(self.probe_dir, "command"), "w") as handle:
            handle.write(command)
        end = time.time() + timeout
        while time.time() < end:
            if os.path.exists(reply_path):
                with open(reply_path) as handle:
                    reply = json.load(handle)
                if "error" in reply:
                    raise RuntimeError("probe: " + reply["error"])
                return reply
            if self.gui.poll() is not None:
                raise RuntimeError("ParaView exited (%s)" % self.gui.returncode)
            time.sleep(0.05)
        raise RuntimeError("probe did not answer")

    def settle(self, command="state"):
        """Waits until ParaView has handled the input (the probe answers between events)."""
        time.sleep(0.3)
        return self.ask(command)

    def place_window(self):
        """Main window at (0, 0), 1200 x 900; returns the state with the view's placement."""
        state = self.ask(timeout=120.0)  # the scene is built and the event loop runs
        window = xdotool("search", "--onlyvisible", "--name", "^ParaView 5").split()[0]
        xdotool("windowmove", window, 0, 0)
        xdotool("windowsize", window, 1200, 900)
        time.sleep(1.0)
        # Where the view is on the screen: move the mouse into the middle of the window and read
        # the event position the view's interactor saw (VTK's y axis points up).
        xdotool("mousemove", 700, 450)
        xdotool("mousemove", 701, 451)
        state = self.settle()
        ex, ey = state["event_position"]
        self.height = state["view_size"][1]
        self.left, self.top = 701 - ex, 451 - (self.height - 1 - ey)
        self.px = state["world_per_pixel"]
        # The camera is centred on the lens (the main job's 2D view of the XZ slice).
        self.centre_px = (state["view_size"][0] / 2.0, state["view_size"][1] / 2.0)
        self.centre_world = state["applied"]["Center"]
        return state

    def to_screen(self, world_u, world_v):
        """Screen position of an in-plane point (x, z) of the XZ slice (camera along +y)."""
        cx, _, cz = self.centre_world
        cex, cey = self.centre_px
        return (int(round(self.left + cex + (world_u - cx) / self.px)),
                int(round(self.top + (self.height - 1 - cey) - (world_v - cz) / self.px)))

    def to_world(self, sx, sy):
        """The in-plane point (x, z) under a screen position (inverse of to_screen)."""
        cx, _, cz = self.centre_world
        cex, cey = self.centre_px
        return (cx + (sx - self.left - cex) * self.px,
                cz - (sy - self.top - (self.height - 1 - cey)) * self.px)

    def close(self):
        self.gui.terminate()
        try:
            self.gui.wait(timeout=20)
        except subprocess.TimeoutExpired:
            self.gui.kill()
        self.log.close()

    def tail_of_log(self, characters=4000):
        with open(self.log_path) as handle:
            return handle.read()[-characters:]


def finish(session, failures, name):
    """Ends a test: ParaView's output on failure, the count, exit status 1 if anything failed."""
    if failures:
        print("--- ParaView's output:")
        print(session.tail_of_log())
    print("%s: %d failure(s)" % (name, len(failures)))
    sys.exit(1 if failures else 0)
