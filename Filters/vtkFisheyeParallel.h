/**
 * @class   vtkFisheyeParallel
 * @brief   A small parallel-for on std::thread for the lens' per-pixel loops.
 *
 * ParaView 5.11's VTK defaults vtkSMPTools to its Sequential backend and pvpython caps
 * vtkMultiThreader at one thread, so a lens that relied on either would run on one core in
 * ParaView. The lens loops therefore choose their threads themselves: For() splits [begin, end)
 * into contiguous chunks run on up to `threads` std::threads (0 = all hardware threads), the
 * calling thread taking the first chunk. Small ranges run inline.
 */

#ifndef vtkFisheyeParallel_h
#define vtkFisheyeParallel_h

#include "FisheyeLensFiltersModule.h" // for export macro
#include "vtkType.h"                  // for vtkIdType

#include <functional> // for std::function

class FISHEYELENSFILTERS_EXPORT vtkFisheyeParallel
{
public:
  /**
   * Number of threads For() uses for a request of `threads` (0 = hardware concurrency).
   */
  static int ResolveThreads(int threads);

  /**
   * Run fn(chunkBegin, chunkEnd) over [begin, end) on up to `threads` threads; chunks hold at
   * least `minChunk` items. Returns when all chunks are done.
   */
  static void For(vtkIdType begin, vtkIdType end, int threads, vtkIdType minChunk,
    const std::function<void(vtkIdType, vtkIdType)>& fn);
};

#endif
