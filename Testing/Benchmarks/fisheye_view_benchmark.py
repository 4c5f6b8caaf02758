"""fisheye_view_benchmark: a lens move as the user sees it in ParaView (issue 10, "Fluid").

Run with pvpython under an X server (Xvfb: Mesa llvmpipe), in one process:

    xvfb-run -a -s "-screen 0 1280x1024x24" pvpython --dr fisheye_view_benchmark.py \
        --plugin BUILD/lib/paraview-5.11/plugins/FisheyeLens/FisheyeLens.so [options]

Render View (1024 x 1024 by default), Slice representation, the XZ slice (y index 1) of an
N x 3 x N volume, for each size N and type (uint16, float32); ms per step, median of --moves
(timed in --rounds interleaved rounds, each after one warm-up step):
  slice     ParaView's own slice change: the volume shown as Slice (XZ Plane), its Slice
            property changed (0, 1, 2, 1, ...) + Render;
  camera    camera-only re-render: the lens output shown, the camera panned by half a pixel;
  lens      a lens move: FisheyeSliceFilter's Center changed by a few pixels + Render, for each
            lens Profile of --profiles (Thesis TPS, Linear, Gaussian, Sarkar-Brown; Magnification
            --magnification), each its own filter and Slice representation;
  update    the same move with UpdatePipeline() only (no Render; the view renders untimed
            between moves), to tell the pipeline's share from the rendering's;
and the ratios lens / slice, lens / camera and (radial profiles) Thesis TPS lens / lens. The
Orthographic Slice View (OutputMode "Slice in Volume", a --osv-size volume): a lens move + Render
per profile against the view's own SlicePosition change + Render. Memory: RSS growth over
--memory-moves lens moves + Render (Render View, a --memory-size slice, --memory-profile).

Prints Markdown tables on stdout and "RESULT: OK" last when every step produced the expected
output (the lens output's extent and scalars); there are no timing assertions.
"""

import argparse
import os
import platform
import statistics
import sys
import time

import numpy as np
from paraview import simple
from paraview import servermanager
from vtkmodules.util.numpy_support import numpy_to_vtk
from vtkmodules.vtkCommonDataModel import vtkImageData

_failures = []
STEPS = ("slice", "camera", "lens", "update")
PROFILES = ("Thesis TPS", "Linear", "Gaussian", "Sarkar-Brown")


def check(condition, message):
    if not condition:
        print("FAILED: " + message)
        _failures.append(message)
    return condition


def log(message):
    print(message, file=sys.stderr, flush=True)


def rss_mib():
    with open("/proc/self/status") as handle:
        for line in handle:
            if line.startswith("VmRSS:"):
                return int(line.split()[1]) / 1024.0
    return float("nan")


def make_volume(nx, ny, nz, dtype, spacing=1.0):
    """A smooth, deterministic CT-like volume (grey levels 2000-34000) as vtkImageData."""
    x = np.arange(nx, dtype=np.float32)
    z = np.arange(nz, dtype=np.float32)
    rows = []
    for j in range(ny):
        fx = np.sin(x * (0.031 + 0.002 * j))[np.newaxis, :]
        fz = np.cos(z * 0.047)[:, np.newaxis]
        plane = 18000.0 + 9000.0 * fx * fz + 5000.0 * np.sin((x[np.newaxis, :] + 2 * z[:, np.newaxis]) * 0.0113)
        rows.append(plane)  # [z, x]
    data = np.stack(rows, axis=1)  # [z, y, x]: x fastest, as VTK stores points
    data = data.astype(np.uint16) if dtype == "uint16" else data.astype(np.float32)
    image = vtkImageData()
    image.SetDimensions(nx, ny, nz)
    image.SetSpacing(spacing, spacing, spacing)
    image.SetOrigin(0.0, 0.0, 0.0)
    array = numpy_to_vtk(data.reshape(-1), deep=1)
    array.SetName("ImageScalars")
    image.GetPointData().SetScalars(array)
    return image


def producer(image):
    source = simple.PVTrivialProducer()
    source.GetClientSideObject().SetOutput(image)
    source.UpdatePipeline()
    return source


def median_ms(samples):
    return 1000.0 * statistics.median(samples) if samples else float("nan")


def lens_offsets(moves):
    """Triangle wave of (3, 2) px steps up to (30, 20) px from the centre."""
    offsets = []
    for k in range(moves):
        t = k % 20
        t = t if t <= 10 else 20 - t
        offsets.append((3.0 * t, 2.0 * t))
    return offsets



def lens_mover(view, center, offsets):
    """lens -> step(k): move that lens' Center by the k-th offset and render the view."""
    def lens_step_of(lens):
        def lens_step(k):
            du, dv = offsets[k % len(offsets)]
            lens.Center = [center[0] + du, center[1], center[2] + dv]
            simple.Render(view)
        return lens_step
    return lens_step_of

def set_camera_xz(view, center, half_height):
    simple.Render(view)
    camera = view.GetActiveCamera()
    camera.SetFocalPoint(center[0], center[1], center[2])
    camera.SetPosition(center[0], center[1] - 10000.0, center[2])
    camera.SetViewUp(0.0, 0.0, 1.0)
    view.CameraParallelProjection = 1
    view.CameraParallelScale = half_height
    simple.Render(view)


def color_fixed(display, view, array="ImageScalars"):
    simple.ColorBy(display, ("POINTS", array))
    lut = simple.GetColorTransferFunction(array)
    lut.ApplyPreset("Grayscale", True)
    lut.AutomaticRescaleRangeMode = "Never"
    lut.RescaleTransferFunction(2000.0, 34000.0)
    display.SetScalarBarVisibility(view, False)


def lens_output_ok(lens, extent, label):
    image = lens.GetClientSideObject().GetOutputDataObject(0)
    scalars = image.GetPointData().GetScalars() if image else None
    return check(image is not None and list(image.GetExtent()) == list(extent) and
                 scalars is not None and scalars.GetNumberOfTuples() == image.GetNumberOfPoints(),
                 "%s: lens output extent %s (expected %s)" %
                 (label, image.GetExtent() if image else None, extent))


def set_profile(lens, profile, magnification):
    """Profile and Magnification of a lens, checked on the filter itself (the plugin's classes
    are not Python-wrapped: its PrintSelf)."""
    lens.Profile = profile
    lens.Magnification = magnification
    lens.UpdatePipeline()
    printed = str(lens.GetClientSideObject())
    check("Profile: %s\n" % profile in printed and
          "Magnification: %g\n" % magnification in printed and
          ", %s (for the probe)" % profile in printed,  # the profile the last update warped with
          "lens Profile %r / Magnification %g not applied to the filter" % (profile, magnification))


def show_lens(FisheyeSliceFilter, volume, view, center, profile="Thesis TPS", magnification=2.0):
    """The lens on the middle XZ slice (index 1) of an N x 3 x N volume, shown as Slice."""
    lens = FisheyeSliceFilter(Input=volume, SliceOrientation="XZ")
    lens.SliceIndex = 1
    lens.Center = center
    set_profile(lens, profile, magnification)
    display = simple.Show(lens, view)
    display.SetRepresentationType("Slice")
    color_fixed(display, view)
    return lens


def time_interleaved(steps, moves, rounds, prepare, after_step=None, after_round=None):
    """Seconds per step for each (key, step(k)) of steps, timed in rounds that interleave the
    steps (so that a change of machine load hits every step alike): per round, prepare(key),
    one untimed warm-up step, then about moves / rounds timed steps; after_step(key) runs untimed
    after each step, after_round(r) at the end of each round. Returns {key: [seconds, ...]}."""
    samples = {key: [] for key, _ in steps}
    counters = {key: 0 for key, _ in steps}
    per_round = [moves // rounds + (1 if r < moves % rounds else 0) for r in range(rounds)]
    for r in range(rounds):
        for key, step in steps:
            prepare(key)
            for j in range(1 + per_round[r]):
                k = counters[key]
                counters[key] += 1
                t0 = time.perf_counter()
                step(k)
                if j > 0:
                    samples[key].append(time.perf_counter() - t0)
                if after_step:
                    after_step(key)
        if after_round:
            after_round(r)
    return samples


def render_view_case(view, n, dtype, moves, rounds, FisheyeSliceFilter, steps=STEPS,
                     profiles=("Thesis TPS",), magnification=2.0):
    """One size and type in the Render View: dict of medians (ms; NaN for steps not run), keys
    "slice", "camera" and ("lens", profile), ("update", profile) for each profile.

    The steps are timed in `rounds` interleaved rounds (slice change, camera, then per profile a
    lens move and a lens update, then again), each with one untimed warm-up step, so that a
    change of the machine's load during the run weighs on every column alike. Each profile has
    its own filter and representation (as a user would switch between two lenses shown)."""
    log("render view: %d x 3 x %d %s" % (n, n, dtype))
    volume = producer(make_volume(n, 3, n, dtype))
    center = [0.5 * (n - 1), 1.0, 0.5 * (n - 1)]
    extent = [0, n - 1, 1, 1, 0, n - 1]

    # The volume shown as Slice (ParaView's own slice change) and each lens shown as Slice; one
    # of them is visible at a time.
    shown = simple.Show(volume, view)
    shown.SetRepresentationType("Slice")
    shown.SliceMode = "XZ Plane"
    shown.Slice = 1
    color_fixed(shown, view)
    lenses = {}
    for profile in profiles:
        lenses[profile] = show_lens(FisheyeSliceFilter, volume, view, center, profile,
                                    magnification)
        simple.Hide(lenses[profile], view)
    set_camera_xz(view, center, 0.5 * n)
    camera = view.GetActiveCamera()
    half_pixel = 0.5 * (2.0 * view.CameraParallelScale) / view.ViewSize[1]

    def slice_step(k):
        shown.Slice = (0, 1, 2, 1)[k % 4]
        simple.Render(view)

    def camera_step(k):
        dx = half_pixel if k % 2 == 0 else -half_pixel
        fp = camera.GetFocalPoint()
        pos = camera.GetPosition()
        camera.SetFocalPoint(fp[0] + dx, fp[1], fp[2])
        camera.SetPosition(pos[0] + dx, pos[1], pos[2])
        simple.Render(view)

    offsets = lens_offsets(moves + rounds)
    lens_step_of = lens_mover(view, center, offsets)

    def update_step_of(lens):
        def update_step(k):
            du, dv = offsets[k % len(offsets)]
            lens.Center = [center[0] + du, center[1], center[2] + dv]
            lens.UpdatePipeline()
        return update_step

    def lens_of(key):
        """The lens a step shows: its own profile's, or (camera) the first profile's."""
        return lenses[key[1]] if isinstance(key, tuple) else lenses[profiles[0]]

    def prepare(key):
        on_volume = key == "slice"
        simple.Show(volume, view) if on_volume else simple.Hide(volume, view)
        visible = None if on_volume else lens_of(key)
        for lens in lenses.values():
            simple.Show(lens, view) if lens is visible else simple.Hide(lens, view)
        simple.Render(view)

    def after_step(key):
        if isinstance(key, tuple) and key[0] == "update":
            simple.Render(view)  # untimed: the view follows, as it would

    def after_round(r):
        if "lens" in steps or "update" in steps:
            for profile, lens in lenses.items():
                lens_output_ok(lens, extent, "%d %s %s round %d" % (n, dtype, profile, r))

    chosen = [(key, step) for key, step in (("slice", slice_step), ("camera", camera_step))
              if key in steps]
    for profile in profiles:
        if "lens" in steps:
            chosen.append((("lens", profile), lens_step_of(lenses[profile])))
        if "update" in steps:
            chosen.append((("update", profile), update_step_of(lenses[profile])))
    samples = time_interleaved(chosen, moves, rounds, prepare, after_step, after_round)

    for lens in lenses.values():
        simple.Delete(lens)
    simple.Delete(volume)
    result = {key: median_ms(samples.get(key, [])) for key in ("slice", "camera")}
    for profile in profiles:
        for key in ("lens", "update"):
            result[(key, profile)] = median_ms(samples.get((key, profile), []))
    return result


def osv_case(size, moves, rounds, FisheyeSliceFilter, profiles=("Thesis TPS",), magnification=2.0):
    """The Orthographic Slice View: lens move (per profile, its own filter) vs the view's own
    SlicePosition change (in interleaved rounds, as render_view_case). Keys "slice" and
    ("lens", profile)."""
    nx, ny, nz = size
    log("orthographic slice view: %d x %d x %d uint16" % (nx, ny, nz))
    view = simple.CreateView("OrthographicSliceView")
    view.ViewSize = [1024, 1024]
    volume = producer(make_volume(nx, ny, nz, "uint16"))
    j = ny // 2
    center = [0.5 * (nx - 1), float(j), 0.5 * (nz - 1)]
    extent = [0, nx - 1, 0, ny - 1, 0, nz - 1]

    shown = simple.Show(volume, view)
    color_fixed(shown, view)
    lenses = {}
    for profile in profiles:
        lens = FisheyeSliceFilter(Input=volume, SliceOrientation="XZ",
                                  OutputMode="Slice in Volume")
        lens.SliceIndex = j
        lens.Center = center
        set_profile(lens, profile, magnification)
        display = simple.Show(lens, view)
        color_fixed(display, view)
        simple.Hide(lens, view)
        lenses[profile] = lens
    view.SlicePosition = center
    simple.Render(view)
    offsets = lens_offsets(moves + rounds)

    def slice_step(k):
        view.SlicePosition = [center[0], float(j + (0, 1, 0, -1)[k % 4]), center[2]]
        simple.Render(view)

    lens_step_of = lens_mover(view, center, offsets)

    def prepare(key):
        simple.Show(volume, view) if key == "slice" else simple.Hide(volume, view)
        for profile, lens in lenses.items():
            visible = isinstance(key, tuple) and key[1] == profile
            simple.Show(lens, view) if visible else simple.Hide(lens, view)
        view.SlicePosition = center
        simple.Render(view)

    def after_round(r):
        for profile, lens in lenses.items():
            lens_output_ok(lens, extent, "osv %s round %d" % (profile, r))

    steps = [("slice", slice_step)] + [(("lens", profile), lens_step_of(lenses[profile]))
                                       for profile in profiles]
    samples = time_interleaved(steps, moves, rounds, prepare, after_round=after_round)
    for lens in lenses.values():
        simple.Delete(lens)
    simple.Delete(volume)
    simple.Delete(view)
    return {key: median_ms(value) for key, value in samples.items()}


def memory_case(view, n, moves, FisheyeSliceFilter, profile="Thesis TPS", magnification=2.0):
    """RSS before and after `moves` lens moves + Render (after 100 warm-up moves)."""
    log("memory: %d lens moves at %d x 3 x %d uint16 (%s)" % (moves, n, n, profile))
    volume = producer(make_volume(n, 3, n, "uint16"))
    center = [0.5 * (n - 1), 1.0, 0.5 * (n - 1)]
    lens = show_lens(FisheyeSliceFilter, volume, view, center, profile, magnification)
    set_camera_xz(view, center, 0.5 * n)
    offsets = lens_offsets(20)
    warmup = min(100, moves)
    for k in range(warmup):
        du, dv = offsets[k % 20]
        lens.Center = [center[0] + du, center[1], center[2] + dv]
        simple.Render(view)
    before = rss_mib()
    t0 = time.perf_counter()
    for k in range(moves):
        du, dv = offsets[k % 20]
        lens.Center = [center[0] + du, center[1], center[2] + dv]
        simple.Render(view)
    seconds = time.perf_counter() - t0
    after = rss_mib()
    lens_output_ok(lens, [0, n - 1, 1, 1, 0, n - 1], "memory")
    simple.Delete(lens)
    simple.Delete(volume)
    return {"before": before, "after": after, "moves": moves, "ms": 1000.0 * seconds / max(1, moves),
            "profile": profile}


def parse_list(text, kind=str):
    return [kind(item) for item in text.split(",") if item]


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--plugin", required=True, help="path of FisheyeLens.so")
    parser.add_argument("--sizes", default="1024,2048,4096", help="slice sizes N (N x 3 x N)")
    parser.add_argument("--types", default="uint16,float32", help="uint16,float32")
    parser.add_argument("--moves", type=int, default=20, help="timed steps per measurement")
    parser.add_argument("--rounds", type=int, default=4,
                        help="interleaved rounds the Render View steps are split into")
    parser.add_argument("--view-size", type=int, default=1024, help="Render View side (px)")
    parser.add_argument("--osv-size", default="256,40,256", help="OSV volume (nx,ny,nz)")
    parser.add_argument("--no-osv", action="store_true", help="skip the Orthographic Slice View")
    parser.add_argument("--memory-moves", type=int, default=10000, help="lens moves for RSS")
    parser.add_argument("--memory-size", type=int, default=512, help="slice size N for RSS")
    parser.add_argument("--no-memory", action="store_true", help="skip the RSS measurement")
    parser.add_argument("--steps", default=",".join(STEPS),
                        help="Render View steps to time (for profiling one): " + ",".join(STEPS))
    parser.add_argument("--profiles", default=",".join(PROFILES),
                        help="lens profiles to time (comma-separated): " + ", ".join(PROFILES))
    parser.add_argument("--magnification", type=float, default=2.0,
                        help="Magnification of the radial profiles (default 2)")
    parser.add_argument("--memory-profile", default="Thesis TPS",
                        help="lens profile of the RSS measurement")
    parser.add_argument("--smoke", action="store_true",
                        help="tiny sizes, 3 moves, 50 memory moves (what ctest runs)")
    args = parser.parse_args(argv)
    profiles = parse_list(args.profiles)
    for profile in profiles + [args.memory_profile]:
        if profile not in PROFILES:
            parser.error("unknown profile %r (%s)" % (profile, ", ".join(PROFILES)))
    if args.smoke:
        args.sizes, args.moves, args.rounds, args.osv_size = "64", 3, 1, "32,8,32"
        args.memory_moves, args.memory_size = 50, 64

    if not hasattr(simple, "FisheyeSliceFilter"):
        simple.LoadPlugin(args.plugin, remote=False, ns=vars(simple))
    FisheyeSliceFilter = simple.FisheyeSliceFilter

    load = os.getloadavg()
    cpu = platform.processor() or platform.machine()
    try:
        with open("/proc/cpuinfo") as handle:
            cpu = next(l.split(":", 1)[1].strip() for l in handle if l.startswith("model name"))
    except (OSError, StopIteration):
        pass
    print("# fisheye_view_benchmark")
    print("")
    print("ParaView %s.%s, %s, %d cores, load average %.2f %.2f %.2f at start; Render View %d x %d"
          % (servermanager.vtkSMProxyManager.GetVersionMajor(),
             servermanager.vtkSMProxyManager.GetVersionMinor(), cpu, os.cpu_count(),
             load[0], load[1], load[2], args.view_size, args.view_size))
    print("")

    view = simple.CreateView("RenderView")
    view.ViewSize = [args.view_size, args.view_size]
    view.OrientationAxesVisibility = 0
    view.InteractionMode = "2D"

    rows = []
    for dtype in parse_list(args.types):
        for n in parse_list(args.sizes, int):
            rows.append((dtype, n, render_view_case(view, n, dtype, args.moves, args.rounds,
                                                    FisheyeSliceFilter, parse_list(args.steps),
                                                    profiles, args.magnification)))
    print("ms per step, median of %d in %d interleaved rounds (Render View, Slice representation, "
          "XZ slice of N x 3 x N; radial profiles at Magnification %g; TPS / lens = the Thesis "
          "TPS lens move over this profile's):" % (args.moves, args.rounds, args.magnification))
    print("")
    print("| type | N | profile | slice change | camera only | lens move | lens update only | "
          "lens / slice | lens / camera | TPS / lens |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for dtype, n, r in rows:
        for profile in profiles:
            lens, update = r[("lens", profile)], r[("update", profile)]
            tps = r.get(("lens", "Thesis TPS"), float("nan"))
            print("| %s | %d² | %s | %.1f | %.1f | %.1f | %.1f | %.2f | %.2f | %s |" %
                  (dtype, n, profile, r["slice"], r["camera"], lens, update, lens / r["slice"],
                   lens / r["camera"],
                   "%.2f" % (tps / lens) if profile != "Thesis TPS" and tps == tps else "-"))
    print("")

    if not args.no_osv:
        size = parse_list(args.osv_size, int)
        r = osv_case(size, args.moves, args.rounds, FisheyeSliceFilter, profiles,
                     args.magnification)
        print("Orthographic Slice View (uint16 %d x %d x %d, lens OutputMode Slice in Volume), "
              "ms, median of %d in %d interleaved rounds:" % (size[0], size[1], size[2], args.moves,
                                                        args.rounds))
        print("")
        print("| profile | slice-position change | lens move | lens / slice |")
        print("|---|---|---|---|")
        for profile in profiles:
            lens = r[("lens", profile)]
            print("| %s | %.1f | %.1f | %.2f |" % (profile, r["slice"], lens, lens / r["slice"]))
        print("")

    if not args.no_memory:
        r = memory_case(view, args.memory_size, args.memory_moves, FisheyeSliceFilter,
                        args.memory_profile, args.magnification)
        print("Memory (Render View, uint16 %d², %s lens move + Render): RSS %.1f MiB after 100 "
              "warm-up moves, %.1f MiB after %d more (%+.1f MiB, %+.0f bytes per move; "
              "%.1f ms per move)" % (args.memory_size, r["profile"], r["before"], r["after"],
                                     r["moves"], r["after"] - r["before"],
                                     (r["after"] - r["before"]) * 1048576.0 / max(1, r["moves"]),
                                     r["ms"]))
        print("")

    load = os.getloadavg()
    print("load average %.2f %.2f %.2f at end" % load)
    print("RESULT: %s" % ("OK" if not _failures else "FAILED"))
    return 0 if not _failures else 1


if __name__ == "__main__":
    status = main()
    simple.Disconnect()  # sys.exit() with live render windows dies in an X error under Xvfb
    sys.exit(status)
