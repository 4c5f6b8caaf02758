"""pvbatch script of Plugin.MPI.Pieces (TestFisheyeParallelPieces.py runs it serially and under
mpiexec): every case of the lens on one volume, each output saved with SaveData as .pvti (one
.vti piece per rank).

    [mpiexec -n K] pvbatch [--symmetric] fisheye_parallel_cases.py PLUGIN.so VOLUME.vti OUTDIR
        [--defaults-only]

The cases (CASES below, shared with the driver): every slice orientation, output mode and
profile, with the lens centred in the middle of the volume (across the ranks' piece boundaries)
and near a corner (inside one piece), the interpolations in turn, SourceCoordinates on for the
lenses in the middle. Writes OUTDIR/defaults-RANK.txt with the lens defaults each process saw
and OUTDIR/probes-RANK.txt with ProbeResult at PROBES for each case (pvpython's way: ProbePoint,
UpdatePropertyInformation()); with --defaults-only only the defaults and the probes of the first
case (for pvbatch --symmetric, where every rank runs the script and reads ProbeResult).
"""

import itertools
import os
import sys

ORIENTATIONS = ("XY", "YZ", "XZ")
MODES = ("Slice", "Volume", "Slice in Volume")
PROFILES = ("Thesis TPS", "Linear", "Gaussian", "Sarkar-Brown")
INTERPOLATIONS = ("Nearest", "Linear", "Cubic")
# The volume (TestFisheyeParallelPieces.py writes it): uint16, anisotropic spacing, an origin.
DIMENSIONS = (96, 24, 72)
ORIGIN = (-12.0, 3.5, 40.0)
SPACING = (0.5, 0.75, 0.6)
# Lens centres as fractions of the volume's bounds: the middle, and near the lower corner.
PLACES = {"middle": (0.5, 0.47, 0.52), "corner": (0.16, 0.2, 0.14)}
# Probe points as fractions of the bounds: near every corner of every slice (so in every rank's
# piece), in the lens in the middle, off the volume (on no slice).
PROBES = [(0.03, 0.02, 0.04), (0.97, 0.98, 0.96), (0.97, 0.03, 0.5), (0.02, 0.97, 0.97),
          (0.5, 0.47, 0.52), (0.53, 0.5, 0.55), (0.16, 0.2, 0.14), (1.5, 0.5, 0.5)]


def cases():
    """(name, properties) of every case, the same list in the driver and in pvbatch."""
    result = []
    combinations = itertools.product(ORIENTATIONS, MODES, PROFILES, sorted(PLACES))
    for index, (orientation, mode, profile, place) in enumerate(combinations):
        name = "%s-%s-%s-%s" % (orientation, mode.replace(" ", ""), profile.replace(" ", ""),
                                place)
        result.append((name, {"SliceOrientation": orientation, "OutputMode": mode,
                              "Profile": profile, "Place": place,
                              "Interpolation": INTERPOLATIONS[index % 3],
                              "SourceCoordinates": 1 if place == "middle" else 0}))
    return result


def main():
    from paraview import simple
    plugin, volume, outdir = sys.argv[1:4]
    simple.LoadPlugin(plugin, remote=False, ns=vars(simple))
    reader = simple.XMLImageDataReader(FileName=[volume])
    bounds = []
    for a in range(3):
        bounds += [ORIGIN[a], ORIGIN[a] + (DIMENSIONS[a] - 1) * SPACING[a]]

    def lerp(fractions):
        return [bounds[2 * a] + f * (bounds[2 * a + 1] - bounds[2 * a])
                for a, f in enumerate(fractions)]

    def set_case(p):
        lens.SliceOrientation = p["SliceOrientation"]
        lens.OutputMode = p["OutputMode"]
        lens.Profile = p["Profile"]
        lens.Interpolation = p["Interpolation"]
        lens.SourceCoordinates = p["SourceCoordinates"]
        lens.Magnification = 3.0
        lens.Center = lerp(PLACES[p["Place"]])
        lens.SliceIndex = {"XY": 40, "YZ": 50, "XZ": 11}[p["SliceOrientation"]]
        lens.Radius = 9.0
        lens.InnerRadius = 5.5

    def probe(name, handle):
        for fractions in PROBES:
            lens.ProbePoint = lerp(fractions)
            lens.UpdatePropertyInformation()
            handle.write("%s %r: %r\n" % (name, fractions, list(lens.GetProperty("ProbeResult"))))

    # The defaults this process gets (pvbatch, --symmetric, pvserver: the same as pvpython).
    lens = simple.FisheyeSliceFilter(Input=reader, SliceOrientation="XZ")
    from paraview import servermanager
    rank = servermanager.vtkProcessModule.GetProcessModule().GetPartitionId()
    with open(os.path.join(outdir, "defaults-%d.txt" % rank), "w") as handle:
        handle.write("%r %r %r %r\n" % (lens.SliceIndex, list(lens.Center), lens.Radius,
                                       lens.InnerRadius))
    probes = open(os.path.join(outdir, "probes-%d.txt" % rank), "w")
    if len(sys.argv) > 4 and sys.argv[4] == "--defaults-only":
        name, p = cases()[1]
        set_case(p)
        lens.UpdatePipeline()
        probe(name, probes)
        probes.close()
        return
    for name, p in cases():
        set_case(p)
        simple.SaveData(os.path.join(outdir, name + ".pvti"), proxy=lens,
                        DataMode="Binary")
        probe(name, probes)
    probes.close()
    # No simple.Disconnect(): under `mpiexec pvbatch` ParaView 5.13 then sends the satellites'
    # break twice (vtkPVSessionCore's destructor, then pvpython.h's check for "no session left",
    # paraview/paraview#21546) and rank 0 hangs in that second broadcast at exit.


if __name__ == "__main__":
    main()
