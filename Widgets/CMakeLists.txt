# The interactive lens: the thesis' key rules (pure class), the widget and its representation.
set(classes
  vtkFisheyeLensRepresentation
  vtkFisheyeLensWidget)

set(nowrap_classes
  vtkFisheyeLensSizing)

vtk_module_add_module(FisheyeLens::Widgets
  CLASSES ${classes}
  NOWRAP_CLASSES ${nowrap_classes})
