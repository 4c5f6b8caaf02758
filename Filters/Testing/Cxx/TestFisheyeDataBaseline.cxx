// Data regression: the filter's XZ slice of a small phantom, lens on the showcase pore, against
// a committed VTK XML image baseline (inline binary, readable by this platform's expat).
//   TestFisheyeDataBaseline BASELINE.vti OUTPUT.vti
// Tolerance: every pixel within 1 grey value (uint16 rounding), same extent, origin, spacing.
// A missing baseline fails the test; the output is always written to OUTPUT.vti to inspect.
#include "FisheyeTestUtilities.h"

#include "FisheyePhantom.h"
#include "FisheyePhantomImage.h"
#include "vtkFisheyeSliceFilter.h"
#include "vtkUnsignedShortArray.h"
#include "vtkXMLImageDataReader.h"
#include "vtkXMLImageDataWriter.h"

#include <cstdlib>
#include <cstring>
#include <fstream>

using namespace FisheyeTest;

int main(int argc, char* argv[])
{
  if (argc < 3)
  {
    std::cerr << "usage: " << argv[0] << " BASELINE.vti OUTPUT.vti" << std::endl;
    return EXIT_FAILURE;
  }
  const PhantomCase phantomCase = MakePhantom(96, 12, 96);
  const FisheyePhantom::Parameters& p = phantomCase.Parameters;
  const FisheyePhantom::Pore& pore = phantomCase.Volume.Pores[0];
  vtkImageData* volume = phantomCase.Image;

  vtkNew<vtkFisheyeSliceFilter> filter;
  filter->SetInputData(volume);
  filter->SetSliceOrientationToXZ();
  filter->SetSliceIndex(static_cast<int>(pore.Center[1]));
  filter->SetCenter(pore.Center[0] * p.Spacing, 0.0, pore.Center[2] * p.Spacing);
  filter->Update();
  vtkImageData* output = filter->GetOutput();
  Check(output->GetNumberOfPoints() == 96 * 96, "one 96 x 96 XZ slice");

  vtkNew<vtkXMLImageDataWriter> writer;
  writer->SetInputData(output);
  writer->SetDataModeToBinary(); // inline: appended data cannot be read back here (expat)
  writer->SetFileName(argv[2]);
  Check(writer->Write() == 1, std::string("wrote ") + argv[2]);

  if (!std::ifstream(argv[1]))
  {
    std::cerr << "FAILED: no baseline " << argv[1] << "; the output was written to " << argv[2]
              << " (look at it before copying it there)" << std::endl;
    return EXIT_FAILURE;
  }
  vtkNew<vtkXMLImageDataReader> reader;
  reader->SetFileName(argv[1]);
  reader->Update();
  vtkImageData* baseline = reader->GetOutput();
  if (!Check(baseline->GetNumberOfPoints() == output->GetNumberOfPoints() &&
          baseline->GetPointData()->GetScalars() != nullptr,
        "baseline read back and not empty"))
  {
    return EXIT_FAILURE;
  }
  int be[6], oe[6];
  baseline->GetExtent(be);
  output->GetExtent(oe);
  Check(std::equal(be, be + 6, oe), "extent matches the baseline");
  for (int a = 0; a < 3; ++a)
  {
    CheckNear(output->GetOrigin()[a], baseline->GetOrigin()[a], 1e-9, "origin");
    CheckNear(output->GetSpacing()[a], baseline->GetSpacing()[a], 1e-9, "spacing");
  }
  vtkDataArray* b = baseline->GetPointData()->GetScalars();
  vtkDataArray* o = output->GetPointData()->GetScalars();
  Check(b->GetDataType() == o->GetDataType(), "scalar type matches the baseline");
  const double worst = MaxDifference(b, o);
  std::cout << "max |output - baseline| = " << worst << std::endl;
  CheckNear(worst, 0.0, 1.0, "output within 1 grey value of the baseline");
  // The baseline itself must show a lens: it differs from the unwarped slice.
  filter->SetLensEnabled(0);
  filter->Update();
  Check(MaxDifference(b, filter->GetOutput()->GetPointData()->GetScalars()) > 5000,
    "the baseline differs from the unwarped slice");
  return Failures() == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
