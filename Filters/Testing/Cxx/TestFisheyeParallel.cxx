// vtkFisheyeParallel: every index of the range is run exactly once on up to the requested
// threads, nested calls run inline, and an exception thrown by a block reaches the caller after
// all threads have left the block function, leaving the pool usable (no std::terminate, no
// deadlock, no lost pool).
#include "FisheyeTestUtilities.h"

#include "vtkFisheyeParallel.h"

#include <algorithm>

#include <thread>

#include <atomic>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

using namespace FisheyeTest;

namespace
{
// Runs For() over [0, n) with `threads` and checks that every index was visited exactly once.
bool CoversOnce(vtkIdType n, int threads, vtkIdType minChunk)
{
  std::vector<std::atomic<int>> visits(static_cast<size_t>(n));
  vtkFisheyeParallel::For(0, n, threads, minChunk,
    [&](vtkIdType b, vtkIdType e)
    {
      for (vtkIdType i = b; i < e; ++i)
      {
        ++visits[static_cast<size_t>(i)];
      }
    });
  for (const std::atomic<int>& v : visits)
  {
    if (v.load() != 1)
    {
      return false;
    }
  }
  return true;
}
}

int main()
{
  for (int threads : { 1, 2, 0, 7 })
  {
    Check(CoversOnce(100000, threads, 1),
      "every index once, threads " + std::to_string(threads) + ", chunk 1");
    Check(CoversOnce(1000, threads, 300),
      "every index once, threads " + std::to_string(threads) + ", chunk 300");
  }
  Check(CoversOnce(1, 2, 1), "a range of one");

  // Nested calls run inline and still cover their ranges.
  std::atomic<long long> nestedSum{ 0 };
  vtkFisheyeParallel::For(0, 64, 2, 1,
    [&](vtkIdType b, vtkIdType e)
    {
      for (vtkIdType i = b; i < e; ++i)
      {
        vtkFisheyeParallel::For(0, 100, 2, 1,
          [&](vtkIdType b2, vtkIdType e2)
          {
            for (vtkIdType j = b2; j < e2; ++j)
            {
              nestedSum += j;
            }
          });
      }
    });
  Check(nestedSum.load() == 64LL * 4950, "nested For: " + std::to_string(nestedSum.load()));

  // A throwing block: the caller gets the exception, the pool works afterwards.
  for (int round = 0; round < 3; ++round)
  {
    std::string caught;
    try
    {
      vtkFisheyeParallel::For(0, 100000, 2, 1,
        [&](vtkIdType b, vtkIdType e)
        {
          if (b <= 50000 && 50000 < e)
          {
            throw std::runtime_error("block with 50000");
          }
        });
    }
    catch (const std::runtime_error& error)
    {
      caught = error.what();
    }
    Check(caught == "block with 50000",
      "round " + std::to_string(round) + ": the block's exception reaches the caller");
    Check(CoversOnce(100000, 2, 1),
      "round " + std::to_string(round) + ": the pool works after an exception");
  }
  // NumberOfThreads 0 shares the node's cores among the MPI ranks on it.
  const int hw = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  for (const char* name :
    { "OMPI_COMM_WORLD_LOCAL_SIZE", "MPI_LOCALNRANKS", "SLURM_NTASKS_PER_NODE" })
  {
    unsetenv(name);
  }
  Check(vtkFisheyeParallel::GetRanksOnNode() == 1, "outside MPI: one rank on the node");
  Check(vtkFisheyeParallel::ResolveThreads(0) == hw, "outside MPI: 0 threads = all cores");
  setenv("OMPI_COMM_WORLD_LOCAL_SIZE", "2", 1);
  Check(vtkFisheyeParallel::GetRanksOnNode() == 2, "Open MPI, 2 local ranks");
  Check(vtkFisheyeParallel::ResolveThreads(0) == std::max(1, hw / 2),
    "2 ranks on the node: each takes half the cores");
  Check(vtkFisheyeParallel::ResolveThreads(3) == 3, "an explicit thread count is kept");
  unsetenv("OMPI_COMM_WORLD_LOCAL_SIZE");
  setenv("MPI_LOCALNRANKS", "1000", 1);
  Check(vtkFisheyeParallel::ResolveThreads(0) == 1, "more ranks than cores: one thread each");
  setenv("MPI_LOCALNRANKS", "garbage", 1);
  Check(vtkFisheyeParallel::GetRanksOnNode() == 1, "an unreadable rank count is ignored");
  unsetenv("MPI_LOCALNRANKS");

  std::cout << Failures() << " failed checks" << std::endl;
  return Failures() == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
