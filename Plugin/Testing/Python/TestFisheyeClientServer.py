"""Plugin.ClientServer.Python: pvpython connected to a pvserver (serial, and `mpiexec -n 2
pvserver`) gets what a builtin session gets.

    pvpython TestFisheyeClientServer.py PLUGIN.so PHANTOM.mhd WORKDIR

With the plugin loaded on both sides, for the phantom's showcase pore (XZ slice):
- a new FisheyeSliceFilter has the builtin session's defaults (SliceIndex, Center, Radius,
  InnerRadius: from the input, through the server);
- its output (Thesis TPS and Gaussian, SourceCoordinates on), saved on the server with SaveData
  and read back here, has the builtin output's bytes in every array;
- ProbeResult at the pore is the builtin one;
- the lens widget's proxies (representation, widget, widget representation) are created on the
  server without error;
- the server reports no error or warning while the client works with it (up to the client's
  Disconnect(); ParaView's pvserver then reports the closed socket, "Broken pipe", and stays:
  the test ends it); a bad Radius then gets its error once, from one rank, not once per rank.
Open MPI runs as root and on more ranks than cores here: the environment says so.
"""

import os
import shutil
import socket
import subprocess
import sys
import threading
import time

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import fisheye_testing as ft  # noqa: E402
from paraview import servermanager, simple  # noqa: E402
from paraview.modules.vtkRemotingServerManager import vtkSMParaViewPipelineController  # noqa: E402
from vtkmodules.util.numpy_support import vtk_to_numpy  # noqa: E402
from vtkmodules.vtkIOXML import vtkXMLPImageDataReader  # noqa: E402

plugin_path, phantom_path, workdir = sys.argv[1:4]
os.makedirs(workdir, exist_ok=True)
phantom = ft.Phantom(phantom_path)
pore = phantom.showcase
index = [int(round(pore["cx"])), int(round(pore["cy"])), int(round(pore["cz"]))]
center = phantom.world(index)
PROFILES = ("Thesis TPS", "Gaussian")


def lens_session(tag):
    """Defaults, outputs (arrays read back from SaveData) and probe in the current session."""
    reader = simple.MetaFileSeriesReader(FileNames=[phantom.path])
    lens = simple.FisheyeSliceFilter(Input=reader, SliceOrientation="XZ")
    result = {"defaults": (lens.SliceIndex, list(lens.Center), lens.Radius, lens.InnerRadius)}
    lens.SliceIndex = index[1]
    lens.Center = center
    lens.SourceCoordinates = 1
    lens.Magnification = 2.5
    for profile in PROFILES:
        lens.Profile = profile
        path = os.path.join(workdir, "%s-%s.pvti" % (tag, profile.replace(" ", "")))
        simple.SaveData(path, proxy=lens, DataMode="Binary")
        image = vtkXMLPImageDataReader()
        image.SetFileName(path)
        image.Update()
        pd = image.GetOutput().GetPointData()
        result[profile] = {pd.GetArrayName(i): vtk_to_numpy(pd.GetArray(i))
                           for i in range(pd.GetNumberOfArrays())}
        result[profile]["extent"] = image.GetOutput().GetExtent()
        lens.ProbePoint = center
        lens.UpdatePropertyInformation()
        result[profile]["probe"] = list(lens.GetProperty("ProbeResult"))
    # The lens widget's proxies, as the Properties panel creates them.
    pxm = servermanager.ProxyManager().SMProxyManager
    widget = pxm.NewProxy("representations", "FisheyeLensWidgetRepresentation")
    result["widget"] = widget is not None and \
        vtkSMParaViewPipelineController().InitializeProxy(widget)
    if widget is not None:
        widget.UnRegister(None)
    return result


def free_port():
    with socket.socket() as s:
        s.bind(("localhost", 0))
        return s.getsockname()[1]


def start_server(ranks):
    port = free_port()
    command = [os.environ.get("FISHEYE_PVSERVER") or shutil.which("pvserver"),
               "--server-port=%d" % port, "--dr"]
    if ranks > 1:
        command = [os.environ.get("FISHEYE_MPIEXEC") or shutil.which("mpiexec"), "-n",
                   str(ranks)] + command
    env = {key: value for key, value in os.environ.items()
           if not key.startswith(("OMPI_", "PMIX_", "PMI_", "OPAL_", "PRTE_"))}
    env.update(OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
               OMPI_MCA_rmaps_base_oversubscribe="1",
               # Open MPI 5 (trixie) takes the oversubscribe setting from PRRTE.
               PRTE_MCA_rmaps_default_mapping_policy=":oversubscribe")
    server = subprocess.Popen(command, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                              universal_newlines=True)
    deadline = time.time() + 60
    for line in server.stdout:
        if "Accepting connection" in line:
            # The rest of its output, kept for the checks once it has ended (and read, so that
            # the server never blocks on a full pipe).
            server.lines = []
            server.reader = threading.Thread(target=lambda: server.lines.extend(server.stdout))
            server.reader.start()
            return server, port
        if time.time() > deadline:
            break
    server.kill()
    raise RuntimeError("pvserver did not start: %s" % " ".join(command))


def server_errors(server, what):
    """Checks the server's output so far (read by its thread) for errors and warnings."""
    time.sleep(0.5)  # what the last requests made it print
    errors = [line.rstrip() for line in list(server.lines)
              if any(mark in line for mark in ("ERR|", "WARN|", "ERROR:", "Warning:",
                                               "runtime error:"))]  # the last: UBSan's
    ft.check(not errors, "%s: the server reported no error or warning%s"
             % (what, "".join("\n  " + e for e in errors[:8])))


def compare(reference, got, what):
    ft.check(got["defaults"] == reference["defaults"],
             "%s: defaults %r == builtin %r" % (what, got["defaults"], reference["defaults"]))
    for profile in PROFILES:
        r, g = reference[profile], got[profile]
        same = r["extent"] == g["extent"] and sorted(r) == sorted(g) and all(
            r[a].tobytes() == g[a].tobytes() for a in r if a not in ("extent", "probe"))
        ft.check(same, "%s, %s: the builtin output's bytes (%s)"
                 % (what, profile, ", ".join(a for a in sorted(r) if a not in ("extent", "probe"))))
        ft.check(np.allclose(r["probe"], g["probe"], rtol=0, atol=1e-9, equal_nan=True),
                 "%s, %s: ProbeResult %r == builtin" % (what, profile, g["probe"][:4]))
    ft.check(got["widget"], "%s: the lens widget's proxies are created" % what)


ft.load_plugin(plugin_path)
builtin = lens_session("builtin")
ft.check(builtin["widget"], "builtin: the lens widget's proxies are created")
simple.Disconnect()

for ranks in (1, 2):
    what = "pvserver" if ranks == 1 else "mpiexec -n %d pvserver" % ranks
    server, port = start_server(ranks)
    try:
        simple.Connect("localhost", port)
        simple.LoadPlugin(plugin_path, remote=True, ns=vars(simple))
        simple.LoadPlugin(plugin_path, remote=False, ns=vars(simple))
        compare(builtin, lens_session("cs%d" % ranks), what)
        server_errors(server, what)
        seen = len(server.lines)
        bad = simple.FisheyeSliceFilter(Input=simple.MetaFileSeriesReader(FileNames=[phantom.path]))
        bad.Radius = -1.0
        bad.UpdatePipeline()
        time.sleep(0.5)
        reported = [line for line in list(server.lines)[seen:] if "Radius (-1) must be" in line]
        ft.check(len(reported) == 1, "%s: a bad Radius is reported once (%d times)"
                 % (what, len(reported)))
        simple.Disconnect()
    finally:
        server.kill()
        server.wait()
        server.reader.join()

ft.finish()
