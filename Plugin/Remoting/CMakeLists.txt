# ParaView's view side of the lens widget (server-manager class of the widget's representation
# proxy): which renderer of a ParaView view the widget lives in.
vtk_module_add_module(FisheyeLens::Remoting
  CLASSES vtkFisheyeLens3DWidgetRepresentation)
