/**
 * @class   vtkFisheyeParallel
 * @brief   A small parallel-for on a persistent std::thread pool for the lens' per-pixel loops.
 *
 * ParaView 5.11's VTK defaults vtkSMPTools to its Sequential backend and pvpython caps
 * vtkMultiThreader at one thread, so a lens that relied on either would run on one core in
 * ParaView. The lens loops therefore choose their threads themselves: For() runs fn on blocks of
 * [begin, end) on up to `threads` threads (0 = all hardware threads), the calling thread
 * included. The other threads are workers of one process-wide pool, started on first use and
 * asleep between calls (a lens move makes several calls; starting threads for each cost more
 * than some of the loops). Blocks are handed out one at a time from a shared counter, so a
 * thread that the system runs late (another process on the machine, the GUI's render thread)
 * takes fewer blocks instead of holding up the call; a worker that wakes after the blocks are
 * gone does nothing. Small ranges run inline, and so does a For() called from inside fn or
 * while another thread's For() has the pool. If fn throws, no further blocks are started and
 * For() rethrows the first exception on the calling thread once every thread has left fn.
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
   * Number of threads For() uses for a request of `threads`: `threads` itself when > 0; for 0
   * the hardware threads shared among the MPI ranks of this node (GetRanksOnNode()), at least
   * one, so that several pvbatch / pvserver ranks per node do not oversubscribe its cores.
   */
  static int ResolveThreads(int threads);

  /**
   * Number of MPI ranks on this node as the MPI launcher says (Open MPI's
   * OMPI_COMM_WORLD_LOCAL_SIZE, MPICH / Hydra's MPI_LOCALNRANKS, Slurm's
   * SLURM_NTASKS_PER_NODE); 1 outside MPI.
   */
  static int GetRanksOnNode();

  /**
   * Run fn(blockBegin, blockEnd) over [begin, end) on up to `threads` threads; blocks hold at
   * least `minChunk` items (except the last). Returns when all blocks are done.
   */
  static void For(vtkIdType begin, vtkIdType end, int threads, vtkIdType minChunk,
    const std::function<void(vtkIdType, vtkIdType)>& fn);
};

#endif
