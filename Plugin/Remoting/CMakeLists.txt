# ParaView's server-manager side of the plugin (client-server wrapped, shipped in the plugin):
# which renderer of a ParaView view the lens widget lives in, and FisheyeSliceFilter's proxy,
# which gives the lens a new slice orientation's defaults (with the information it gathers on
# the data server), and gathers the lens probe from every rank of a distributed server.
vtk_module_add_module(FisheyeLens::Remoting
  CLASSES
    vtkFisheyeLens3DWidgetRepresentation
    vtkPVFisheyeLensDefaultsInformation
    vtkPVFisheyeProbeInformation
    vtkSMFisheyeSliceFilterProxy)
