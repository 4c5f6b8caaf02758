/**
 * @file    FisheyeTestUtilities.h
 * @brief   Shared helpers of the FisheyeLens filter tests: test images, comparisons, checks.
 */

#ifndef FisheyeTestUtilities_h
#define FisheyeTestUtilities_h

#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"

#include <cmath>
#include <functional>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace FisheyeTest
{
/** Counts failed checks; main() returns Failures() == 0 ? EXIT_SUCCESS : EXIT_FAILURE. */
inline int& Failures()
{
  static int failures = 0;
  return failures;
}

inline bool Check(bool condition, const std::string& what)
{
  if (!condition)
  {
    std::cerr << "FAILED: " << what << std::endl;
    ++Failures();
  }
  return condition;
}

inline bool CheckNear(double value, double expected, double tolerance, const std::string& what)
{
  std::ostringstream s;
  s << what << ": got " << value << ", expected " << expected << " +- " << tolerance;
  return Check(std::abs(value - expected) <= tolerance, s.str());
}

/**
 * An image with the given extent, origin, spacing and one point array "values" of `type` with
 * `components` components; component c of point (i, j, k) is f(i, j, k, c).
 */
inline vtkSmartPointer<vtkImageData> MakeImage(const int extent[6], const double origin[3],
  const double spacing[3], int type, int components,
  const std::function<double(int, int, int, int)>& f)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetExtent(const_cast<int*>(extent));
  image->SetOrigin(origin[0], origin[1], origin[2]);
  image->SetSpacing(spacing[0], spacing[1], spacing[2]);
  image->AllocateScalars(type, components);
  vtkDataArray* a = image->GetPointData()->GetScalars();
  a->SetName("values");
  vtkIdType t = 0;
  for (int k = extent[4]; k <= extent[5]; ++k)
  {
    for (int j = extent[2]; j <= extent[3]; ++j)
    {
      for (int i = extent[0]; i <= extent[1]; ++i, ++t)
      {
        for (int c = 0; c < components; ++c)
        {
          a->SetComponent(t, c, f(i, j, k, c));
        }
      }
    }
  }
  return image;
}

/** A smooth CT-like test pattern in [1000, 50000] (structure at several scales). */
inline double Pattern(int i, int j, int k, int c)
{
  return 25000.0 + 12000.0 * std::sin(0.11 * i + 0.3 * c) * std::cos(0.07 * j - 0.05 * k) +
    8000.0 * std::sin(0.031 * (i + 2 * j) + 0.17 * k);
}

/** Component c of the point with structured index (i, j, k) of an image, as double. */
inline double Value(vtkImageData* image, int i, int j, int k, int c = 0, const char* name = nullptr)
{
  vtkDataArray* a =
    name ? image->GetPointData()->GetArray(name) : image->GetPointData()->GetScalars();
  int ijk[3] = { i, j, k };
  const vtkIdType id = image->ComputePointId(ijk);
  return a->GetComponent(id, c);
}

/** Max |a - b| over all components of two arrays of equal size (inf if the sizes differ). */
inline double MaxDifference(vtkDataArray* a, vtkDataArray* b)
{
  if (!a || !b || a->GetNumberOfTuples() != b->GetNumberOfTuples() ||
    a->GetNumberOfComponents() != b->GetNumberOfComponents())
  {
    return INFINITY;
  }
  double m = 0.0;
  const int nc = a->GetNumberOfComponents();
  for (vtkIdType t = 0; t < a->GetNumberOfTuples(); ++t)
  {
    for (int c = 0; c < nc; ++c)
    {
      m = std::max(m, std::abs(a->GetComponent(t, c) - b->GetComponent(t, c)));
    }
  }
  return m;
}

/** Records the messages of error and warning events of an object. */
class MessageLog : public vtkCommand
{
public:
  static MessageLog* New() { return new MessageLog; }
  void Execute(vtkObject*, unsigned long event, void* data) override
  {
    const std::string message = data ? static_cast<const char*>(data) : "";
    (event == vtkCommand::ErrorEvent ? this->Errors : this->Warnings).push_back(message);
  }
  void Clear()
  {
    this->Errors.clear();
    this->Warnings.clear();
  }
  bool ErrorMentions(const std::string& word) const { return Mentions(this->Errors, word); }
  bool WarningMentions(const std::string& word) const { return Mentions(this->Warnings, word); }
  std::vector<std::string> Errors;
  std::vector<std::string> Warnings;

private:
  static bool Mentions(const std::vector<std::string>& messages, const std::string& word)
  {
    for (const std::string& m : messages)
    {
      if (m.find(word) != std::string::npos)
      {
        return true;
      }
    }
    return false;
  }
};

/** Attach a MessageLog to an object's error and warning events. */
inline vtkSmartPointer<MessageLog> Listen(vtkObject* object)
{
  auto log = vtkSmartPointer<MessageLog>::New();
  object->AddObserver(vtkCommand::ErrorEvent, log);
  object->AddObserver(vtkCommand::WarningEvent, log);
  return log;
}
}

#endif
