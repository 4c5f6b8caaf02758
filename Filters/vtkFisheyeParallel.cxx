#include "vtkFisheyeParallel.h"

#include <algorithm>
#include <thread>
#include <vector>

//------------------------------------------------------------------------------
int vtkFisheyeParallel::ResolveThreads(int threads)
{
  if (threads > 0)
  {
    return threads;
  }
  const unsigned int hw = std::thread::hardware_concurrency();
  return hw > 0 ? static_cast<int>(hw) : 1;
}

//------------------------------------------------------------------------------
void vtkFisheyeParallel::For(vtkIdType begin, vtkIdType end, int threads, vtkIdType minChunk,
  const std::function<void(vtkIdType, vtkIdType)>& fn)
{
  const vtkIdType n = end - begin;
  if (n <= 0)
  {
    return;
  }
  minChunk = std::max<vtkIdType>(1, minChunk);
  const vtkIdType maxChunks = std::max<vtkIdType>(1, n / minChunk);
  const int count = static_cast<int>(std::min<vtkIdType>(ResolveThreads(threads), maxChunks));
  if (count <= 1)
  {
    fn(begin, end);
    return;
  }
  std::vector<std::thread> workers;
  workers.reserve(count - 1);
  const auto chunkBegin = [&](int k) { return begin + n * k / count; };
  for (int k = 1; k < count; ++k)
  {
    workers.emplace_back(fn, chunkBegin(k), chunkBegin(k + 1));
  }
  fn(chunkBegin(0), chunkBegin(1));
  for (std::thread& worker : workers)
  {
    worker.join();
  }
}
