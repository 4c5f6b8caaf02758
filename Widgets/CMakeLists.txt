# The interactive lens: the thesis' key rules (pure class).
set(nowrap_classes
  vtkFisheyeLensSizing)

vtk_module_add_module(FisheyeLens::Widgets
  NOWRAP_CLASSES ${nowrap_classes})
