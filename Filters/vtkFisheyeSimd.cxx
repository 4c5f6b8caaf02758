#include "vtkFisheyeSimd.h"

#include <atomic>
#include <cstdlib>
#include <cstring>

namespace
{
int LevelFromEnvironment()
{
  const char* value = std::getenv("FISHEYE_LENS_SIMD");
  if (!value || !*value)
  {
    return vtkFisheyeSimd::AVX2;
  }
  for (int level = vtkFisheyeSimd::SCALAR; level <= vtkFisheyeSimd::AVX2; ++level)
  {
    if (std::strcmp(value, vtkFisheyeSimd::GetLevelName(level)) == 0)
    {
      return level;
    }
  }
  return vtkFisheyeSimd::AVX2;
}

std::atomic<int>& MaximumLevel()
{
  static std::atomic<int> maximum(LevelFromEnvironment());
  return maximum;
}
}

//------------------------------------------------------------------------------
int vtkFisheyeSimd::GetSupportedLevel()
{
#if defined(__GNUC__) && defined(__x86_64__)
  static const int supported = __builtin_cpu_supports("avx2") ? AVX2 : SCALAR;
  return supported;
#else
  return SCALAR;
#endif
}

//------------------------------------------------------------------------------
int vtkFisheyeSimd::GetLevel()
{
  const int supported = GetSupportedLevel();
  const int maximum = GetMaximumLevel();
  return supported < maximum ? supported : maximum;
}

//------------------------------------------------------------------------------
void vtkFisheyeSimd::SetMaximumLevel(int level)
{
  MaximumLevel() = level < SCALAR ? SCALAR : (level > AVX2 ? AVX2 : level);
}

//------------------------------------------------------------------------------
int vtkFisheyeSimd::GetMaximumLevel()
{
  return MaximumLevel();
}

//------------------------------------------------------------------------------
const char* vtkFisheyeSimd::GetLevelName(int level)
{
  switch (level)
  {
    case AVX2:
      return "avx2";
    default:
      return "scalar";
  }
}
