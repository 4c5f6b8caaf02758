"""ParaView GUI start-up script of the main job (scripts/run-fisheye.sh):
    FISHEYE_PLUGIN=.../FisheyeLens.so FISHEYE_DATA=data/pores-phantom.mhd PYTHONPATH=scripts \
        paraview --script=scripts/fisheye_gui.py
Builds the sample scene of fisheye_scene.py (the module the headless path uses too) in the
GUI's render view, without the static lens marks: the filter is selected and its lens widget is
shown on the showcase pore, live (drags and keys change the image at once). FISHEYE_LENS=0
starts with the lens off."""
import os

from paraview import simple

import fisheye_scene

view = simple.GetActiveViewOrCreate("RenderView")
scene = fisheye_scene.build_scene(os.environ["FISHEYE_DATA"], os.environ["FISHEYE_PLUGIN"],
                                  view=view,
                                  lens_enabled=os.environ.get("FISHEYE_LENS", "1") != "0",
                                  view_size=None, lens_marks=False)
# The lens ready to use: the filter selected (its Lens group in the Properties panel) and its
# widget shown in the view.
simple.SetActiveSource(scene["lens"])
simple.ShowInteractiveWidgets(proxy=scene["lens"])
info = scene["lens"].GetDataInformation()
print("fisheye_gui: scene ready: FisheyeSliceFilter output extent %s, %d points, Radius %g"
      % (list(info.GetExtent()), info.GetNumberOfPoints(), scene["radius"]))
shot = os.environ.get("FISHEYE_GUI_SCREENSHOT")
if shot:  # for checking the GUI path headless
    simple.SaveScreenshot(shot, view)
