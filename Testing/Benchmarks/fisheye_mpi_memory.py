"""fisheye_mpi_memory: what each MPI rank holds with the lens on a large volume (issue 12).

    /usr/bin/python3 fisheye_mpi_memory.py \
        --plugin BUILD/lib/paraview-5.11/plugins/FisheyeLens/FisheyeLens.so [--workdir DIR]
        [--size 1024,512,512] [--ranks 1,2,4] [--launch symmetric,plain] [--cases LIST]
        [--keep] [--json FILE] [--smoke]
    /usr/bin/python3 fisheye_mpi_memory.py --from-json FILE     (the tables of a saved run)

(pvpython runs it too: the MPI environment of the driver is not passed on to mpiexec.)

The driver writes a uint16 volume (1024 x 512 x 512 = 512 MiB by default) slab by slab, as a
binary (inline base64, uncompressed, UInt64 header) .vti, which ParaView's XML reader can read
in sub-extents (this platform's expat cannot read appended .vti back), and the same voxels as a
MetaImage .mhd + .raw (vtkMetaImageReader cannot produce sub-extents). It never holds more than
a few slices. Then for every rank count K it runs `pvbatch` (K = 1) or `mpiexec -n K pvbatch`,
one process group per case, with this script as the pvbatch script (--worker):

  none        the reader proxy only (its information: ParaView parses the XML), no update;
  reader      the reader's own piece (reader.UpdatePipeline(): piece `rank` of K);
  slice-xy-*  FisheyeSliceFilter on the reader, Slice mode, XY slice;
  slice-xz-*  the same, XZ slice;
  volume-xy-* Volume mode, XY (every slice along z warped);
  mhd-*       the same on the .mhd (MetaImageReader: it cannot produce sub-extents);
  raw-*       the same on the .mhd's .raw opened with ParaView's Image Reader (raw binary,
              the dimensions given: vtkImageReader, which produces sub-extents);
  * = tps (Thesis TPS) or linear (a radial profile: it reaches R).

The lens is centred at index (0.45, 0.45, 0.45) of the volume (off the middle, where the
extent translator cuts the pieces, so that the disc crosses piece boundaries and the pixels
across a boundary sample the other side), R = 120 px, Ri = 80 px, magnification 2, linear
interpolation. Each rank creates the pipeline, calls UpdatePipeline() on the lens and reports
(one `FISHEYE-MEM {json}` line): its output piece, the extent the lens received as input,
every execution of the reader (extent, RSS), RSS after start-up and the peak RSS (VmHWM of
/proc/self/status at the end; the peak is reset with /proc/self/clear_refs after start-up where
the kernel allows, so that it is the pipeline's peak over a common base), and checks that what
it read are the generator's voxels and that its output piece is not empty.

Launches:
  symmetric   `mpiexec -n K pvbatch --symmetric`: every rank runs the script and reports.
  plain       `mpiexec -n K pvbatch` (ParaView's usual batch mode: only rank 0 runs Python, the
              others execute the pipeline on its orders): rank 0 reports, then waits while the
              driver reads every rank's VmHWM from /proc/PID/status (the ranks' whole life, no
              reset).

Prints Markdown tables (mode x profile x ranks: per rank the output piece, the input extent,
MiB of input, peak RSS, against the baselines and the whole volume) and `RESULT: OK` when every
run succeeded and every check held. Deletes the volume files at the end unless --keep.
"""

import argparse
import base64
import json
import os
import shutil
import subprocess
import sys
import threading
import time

TAG = "FISHEYE-MEM "
# The generator's voxel value: a smooth CT-like pattern plus a fine hash, the same formula in
# the generator and in the ranks' checks (numpy float64, the same operation order).
SPACING = (0.5, 0.5, 0.5)
ORIGIN = (0.0, 0.0, 0.0)
CENTER_FRACTION = 0.45
RADIUS_PX = 120.0
INNER_RADIUS_PX = 80.0

LENS_CASES = {
    # name: (file kind, output mode, orientation, profile)
    "slice-xy-tps": ("vti", "Slice", "XY", "Thesis TPS"),
    "slice-xy-linear": ("vti", "Slice", "XY", "Linear"),
    "slice-xz-tps": ("vti", "Slice", "XZ", "Thesis TPS"),
    "slice-xz-linear": ("vti", "Slice", "XZ", "Linear"),
    "volume-xy-tps": ("vti", "Volume", "XY", "Thesis TPS"),
    "volume-xy-linear": ("vti", "Volume", "XY", "Linear"),
    "volume-xz-linear": ("vti", "Volume", "XZ", "Linear"),
    "mhd-slice-xy-linear": ("mhd", "Slice", "XY", "Linear"),
    "mhd-volume-xy-linear": ("mhd", "Volume", "XY", "Linear"),
    "raw-slice-xy-linear": ("raw", "Slice", "XY", "Linear"),
    "raw-volume-xy-linear": ("raw", "Volume", "XY", "Linear"),
}
BASELINE_CASES = {"none": "vti", "reader": "vti", "mhd-none": "mhd", "mhd-reader": "mhd"}
DEFAULT_CASES = tuple(BASELINE_CASES) + tuple(LENS_CASES)


def voxel_values(np, x, y, z):
    """The generator's uint16 values at integer index arrays x, y, z (broadcast)."""
    v = (20000.0 + 8000.0 * np.sin(0.021 * x) * np.cos(0.017 * z) + 3000.0 * np.sin(0.03 * y)
         + ((7 * x + 13 * y + 3 * z) % 97))
    return v.astype(np.uint16)


def status_kib(field, pid="self"):
    with open("/proc/%s/status" % pid) as handle:
        for line in handle:
            if line.startswith(field + ":"):
                return int(line.split()[1])
    return -1


def mib(kib):
    return kib / 1024.0


def points(e):
    return max(0, e[1] - e[0] + 1) * max(0, e[3] - e[2] + 1) * max(0, e[5] - e[4] + 1)


def extent_str(e):
    return "%d-%d, %d-%d, %d-%d" % tuple(e)


def lens_geometry(dims):
    """Centre (world), slice indices, R and Ri (world) of the lens for a volume of dims."""
    idx = [int(round(CENTER_FRACTION * (n - 1))) for n in dims]
    center = [ORIGIN[a] + idx[a] * SPACING[a] for a in range(3)]
    return center, idx, RADIUS_PX * SPACING[0], INNER_RADIUS_PX * SPACING[0]


# ---------------------------------------------------------------------------------------------
# The generator (driver side): slab by slab, never the whole volume.

def write_volume(np, directory, dims, log):
    nx, ny, nz = dims
    vti = os.path.join(directory, "volume.vti")
    mhd = os.path.join(directory, "volume.mhd")
    raw = os.path.join(directory, "volume.raw")
    nbytes = nx * ny * nz * 2
    x = np.arange(nx, dtype=np.int64)[None, None, :]
    y = np.arange(ny, dtype=np.int64)[None, :, None]
    # Slabs of 48 slices (or fewer), the range first (the .vti's RangeMin/RangeMax attributes).
    step = max(1, min(nz, (64 << 20) // (nx * ny * 2)))
    lo, hi = 65535, 0
    for z0 in range(0, nz, step):
        z = np.arange(z0, min(nz, z0 + step), dtype=np.int64)[:, None, None]
        slab = voxel_values(np, x, y, z)
        lo, hi = min(lo, int(slab.min())), max(hi, int(slab.max()))
    head = ('<?xml version="1.0"?>\n'
            '<VTKFile type="ImageData" version="1.0" byte_order="LittleEndian" '
            'header_type="UInt64">\n'
            '  <ImageData WholeExtent="0 %d 0 %d 0 %d" Origin="%r %r %r" Spacing="%r %r %r" '
            'Direction="1 0 0 0 1 0 0 0 1">\n'
            '  <Piece Extent="0 %d 0 %d 0 %d">\n'
            '    <PointData Scalars="values">\n'
            '      <DataArray type="UInt16" Name="values" format="binary" RangeMin="%d" '
            'RangeMax="%d">\n        '
            % ((nx - 1, ny - 1, nz - 1) + ORIGIN + SPACING + (nx - 1, ny - 1, nz - 1, lo, hi)))
    tail = ('\n      </DataArray>\n    </PointData>\n    <CellData>\n    </CellData>\n'
            '  </Piece>\n  </ImageData>\n</VTKFile>\n')
    start = time.time()
    with open(vti, "w") as out, open(raw, "wb") as rawout:
        out.write(head)
        # Inline binary: base64 of (UInt64 byte count + the data), as one stream; the slabs
        # are encoded in multiples of 3 bytes (the carry holds the rest) so that the pieces of
        # the encoding are the encoding of the whole.
        carry = np.uint64(nbytes).tobytes()
        for z0 in range(0, nz, step):
            z = np.arange(z0, min(nz, z0 + step), dtype=np.int64)[:, None, None]
            data = voxel_values(np, x, y, z).astype("<u2").tobytes()
            rawout.write(data)
            block = carry + data
            cut = len(block) - len(block) % 3
            out.write(base64.b64encode(block[:cut]).decode("ascii"))
            carry = block[cut:]
            del data, block
        out.write(base64.b64encode(carry).decode("ascii"))
        out.write(tail)
    with open(mhd, "w") as out:
        out.write("ObjectType = Image\nNDims = 3\nBinaryData = True\nBinaryDataByteOrderMSB = "
                  "False\nCompressedData = False\nOffset = %r %r %r\nElementSpacing = %r %r %r\n"
                  "DimSize = %d %d %d\nElementType = MET_USHORT\nElementDataFile = volume.raw\n"
                  % (ORIGIN + SPACING + (nx, ny, nz)))
    log("wrote %s (%.0f MiB on disk) and %s + .raw (%.0f MiB) in %.1f s"
        % (vti, os.path.getsize(vti) / 2.0 ** 20, mhd, os.path.getsize(raw) / 2.0 ** 20,
           time.time() - start))
    return vti, mhd


# ---------------------------------------------------------------------------------------------
# The worker: one pvbatch rank.

def worker(args):
    import numpy as np
    from paraview import simple, servermanager
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkCommonCore import vtkCommand

    pm = servermanager.vtkProcessModule.GetProcessModule()
    rank = pm.GetPartitionId()
    nranks = pm.GetNumberOfLocalPartitions()
    report = {"case": args.case, "rank": rank, "ranks": nranks, "errors": []}
    t0 = time.time()
    simple.LoadPlugin(args.plugin, remote=False, ns=vars(simple))
    report["rss_start_kib"] = status_kib("VmRSS")
    report["hwm_start_kib"] = status_kib("VmHWM")
    try:
        with open("/proc/self/clear_refs", "w") as handle:
            handle.write("5")  # resets VmHWM to the current RSS
        report["hwm_reset"] = True
    except OSError:
        report["hwm_reset"] = False

    dims = [int(n) for n in args.size.split(",")]
    if args.case in BASELINE_CASES:
        kind = BASELINE_CASES[args.case]
    else:
        kind = LENS_CASES[args.case][0]
    if kind == "vti":
        reader = simple.XMLImageDataReader(FileName=[args.vti])
    elif kind == "mhd":
        reader = simple.OpenDataFile(args.mhd)
    else:
        reader = simple.ImageReader(
            FileNames=[os.path.join(os.path.dirname(args.mhd), "volume.raw")],
            DataScalarType="unsigned short", DataByteOrder="LittleEndian",
            DataExtent=[0, dims[0] - 1, 0, dims[1] - 1, 0, dims[2] - 1],
            DataSpacing=list(SPACING), DataOrigin=list(ORIGIN))
    report["reader"] = reader.GetXMLName()
    executions = []
    reader_object = reader.GetClientSideObject()

    def on_end(caller, event):
        data = caller.GetOutputDataObject(0)
        executions.append({"extent": list(data.GetExtent()), "rss_kib": status_kib("VmRSS")})

    reader_object.AddObserver(vtkCommand.EndEvent, on_end)
    report["rss_reader_info_kib"] = status_kib("VmRSS")

    checked = None  # the image whose voxels are checked against the generator
    if args.case in ("reader", "mhd-reader"):
        reader.UpdatePipeline()
        checked = reader_object.GetOutputDataObject(0)
        report["input_extent"] = list(checked.GetExtent())
    elif args.case in LENS_CASES:
        _, mode, orientation, profile = LENS_CASES[args.case]
        center, idx, radius, inner = lens_geometry(dims)
        normal = {"XY": 2, "YZ": 0, "XZ": 1}[orientation]
        lens = simple.FisheyeSliceFilter(
            Input=reader, SliceOrientation=orientation, OutputMode=mode, Profile=profile,
            SliceIndex=idx[normal], Center=center, Radius=radius, InnerRadius=inner,
            Magnification=2.0, Interpolation="Linear")
        report["rss_lens_created_kib"] = status_kib("VmRSS")
        report["reader_executions_before_update"] = len(executions)
        t1 = time.time()
        lens.UpdatePipeline()
        report["update_s"] = time.time() - t1
        lens_object = lens.GetClientSideObject()
        checked = lens_object.GetInputDataObject(0, 0)
        out = lens_object.GetOutputDataObject(0)
        report["input_extent"] = list(checked.GetExtent())
        report["output_extent"] = list(out.GetExtent())
        scalars = out.GetPointData().GetScalars()
        if out.GetNumberOfPoints() == 0 or scalars is None:
            report["errors"].append("empty output piece")
        else:
            report["output_mib"] = (scalars.GetNumberOfValues() * scalars.GetDataTypeSize()
                                    / 2.0 ** 20)
        report["rss_after_update_kib"] = status_kib("VmRSS")
    report["reader_executions"] = executions

    if checked is not None:
        array = checked.GetPointData().GetScalars()
        if checked.GetNumberOfPoints() == 0 or array is None:
            if args.case == "mhd-reader" and rank > 0:
                # A reader that cannot split its output gives it all to piece 0 (VTK's
                # executive asks it for piece 0 only): expected, what the lens must avoid.
                report["empty_piece"] = True
            else:
                report["errors"].append("the reader gave an empty image")
        else:
            e = checked.GetExtent()
            report["input_mib"] = array.GetNumberOfValues() * array.GetDataTypeSize() / 2.0 ** 20
            values = vtk_to_numpy(array)
            rng = np.random.default_rng(1234 + rank)
            n = 2000
            ii = rng.integers(e[0], e[1] + 1, n)
            jj = rng.integers(e[2], e[3] + 1, n)
            kk = rng.integers(e[4], e[5] + 1, n)
            flat = (ii - e[0]) + (e[1] - e[0] + 1) * ((jj - e[2]) + (e[3] - e[2] + 1) * (kk - e[4]))
            bad = int(np.count_nonzero(values[flat] != voxel_values(np, ii, jj, kk)))
            if bad:
                report["errors"].append("%d of %d sampled input voxels differ from the generator"
                                        % (bad, n))
    report["hwm_kib"] = status_kib("VmHWM")
    report["rss_end_kib"] = status_kib("VmRSS")
    report["elapsed_s"] = time.time() - t0
    report["pid"] = os.getpid()
    print(TAG + json.dumps(report), flush=True)
    if args.report:
        # The ranks' stdout lines may interleave: the driver reads these files.
        with open("%s.%d" % (args.report, rank), "w") as handle:
            json.dump(report, handle)
    if args.wait_file and rank == 0:
        # Plain pvbatch: the driver reads every rank's VmHWM now; it creates wait_file + ".go".
        with open(args.wait_file, "w") as handle:
            handle.write("%d\n" % os.getpid())
        deadline = time.time() + 120
        while not os.path.exists(args.wait_file + ".go") and time.time() < deadline:
            time.sleep(0.05)


# ---------------------------------------------------------------------------------------------
# The driver.

def child_env():
    env = {key: value for key, value in os.environ.items()
           if not key.startswith(("OMPI_", "PMIX_", "PMI_", "OPAL_", "PRTE_"))}
    env.update(OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
               OMPI_MCA_rmaps_base_oversubscribe="1")
    return env


def descendants(root):
    children = {}
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        try:
            with open("/proc/%s/stat" % entry) as handle:
                fields = handle.read().rsplit(")", 1)[1].split()
            children.setdefault(int(fields[1]), []).append(int(entry))
        except (OSError, IndexError):
            pass
    found, todo = [root], [root]
    while todo:
        pid = todo.pop()
        for child in children.get(pid, []):
            found.append(child)
            todo.append(child)
    return found


def rank_hwms(root):
    """{rank: (pid, VmHWM KiB)} of the pvbatch processes at or under root."""
    result = {}
    for pid in descendants(root):
        try:
            with open("/proc/%d/comm" % pid) as handle:
                if handle.read().strip() != "pvbatch":
                    continue
            with open("/proc/%d/environ" % pid, "rb") as handle:
                env = dict(item.split(b"=", 1) for item in handle.read().split(b"\0")
                           if b"=" in item)
            rank = int(env.get(b"OMPI_COMM_WORLD_RANK", env.get(b"PMIX_RANK", b"0")))
            result[rank] = (pid, status_kib("VmHWM", pid))
        except (OSError, ValueError):
            pass
    return result


def run_case(args, case, nranks, launch, vti, mhd, log):
    pvbatch = os.environ.get("FISHEYE_PVBATCH") or shutil.which("pvbatch")
    mpiexec = os.environ.get("FISHEYE_MPIEXEC") or shutil.which("mpiexec")
    wait_file = os.path.join(args.workdir, "ready-%s-%d-%s" % (case, nranks, launch))
    report = os.path.join(args.workdir, "report-%s-%d-%s" % (case, nranks, launch))
    stale_files = [wait_file, wait_file + ".go"] + ["%s.%d" % (report, k) for k in range(nranks)]
    for stale in stale_files:
        if os.path.exists(stale):
            os.remove(stale)
    command = [pvbatch] + (["--symmetric"] if launch == "symmetric" else []) + [
        os.path.abspath(__file__), "--worker", "--plugin", args.plugin, "--vti", vti,
        "--mhd", mhd, "--case", case, "--size", args.size, "--report", report]
    if launch == "plain":
        command += ["--wait-file", wait_file]
    if nranks > 1 or launch == "symmetric":
        command = [mpiexec, "-n", str(nranks)] + command
    start = time.time()
    proc = subprocess.Popen(command, env=child_env(), stdout=subprocess.PIPE,
                            stderr=subprocess.STDOUT, universal_newlines=True)
    external = {}
    output = []

    def pump():
        for line in proc.stdout:
            output.append(line)

    reader = threading.Thread(target=pump)
    reader.start()
    timed_out = False
    while proc.poll() is None:
        if launch == "plain" and not external and os.path.exists(wait_file):
            time.sleep(0.2)
            external = rank_hwms(proc.pid)
            with open(wait_file + ".go", "w") as handle:
                handle.write("go\n")
        if time.time() - start > args.timeout:
            timed_out = True
            proc.kill()
            break
        time.sleep(0.05)
    proc.wait()
    reader.join()
    reports = []
    for k in range(nranks):
        if os.path.exists("%s.%d" % (report, k)):
            with open("%s.%d" % (report, k)) as handle:
                reports.append(json.load(handle))
    for stale in stale_files:
        if os.path.exists(stale):
            os.remove(stale)
    problems = []
    for line in output:
        if "ERR|" in line or "Traceback" in line or "ERROR" in line:
            problems.append(line.rstrip())
    if timed_out:
        problems.append("timed out after %d s" % args.timeout)
    if proc.returncode != 0:
        problems.append("exit status %d" % proc.returncode)
    expected = nranks if launch == "symmetric" else 1
    if len(reports) != expected:
        problems.append("%d rank reports, expected %d" % (len(reports), expected))
    if launch == "plain" and len(external) != nranks:
        problems.append("VmHWM of %d ranks read, expected %d" % (len(external), nranks))
    for r in reports:
        problems += ["rank %d: %s" % (r["rank"], e) for e in r["errors"]]
    if problems:
        log("".join(output[-40:]))
    result = {"case": case, "ranks": nranks, "launch": launch, "wall_s": time.time() - start,
              "reports": sorted(reports, key=lambda r: r["rank"]),
              "external": {str(k): v for k, v in sorted(external.items())},
              "problems": problems}
    log("%-22s n=%d %-9s %5.1f s %s" % (case, nranks, launch, result["wall_s"],
                                         "ok" if not problems else "; ".join(problems[:4])))
    return result


def summarise(args, results, dims):
    whole_mib = points([0, dims[0] - 1, 0, dims[1] - 1, 0, dims[2] - 1]) * 2 / 2.0 ** 20
    lines = []
    p = lines.append
    center, idx, radius, inner = lens_geometry(dims)
    p("## Memory per MPI rank: volume %d x %d x %d uint16 = %.0f MiB"
      % (dims[0], dims[1], dims[2], whole_mib))
    p("")
    p("Lens: centre index (%d, %d, %d) (world %s), R = %g px, Ri = %g px, magnification 2, "
      "linear interpolation; spacing %s. MiB in = the extent the lens received (uint16). "
      "Peak = VmHWM at the end (reset after start-up: the pipeline's peak over the start-up "
      "RSS); start = RSS after start-up (ParaView + the plugin). Extents are i0-i1, j0-j1, "
      "k0-k1 (point indices, inclusive)." % (tuple(idx) + (tuple(center), RADIUS_PX,
                                                           INNER_RADIUS_PX, SPACING)))
    # The summary: per case and K, the largest per-rank numbers (both launches).
    p("")
    p("### Summary (largest rank; symmetric launch, and the plain launch's VmHWM)")
    p("")
    p("| case | reader | K | MiB in per rank (min-max) | sum over ranks | max in / whole | "
      "peak - start, max rank (MiB) | peak per rank, symmetric (MiB) | peak per rank, plain "
      "(MiB: rank 0 / 1 / ...) |")
    p("|---|---|---|---|---|---|---|---|---|")
    for case in [c for c in list(BASELINE_CASES) + list(LENS_CASES)
                 if any(r["case"] == c for r in results)]:
        for k in sorted({r["ranks"] for r in results if r["case"] == case}):
            sym = [r for r in results if r["case"] == case and r["ranks"] == k
                   and r["launch"] == "symmetric"]
            plain = [r for r in results if r["case"] == case and r["ranks"] == k
                     and r["launch"] == "plain"]
            reps = sym[0]["reports"] if sym else []
            ins = [rep["input_mib"] for rep in reps if "input_mib" in rep]
            over = [mib(rep["hwm_kib"] - rep["rss_start_kib"]) for rep in reps]
            peaks = [mib(rep["hwm_kib"]) for rep in reps]
            ext = sorted((int(i), v[1]) for i, v in plain[0]["external"].items()) if plain else []
            reader = (reps[0].get("reader") if reps else
                      plain[0]["reports"][0].get("reader") if plain and plain[0]["reports"] else "")
            p("| %s | %s | %d | %s | %s | %s | %s | %s | %s |" % (
                case, reader, k,
                ("%.2f-%.2f" % (min(ins), max(ins))) if ins else "-",
                ("%.2f" % sum(ins)) if ins else "-",
                ("%.1f %%" % (100.0 * max(ins) / whole_mib)) if ins else "-",
                ("%.0f" % max(over)) if over else "-",
                ("%.0f-%.0f" % (min(peaks), max(peaks))) if peaks else "-",
                " / ".join("%.0f" % mib(e[1]) for e in ext) if ext else "-"))
    for launch in args.launch:
        rows = [r for r in results if r["launch"] == launch]
        if not rows:
            continue
        p("")
        if launch == "symmetric":
            p("### `mpiexec -n K pvbatch --symmetric` (each rank reports itself)")
            p("")
            p("| case | K | rank | output piece | input extent | MiB in | reach (px: -u +u -v +v)"
              " | reader runs | start MiB | peak MiB | peak - start | update s |")
            p("|---|---|---|---|---|---|---|---|---|---|---|---|")
            for r in rows:
                for rep in r["reports"]:
                    out = rep.get("output_extent")
                    inp = rep.get("input_extent")
                    reach = ""
                    if out and inp and r["case"] in LENS_CASES:
                        orientation = LENS_CASES[r["case"]][2]
                        u, v = {"XY": (0, 1), "XZ": (0, 2), "YZ": (1, 2)}[orientation]
                        reach = "%d %d %d %d" % (
                            out[2 * u] - inp[2 * u], inp[2 * u + 1] - out[2 * u + 1],
                            out[2 * v] - inp[2 * v], inp[2 * v + 1] - out[2 * v + 1])
                    p("| %s | %d | %d | %s | %s | %s | %s | %d | %.0f | %.0f | %.0f | %s |" % (
                        r["case"], r["ranks"], rep["rank"], extent_str(out) if out else "-",
                        extent_str(inp) if inp and not rep.get("empty_piece") else
                        "empty (all on rank 0)" if rep.get("empty_piece") else "-",
                        "%.2f" % rep["input_mib"] if "input_mib" in rep else "-", reach or "-",
                        len(rep["reader_executions"]), mib(rep["rss_start_kib"]),
                        mib(rep["hwm_kib"]), mib(rep["hwm_kib"] - rep["rss_start_kib"]),
                        "%.1f" % rep["update_s"] if "update_s" in rep else "-"))
                if r["problems"]:
                    p("| %s | %d | FAILED: %s |"
                      % (r["case"], r["ranks"], "; ".join(r["problems"][:3])))
        else:
            p("### `mpiexec -n K pvbatch` (plain: rank 0 runs the script; VmHWM of every rank read "
              "from /proc, whole process life)")
            p("")
            p("| case | K | rank 0 input extent | rank 0 MiB in | peak MiB per rank | wall s |")
            p("|---|---|---|---|---|---|")
            for r in rows:
                rep = r["reports"][0] if r["reports"] else {}
                inp = rep.get("input_extent")
                p("| %s | %d | %s | %s | %s | %.0f |" % (
                    r["case"], r["ranks"], extent_str(inp) if inp else "-",
                    "%.2f" % rep["input_mib"] if "input_mib" in rep else "-",
                    " / ".join("%.0f" % mib(v[1]) for _, v in sorted(
                        ((int(k), v) for k, v in r["external"].items()))),
                    r["wall_s"]))
                if r["problems"]:
                    p("| %s | %d | FAILED: %s |"
                      % (r["case"], r["ranks"], "; ".join(r["problems"][:3])))
    return "\n".join(lines)


def check_pieces(results, dims, failures):
    """Symmetric runs: the ranks' output pieces cover the output whole extent."""
    for r in results:
        if r["launch"] != "symmetric" or r["case"] not in LENS_CASES or r["problems"]:
            continue
        outs = [rep["output_extent"] for rep in r["reports"]]
        lo = [min(e[2 * a] for e in outs) for a in range(3)]
        hi = [max(e[2 * a + 1] for e in outs) for a in range(3)]
        total = sum(points(e) for e in outs)
        union = points([lo[0], hi[0], lo[1], hi[1], lo[2], hi[2]])
        if total < union:
            failures.append("%s n=%d: the output pieces (%d points) do not cover %d points"
                            % (r["case"], r["ranks"], total, union))


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--worker", action="store_true", help=argparse.SUPPRESS)
    parser.add_argument("--vti", help=argparse.SUPPRESS)
    parser.add_argument("--mhd", help=argparse.SUPPRESS)
    parser.add_argument("--case", help=argparse.SUPPRESS)
    parser.add_argument("--wait-file", help=argparse.SUPPRESS)
    parser.add_argument("--report", help=argparse.SUPPRESS)
    parser.add_argument("--plugin", help="FisheyeLens.so (required unless --from-json)")
    parser.add_argument("--workdir", default="/tmp/fisheye-mpi-memory",
                        help="where the volume is written (deleted at the end unless --keep)")
    parser.add_argument("--size", default="1024,512,512", help="volume X,Y,Z (uint16)")
    parser.add_argument("--ranks", default="1,2,4", help="rank counts")
    parser.add_argument("--launch", default="symmetric,plain",
                        help="symmetric (every rank reports) and/or plain (mpiexec pvbatch)")
    parser.add_argument("--cases", default=",".join(DEFAULT_CASES),
                        help="cases (all: %s)" % ",".join(list(BASELINE_CASES) + list(LENS_CASES)))
    parser.add_argument("--timeout", type=int, default=600, help="seconds per run")
    parser.add_argument("--keep", action="store_true", help="keep the volume files")
    parser.add_argument("--json", help="write every rank's report to this file")
    parser.add_argument("--from-json", metavar="FILE",
                        help="print the tables of a run saved with --json (nothing is run)")
    parser.add_argument("--smoke", action="store_true",
                        help="a 128 x 64 x 64 volume, ranks 1,2 (a quick check of the script)")
    args = parser.parse_args()
    if args.worker:
        worker(args)
        return None  # no sys.exit() in pvbatch --symmetric: every rank must finalize MPI

    def log(message):
        print(message, file=sys.stderr, flush=True)

    if args.smoke:
        args.size, args.ranks = "128,64,64", "1,2"
    dims = [int(n) for n in args.size.split(",")]
    ranks = [int(k) for k in args.ranks.split(",")]
    args.launch = [m for m in args.launch.split(",") if m]
    if args.from_json:
        with open(args.from_json) as handle:
            saved = json.load(handle)
        results, dims = saved["results"], saved["size"]
        args.launch = [m for m in ("symmetric", "plain") if any(r["launch"] == m for r in results)]
        print(summarise(args, results, dims))
        return 0
    if not args.plugin:
        parser.error("--plugin is required")
    args.plugin = os.path.abspath(args.plugin)
    cases = [c for c in args.cases.split(",") if c]
    unknown = [c for c in cases if c not in LENS_CASES and c not in BASELINE_CASES]
    if unknown:
        parser.error("unknown cases: %s" % ", ".join(unknown))
    import numpy as np

    os.makedirs(args.workdir, exist_ok=True)
    volume_bytes = dims[0] * dims[1] * dims[2] * 2
    free = shutil.disk_usage(args.workdir).free
    needed = volume_bytes * 2.4 + (64 << 20)  # .vti (base64: 4/3) + .raw
    if free < needed:
        log("not enough disk space in %s: %.0f MiB free, %.0f MiB needed"
            % (args.workdir, free / 2.0 ** 20, needed / 2.0 ** 20))
        return 2
    with open("/proc/meminfo") as handle:
        meminfo = {line.split(":")[0]: int(line.split()[1]) for line in handle}
    log("machine: %d cores, MemAvailable %.1f GiB, load %s; volume %s = %.0f MiB"
        % (os.cpu_count(), meminfo.get("MemAvailable", 0) / 2.0 ** 20,
           " ".join("%.2f" % l for l in os.getloadavg()), args.size, volume_bytes / 2.0 ** 20))
    vti, mhd = write_volume(np, args.workdir, dims, log)
    results = []
    failures = []
    try:
        for launch in args.launch:
            for case in cases:
                for k in ranks:
                    r = run_case(args, case, k, launch, vti, mhd, log)
                    results.append(r)
                    failures += ["%s n=%d %s: %s" % (case, k, launch, p) for p in r["problems"]]
    finally:
        if not args.keep:
            for path in (vti, mhd, os.path.join(args.workdir, "volume.raw")):
                if os.path.exists(path):
                    os.remove(path)
            try:
                os.rmdir(args.workdir)
            except OSError:
                pass
    check_pieces(results, dims, failures)
    if args.json:
        with open(args.json, "w") as handle:
            json.dump({"size": dims, "results": results}, handle, indent=1)
    print(summarise(args, results, dims))
    print("")
    print("load average at the end: %s" % " ".join("%.2f" % l for l in os.getloadavg()))
    for f in failures:
        print("FAILED: " + f)
    print("RESULT: " + ("OK" if not failures else "FAILED (%d)" % len(failures)))
    return 0 if not failures else 1


if __name__ == "__main__":
    status = main()
    if status is not None:
        sys.exit(status)
