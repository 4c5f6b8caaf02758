"""Makes the README's picture from the main job's two PNGs (lens off, lens on): the central
600 x 500 pixels of each (the lens and its surroundings, at full resolution), side by side.
    pvpython scripts/readme_figure.py OFF.png ON.png OUT.png"""
import sys

from vtkmodules.vtkFiltersCore import vtkImageAppend
from vtkmodules.vtkImagingCore import vtkExtractVOI
from vtkmodules.vtkIOImage import vtkPNGReader, vtkPNGWriter

off_png, on_png, out_png = sys.argv[1:4]
append = vtkImageAppend()
append.SetAppendAxis(0)
append.PreserveExtentsOff()
for path in (off_png, on_png):
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    nx, ny, _ = reader.GetOutput().GetDimensions()
    x0, y0 = (nx - 600) // 2, (ny - 500) // 2
    crop = vtkExtractVOI()
    crop.SetInputConnection(reader.GetOutputPort())
    crop.SetVOI(x0, x0 + 599, y0, y0 + 499, 0, 0)
    append.AddInputConnection(crop.GetOutputPort())
writer = vtkPNGWriter()
writer.SetInputConnection(append.GetOutputPort())
writer.SetFileName(out_png)
writer.Write()
print(out_png)
