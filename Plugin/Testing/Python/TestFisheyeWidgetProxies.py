"""pvpython test of the lens widget's server-manager side (what the Properties panel builds on):

    pvpython --dr TestFisheyeWidgetProxies.py PLUGIN.so PHANTOM.mhd

- the representation, widget and widget-representation proxies exist with their VTK classes;
- FisheyeSliceFilter's "Lens" group asks for the InteractiveFisheyeLens panel widget with the
  functions Center, Radius, InnerRadius, LensEnabled, Profile, Magnification and Input;
- linked to the filter as pqInteractivePropertyWidget links it, a change of the widget proxy's
  Center, Radius, InnerRadius or LensEnabled reaches the filter's (unchecked, i.e. pending
  Apply) property, the representation takes it (its Info twin reads it back), and the filter's
  applied values stay until then.
"""

import os
import sys

from paraview import servermanager, simple
from paraview.modules.vtkRemotingViews import vtkPVOrthographicSliceView
from paraview.modules.vtkRemotingServerManager import (
    vtkSMParaViewPipelineController,
    vtkSMPropertyHelper,
)

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import fisheye_testing as ft  # noqa: E402

plugin_path, phantom_path = sys.argv[1:3]
FisheyeSliceFilter = ft.load_plugin(plugin_path)
phantom = ft.Phantom(phantom_path)
reader = ft.open_phantom(phantom)
lens = FisheyeSliceFilter(Input=reader, SliceOrientation=2)
lens.UpdatePipeline()
filter_proxy = lens.SMProxy

pxm = servermanager.ProxyManager().SMProxyManager
for group, name, cls in (
        ("3d_widget_representations", "FisheyeLensRepresentation", "vtkFisheyeLensRepresentation"),
        ("3d_widgets", "FisheyeLensWidget", "vtkFisheyeLensWidget"),
        ("representations", "FisheyeLensWidgetRepresentation",
         "vtkFisheyeLens3DWidgetRepresentation")):
    prototype = pxm.GetPrototypeProxy(group, name)
    ft.check(prototype is not None and prototype.GetVTKClassName() == cls,
             "proxy %s/%s exists, class %s" % (group, name, cls))

lens_group = None
for i in range(filter_proxy.GetNumberOfPropertyGroups()):
    group = filter_proxy.GetPropertyGroup(i)
    if group.GetXMLLabel() == "Lens":
        lens_group = group
ft.check(lens_group is not None, "FisheyeSliceFilter has a Lens property group")
ft.check(lens_group.GetPanelWidget() == "InteractiveFisheyeLens",
         "the Lens group's panel_widget is InteractiveFisheyeLens")
functions = sorted(lens_group.GetFunction(lens_group.GetProperty(i))
                   for i in range(lens_group.GetNumberOfProperties()))
ft.check(functions == ["Center", "InnerRadius", "Input", "LensEnabled", "Magnification", "Profile",
                      "Radius"], "the Lens group's functions: %s" % functions)

# As pqInteractivePropertyWidget does it.
widget = pxm.NewProxy("representations", "FisheyeLensWidgetRepresentation")
vtkSMParaViewPipelineController().InitializeProxy(widget)
widget.LinkProperties(filter_proxy, lens_group)
widget.UpdateVTKObjects()
client = widget.GetClientSideObject()
ft.check(client.GetRepresentation().GetClassName() == "vtkFisheyeLensRepresentation" and
         client.GetWidget().GetClassName() == "vtkFisheyeLensWidget",
         "the widget representation pairs vtkFisheyeLensRepresentation and vtkFisheyeLensWidget")
# The widget's slice plane, as the panel places it: XZ through slice 14 (y = 14 * 10.5).
vtkSMPropertyHelper(widget, "SliceOrientation").Set(0, 2)
vtkSMPropertyHelper(widget, "SlicePosition").Set(0, 147.0)
widget.UpdateVTKObjects()

applied = (list(lens.Center), float(lens.Radius), float(lens.InnerRadius), int(lens.LensEnabled))
new_center = [1207.5, 147.0, 955.5]
vtkSMPropertyHelper(widget, "Center").Set(new_center, 3)
vtkSMPropertyHelper(widget, "Radius").Set(0, 420.0)
vtkSMPropertyHelper(widget, "InnerRadius").Set(0, 300.0)
vtkSMPropertyHelper(widget, "LensEnabled").Set(0, 0)
vtkSMPropertyHelper(widget, "Magnification").Set(0, 3.125)
widget.UpdateVTKObjects()
widget.UpdatePropertyInformation()


def unchecked(name, n=1):
    prop = filter_proxy.GetProperty(name)
    return [prop.GetUncheckedElement(i) for i in range(n)]


def info(name, n=1):
    prop = widget.GetProperty(name)
    return [prop.GetElement(i) for i in range(n)]


ft.check(unchecked("Center", 3) == new_center, "widget Center -> filter Center %s" %
         unchecked("Center", 3))
ft.check(unchecked("Radius") == [420.0], "widget Radius -> filter Radius %s" % unchecked("Radius"))
ft.check(unchecked("InnerRadius") == [300.0],
         "widget InnerRadius -> filter InnerRadius %s" % unchecked("InnerRadius"))
ft.check(unchecked("LensEnabled") == [0],
         "widget LensEnabled -> filter LensEnabled %s" % unchecked("LensEnabled"))
ft.check(unchecked("Magnification") == [3.125],
         "widget Magnification -> filter Magnification %s" % unchecked("Magnification"))
# The filter's Profile reaches the widget (its ring and keys follow it).
filter_proxy.GetProperty("Profile").SetUncheckedElement(0, 2)
ft.check(vtkSMPropertyHelper(widget, "Profile").GetAsInt() == 2,
         "filter Profile -> widget Profile %s" % vtkSMPropertyHelper(widget, "Profile").GetAsInt())
ft.check(info("MagnificationInfo") == [3.125], "MagnificationInfo %s" % info("MagnificationInfo"))
ft.check(info("CenterInfo", 3) == new_center and info("RadiusInfo") == [420.0] and
         info("InnerRadiusInfo") == [300.0] and info("LensEnabledInfo") == [0],
         "the representation took them (Info twins %s %s %s %s)" %
         (info("CenterInfo", 3), info("RadiusInfo"), info("InnerRadiusInfo"),
          info("LensEnabledInfo")))
ft.check((list(lens.Center), float(lens.Radius), float(lens.InnerRadius),
          int(lens.LensEnabled)) == applied, "the filter's applied values wait for Apply")

# In an Orthographic Slice View the widget lives in the pane that looks along the slice normal
# (vtkFisheyeLens3DWidgetRepresentation), and moves when the orientation changes; in a Render
# View it is in the main renderer.
osv = simple.CreateView("OrthographicSliceView")
osv_view = osv.GetClientSideObject()
panes = {0: ("XY", "front", 2), 1: ("YZ", "side", 0), 2: ("XZ", "top", 1)}
SAGITTAL_VIEW_RENDERER = vtkPVOrthographicSliceView.SAGITTAL_VIEW_RENDERER


def same(a, b):
    return a is not None and b is not None and \
        a.GetAddressAsString("vtkObject") == b.GetAddressAsString("vtkObject")


pane_renderers = [osv_view.GetRenderer(SAGITTAL_VIEW_RENDERER + a) for a in range(3)]
ft.check(all(r is not None for r in pane_renderers) and
         len(set(r.GetAddressAsString("vtkObject") for r in pane_renderers)) == 3 and
         not any(same(r, osv_view.GetRenderer()) for r in pane_renderers),
         "the Orthographic Slice View has three pane renderers besides its main one")
vtkSMPropertyHelper(osv.SMProxy, "Representations").Add(widget)
osv.SMProxy.UpdateVTKObjects()
lens_rep = client.GetRepresentation()
for orientation in (2, 0, 1, 2):
    name, pane, axis = panes[orientation]
    vtkSMPropertyHelper(widget, "SliceOrientation").Set(0, orientation)
    widget.UpdateVTKObjects()
    renderer = lens_rep.GetRenderer()
    ft.check(same(renderer, pane_renderers[axis]) and renderer.HasViewProp(lens_rep),
             "%s lens in the %s pane of the Orthographic Slice View" % (name, pane))
    ft.check(same(client.GetWidget().GetCurrentRenderer(), pane_renderers[axis]),
             "%s lens widget takes its events from the %s pane" % (name, pane))
    ft.check(not osv_view.GetRenderer().HasViewProp(lens_rep) and
             sum(r.HasViewProp(lens_rep) for r in pane_renderers) == 1,
             "%s lens drawn in that pane only" % name)
vtkSMPropertyHelper(osv.SMProxy, "Representations").Remove(widget)
osv.SMProxy.UpdateVTKObjects()
ft.check(lens_rep.GetRenderer() is None and
         not any(r.HasViewProp(lens_rep) for r in pane_renderers),
         "removed from the Orthographic Slice View, the lens leaves its pane")

render_view = simple.CreateView("RenderView")
vtkSMPropertyHelper(render_view.SMProxy, "Representations").Add(widget)
render_view.SMProxy.UpdateVTKObjects()
vtkSMPropertyHelper(widget, "SliceOrientation").Set(0, 1)
widget.UpdateVTKObjects()
ft.check(same(lens_rep.GetRenderer(), render_view.GetClientSideObject().GetRenderer()),
         "in a Render View the lens is in the main renderer, whatever the orientation")
vtkSMPropertyHelper(render_view.SMProxy, "Representations").Remove(widget)
render_view.SMProxy.UpdateVTKObjects()
widget.UnRegister(None)
ft.finish()
