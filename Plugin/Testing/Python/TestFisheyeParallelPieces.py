"""Plugin.MPI.Pieces: the lens on several MPI ranks gives the serial answer, bit for bit.

    pvpython TestFisheyeParallelPieces.py PLUGIN.so WORKDIR [RANKS ...]   (default ranks 2 3)

Writes a 96 x 24 x 72 volume (uint16 "values" and a float32 "density" with NaN and infinities;
anisotropic spacing, non-zero origin) as .vti, which ParaView's XML reader hands out in pieces,
and runs fisheye_parallel_cases.py (every orientation x output mode x profile, lens across the
pieces' boundaries and inside one piece, the three interpolations, SourceCoordinates) with
pvbatch serially and with `mpiexec -n K pvbatch` for each K. For every case:
- the parallel output (the .pvti's pieces put together) has the serial output's extent, point
  count and every array's bytes (NaN included);
- the pieces are the ranks' own: together they cover the output exactly and two pieces share at
  most one plane of points (VTK's structured pieces share their boundary points, so that no cell
  between two pieces is lost); the sum of their points is reported.
- ProbeResult at points near every corner of the slice (in every rank's piece), in the lens and
  off the slice is the serial one (the value there comes from whichever rank holds that voxel).
And the lens defaults and a lens' ProbeResult are those of serial pvbatch on every rank of
mpiexec -n 2 pvbatch and of mpiexec -n 2 pvbatch --symmetric (where ParaView applies no domain
defaults and every rank reads ProbeResult).
Open MPI runs as root and on more ranks than cores here (2-core CI): the environment says so.
"""

import glob
import os
import shutil
import subprocess
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import fisheye_parallel_cases as cases  # noqa: E402
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy  # noqa: E402
from vtkmodules.vtkCommonDataModel import vtkImageData  # noqa: E402
from vtkmodules.vtkIOXML import (vtkXMLImageDataReader, vtkXMLImageDataWriter,  # noqa: E402
                                 vtkXMLPImageDataReader)

plugin, workdir = sys.argv[1:3]
ranks = [int(k) for k in sys.argv[3:]] or [2, 3]
here = os.path.dirname(os.path.abspath(__file__))
script = os.path.join(here, "fisheye_parallel_cases.py")
pvbatch = os.environ.get("FISHEYE_PVBATCH") or shutil.which("pvbatch")
mpiexec = os.environ.get("FISHEYE_MPIEXEC") or shutil.which("mpiexec")
failures = []


def check(condition, message):
    print(("ok:   " if condition else "FAIL: ") + message)
    if not condition:
        failures.append(message)
    return condition


def write_volume(path):
    nx, ny, nz = cases.DIMENSIONS
    z, y, x = np.mgrid[0:nz, 0:ny, 0:nx]
    values = (20000 + 8000 * np.sin(0.21 * x) * np.cos(0.17 * z) + 3000 * np.sin(0.3 * y)
              + (x * 7 + y * 13 + z * 3) % 97).astype(np.uint16)
    density = (np.cos(0.05 * x * y) + 0.01 * z).astype(np.float32)
    density[(x * 31 + y * 17 + z * 7) % 211 == 0] = np.nan
    density[(x * 13 + y * 5 + z * 11) % 307 == 0] = np.inf
    image = vtkImageData()
    image.SetDimensions(nx, ny, nz)
    image.SetOrigin(cases.ORIGIN)
    image.SetSpacing(cases.SPACING)
    for name, array in (("values", values), ("density", density)):
        a = numpy_to_vtk(array.ravel(), deep=1)
        a.SetName(name)
        image.GetPointData().AddArray(a)
    image.GetPointData().SetActiveScalars("values")
    writer = vtkXMLImageDataWriter()
    writer.SetFileName(path)
    writer.SetInputData(image)
    writer.SetDataModeToBinary()  # this platform's expat cannot read appended data back
    if not writer.Write():
        raise RuntimeError("could not write %s" % path)


def run(outdir, nranks, extra=()):
    os.makedirs(outdir, exist_ok=True)
    command = [pvbatch] + list(extra) + [script, plugin, volume, outdir]
    if nranks > 1 or "--symmetric" in extra:
        command = [mpiexec, "-n", str(nranks)] + command
    # Not this process' own MPI environment (pvpython initialises MPI as a singleton).
    env = {key: value for key, value in os.environ.items()
           if not key.startswith(("OMPI_", "PMIX_", "PMI_", "OPAL_", "PRTE_"))}
    env.update(OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
               OMPI_MCA_rmaps_base_oversubscribe="1",
               # Open MPI 5 (trixie) takes the oversubscribe setting from PRRTE.
               PRTE_MCA_rmaps_default_mapping_policy=":oversubscribe")
    if "--defaults-only" in extra:
        command.remove("--defaults-only")
        command.append("--defaults-only")
    done = subprocess.run(command, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                          universal_newlines=True, timeout=900)
    errors = [line for line in done.stdout.splitlines() if "ERR|" in line or "Traceback" in line]
    if not check(done.returncode == 0 and not errors,
                 "%s ran (exit %d)%s" % (" ".join(os.path.basename(c) for c in command[:4]),
                                         done.returncode, "".join("\n  " + e for e in errors[:5]))):
        print(done.stdout[-3000:])


def read(path):
    reader = vtkXMLPImageDataReader()
    reader.SetFileName(path)
    reader.Update()
    return reader.GetOutput()


def arrays(image):
    pd = image.GetPointData()
    return {pd.GetArrayName(i): vtk_to_numpy(pd.GetArray(i)) for i in range(pd.GetNumberOfArrays())}


def piece_extents(pvti):
    extents = []
    for path in sorted(glob.glob(os.path.join(os.path.splitext(pvti)[0], "*.vti"))):
        reader = vtkXMLImageDataReader()
        reader.SetFileName(path)
        reader.Update()
        if reader.GetOutput().GetNumberOfPoints() > 0:
            extents.append(reader.GetOutput().GetExtent())
    return extents


def points(e):
    return max(0, e[1] - e[0] + 1) * max(0, e[3] - e[2] + 1) * max(0, e[5] - e[4] + 1)


def check_pieces(name, nranks, extents, whole):
    covered = np.zeros((whole[5] - whole[4] + 1, whole[3] - whole[2] + 1, whole[1] - whole[0] + 1),
                       dtype=np.int32)
    for e in extents:
        covered[e[4] - whole[4]:e[5] - whole[4] + 1, e[2] - whole[2]:e[3] - whole[2] + 1,
                e[0] - whole[0]:e[1] - whole[0] + 1] += 1
    thin = True
    for i in range(len(extents)):
        for j in range(i + 1, len(extents)):
            a, b = extents[i], extents[j]
            overlap = [min(a[2 * k + 1], b[2 * k + 1]) - max(a[2 * k], b[2 * k]) + 1
                       for k in range(3)]
            if min(overlap) > 0 and sorted(overlap)[0] > 1:
                thin = False
    return (covered.min() >= 1 and thin and len(extents) <= nranks,
            sum(points(e) for e in extents))


volume = os.path.join(workdir, "volume.vti")
os.makedirs(workdir, exist_ok=True)
write_volume(volume)
serial_dir = os.path.join(workdir, "serial")
run(serial_dir, 1)
written = {}
for k in ranks:
    run(os.path.join(workdir, "n%d" % k), k)
for name, properties in cases.cases():
    serial_path = os.path.join(serial_dir, name + ".pvti")
    serial = read(serial_path)
    reference = arrays(serial)
    if not check(serial.GetNumberOfPoints() > 0, "%s: serial output" % name):
        continue
    for k in ranks:
        path = os.path.join(workdir, "n%d" % k, name + ".pvti")
        parallel = read(path)
        got = arrays(parallel)
        same = (parallel.GetExtent() == serial.GetExtent() and
                parallel.GetNumberOfPoints() == serial.GetNumberOfPoints() and
                sorted(got) == sorted(reference) and
                all(got[a].dtype == reference[a].dtype and
                    got[a].tobytes() == reference[a].tobytes() for a in reference))
        differ = {a: int(np.count_nonzero(got[a].view(np.uint8) != reference[a].view(np.uint8)))
                  for a in reference if a in got and got[a].shape == reference[a].shape}
        check(same, "%s, %d ranks: the serial bytes (%d points, arrays %s)%s"
              % (name, k, serial.GetNumberOfPoints(), ", ".join(sorted(reference)),
                 "" if same else " differ: %r extent %r" % (differ, parallel.GetExtent())))
        ok, total = check_pieces(name, k, piece_extents(path), serial.GetExtent())
        written[(name, k)] = total
        check(ok, "%s, %d ranks: pieces cover the output once, sharing at most one plane "
              "(%d points written for %d)" % (name, k, total, serial.GetNumberOfPoints()))



def probes(path):
    """{(case, probe): ProbeResult line} of a probes-RANK.txt."""
    with open(path) as handle:
        return dict(line.rstrip("\n").split(": ", 1) for line in handle)


serial_probes = probes(os.path.join(serial_dir, "probes-0.txt"))
on_slice = [r for r in serial_probes.values() if r.startswith("[1.0,")]
check(len(serial_probes) == len(cases.cases()) * len(cases.PROBES) and
      len(on_slice) > 0.7 * len(serial_probes) and all("nan" not in r for r in on_slice),
      "serial: %d probes, %d on the slice, each with a value"
      % (len(serial_probes), len(on_slice)))
for k in ranks:
    got = probes(os.path.join(workdir, "n%d" % k, "probes-0.txt"))
    wrong = [key for key in serial_probes if got.get(key) != serial_probes[key]]
    check(len(got) == len(serial_probes) and not wrong,
          "%d ranks: ProbeResult of all %d probes is the serial one%s"
          % (k, len(serial_probes), "" if not wrong else " (%d differ, e.g. %s: %s vs serial %s)"
             % (len(wrong), wrong[0], got.get(wrong[0]), serial_probes[wrong[0]])))

# The defaults and probes every rank sees, plain and --symmetric.
run(os.path.join(workdir, "defaults-n2"), 2, ["--defaults-only"])
run(os.path.join(workdir, "defaults-symmetric"), 2, ["--symmetric", "--defaults-only"])
expected = open(os.path.join(serial_dir, "defaults-0.txt")).read()
for d in ("defaults-n2", "defaults-symmetric"):
    files = sorted(glob.glob(os.path.join(workdir, d, "defaults-*.txt")))
    seen = [open(f).read() for f in files]
    check(len(files) == (1 if d == "defaults-n2" else 2) and all(s == expected for s in seen),
          "%s: the lens defaults of serial pvbatch on every rank (%s vs %r)"
          % (d, expected.strip(), [s.strip() for s in seen]))
    files = sorted(glob.glob(os.path.join(workdir, d, "probes-*.txt")))
    seen = [probes(f) for f in files]
    same = [len(p) == len(cases.PROBES) and all(serial_probes.get(key) == r for key, r in p.items())
            for p in seen]
    check(len(files) == (1 if d == "defaults-n2" else 2) and all(same),
          "%s: every rank's ProbeResult is the serial one (%s)" % (d, same))

print("points written (sum over pieces) for the 2-rank XY slice cases: %s"
      % sorted({v for (n, k), v in written.items() if k == 2 and n.startswith("XY-Slice-")}))
if failures:
    print("%d check(s) failed" % len(failures))
    sys.exit(1)
print("all checks passed")
