"""pvbatch script of Plugin.MPI.Pieces (TestFisheyeParallelPieces.py runs it serially and under
mpiexec): every case of the lens on one volume, each output saved with SaveData as .pvti (one
.vti piece per rank).

    [mpiexec -n K] pvbatch [--symmetric] fisheye_parallel_cases.py PLUGIN.so VOLUME.vti OUTDIR
        [--defaults-only]

The cases (CASES below, shared with the driver): every slice orientation, output mode and
profile, with the lens centred in the middle of the volume (across the ranks' piece boundaries)
and near a corner (inside one piece), the interpolations in turn, SourceCoordinates on for the
lenses in the middle. Writes OUTDIR/defaults-RANK.txt with the lens defaults each process saw
(with --defaults-only nothing else: for pvbatch --symmetric, where every rank runs the script).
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

    # The defaults this process gets (pvbatch, --symmetric, pvserver: the same as pvpython).
    lens = simple.FisheyeSliceFilter(Input=reader, SliceOrientation="XZ")
    from paraview import servermanager
    rank = servermanager.vtkProcessModule.GetProcessModule().GetPartitionId()
    with open(os.path.join(outdir, "defaults-%d.txt" % rank), "w") as handle:
        handle.write("%r %r %r %r\n" % (lens.SliceIndex, list(lens.Center), lens.Radius,
                                       lens.InnerRadius))
    if len(sys.argv) > 4 and sys.argv[4] == "--defaults-only":
        return
    for name, p in cases():
        lens.SliceOrientation = p["SliceOrientation"]
        lens.OutputMode = p["OutputMode"]
        lens.Profile = p["Profile"]
        lens.Interpolation = p["Interpolation"]
        lens.SourceCoordinates = p["SourceCoordinates"]
        lens.Magnification = 3.0
        fx, fy, fz = PLACES[p["Place"]]
        lens.Center = [bounds[0] + fx * (bounds[1] - bounds[0]),
                       bounds[2] + fy * (bounds[3] - bounds[2]),
                       bounds[4] + fz * (bounds[5] - bounds[4])]
        lens.SliceIndex = {"XY": 40, "YZ": 50, "XZ": 11}[p["SliceOrientation"]]
        lens.Radius = 9.0
        lens.InnerRadius = 5.5
        simple.SaveData(os.path.join(outdir, name + ".pvti"), proxy=lens,
                        DataMode="Binary")
    # No simple.Disconnect(): under `mpiexec pvbatch` ParaView 5.13 then sends the satellites'
    # break twice (vtkPVSessionCore's destructor, then pvpython.h's check for "no session left",
    # paraview/paraview#21546) and rank 0 hangs in that second broadcast at exit.


if __name__ == "__main__":
    main()
