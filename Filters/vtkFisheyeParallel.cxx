#include "vtkFisheyeParallel.h"

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <cstdlib>
#include <exception>
#include <mutex>
#include <system_error>
#include <thread>
#include <vector>

namespace
{
// Set on the pool's workers and on a thread while it runs a For(): nested calls run inline.
thread_local bool InsideFor = false;

class Pool
{
public:
  ~Pool()
  {
    {
      std::lock_guard<std::mutex> lock(this->Mutex);
      this->Stop = true;
    }
    this->Wake.notify_all();
    for (std::thread& worker : this->Workers)
    {
      worker.join();
    }
  }

  // Serialises callers: false when another thread's For() has the pool.
  bool TryAcquire() { return this->Caller.try_lock(); }
  void Release() { this->Caller.unlock(); }

  // Run the blocks of [begin, end) on the caller and up to `helpers` workers. TryAcquire() first.
  void Run(vtkIdType begin, vtkIdType end, vtkIdType block, int helpers,
    const std::function<void(vtkIdType, vtkIdType)>& fn)
  {
    {
      std::lock_guard<std::mutex> lock(this->Mutex);
      try
      {
        while (static_cast<int>(this->Workers.size()) < helpers)
        {
          this->Workers.emplace_back([this] { this->Work(); });
        }
      }
      catch (const std::system_error&)
      {
        // No more threads to be had: run on those there are.
      }
      helpers = std::min(helpers, static_cast<int>(this->Workers.size()));
      this->Fn = &fn;
      this->Begin = begin;
      this->End = end;
      this->Block = block;
      this->Next.store(begin, std::memory_order_relaxed);
      this->Seats = helpers;
      ++this->Generation;
    }
    this->Wake.notify_all();
    this->Blocks();
    // Close the job to workers that have not joined it yet, then wait for those that have;
    // only then rethrow what a block threw (the workers use `fn` until they are done).
    std::exception_ptr error;
    {
      std::unique_lock<std::mutex> lock(this->Mutex);
      this->Seats = 0;
      this->Done.wait(lock, [this] { return this->Busy == 0; });
      this->Fn = nullptr;
      std::swap(error, this->Error);
    }
    if (error)
    {
      std::rethrow_exception(error);
    }
  }

private:
  void Blocks()
  {
    for (;;)
    {
      const vtkIdType b = this->Next.fetch_add(this->Block, std::memory_order_relaxed);
      if (b >= this->End)
      {
        return;
      }
      try
      {
        (*this->Fn)(b, std::min(this->End, b + this->Block));
      }
      catch (...)
      {
        // Keep the first exception for the caller and hand out no more blocks.
        std::lock_guard<std::mutex> lock(this->Mutex);
        if (!this->Error)
        {
          this->Error = std::current_exception();
        }
        this->Next.store(this->End, std::memory_order_relaxed);
        return;
      }
    }
  }

  void Work()
  {
    InsideFor = true;
    unsigned long long seen = 0;
    std::unique_lock<std::mutex> lock(this->Mutex);
    for (;;)
    {
      this->Wake.wait(lock, [&] { return this->Stop || this->Generation != seen; });
      if (this->Stop)
      {
        return;
      }
      seen = this->Generation;
      if (this->Seats <= 0)
      {
        continue; // enough workers joined, or the caller finished the job alone
      }
      --this->Seats;
      ++this->Busy;
      lock.unlock();
      this->Blocks();
      lock.lock();
      if (--this->Busy == 0)
      {
        this->Done.notify_one();
      }
    }
  }

  std::mutex Caller;
  std::mutex Mutex;
  std::condition_variable Wake;
  std::condition_variable Done;
  std::vector<std::thread> Workers;
  const std::function<void(vtkIdType, vtkIdType)>* Fn = nullptr;
  vtkIdType Begin = 0;
  vtkIdType End = 0;
  vtkIdType Block = 1;
  std::atomic<vtkIdType> Next{ 0 };
  int Seats = 0;
  int Busy = 0;
  std::exception_ptr Error;
  unsigned long long Generation = 0;
  bool Stop = false;
};

Pool& ThePool()
{
  static Pool pool;
  return pool;
}
}

//------------------------------------------------------------------------------
int vtkFisheyeParallel::ResolveThreads(int threads)
{
  if (threads > 0)
  {
    return threads;
  }
  const unsigned int hw = std::thread::hardware_concurrency();
  const int cores = hw > 0 ? static_cast<int>(hw) : 1;
  return std::max(1, cores / GetRanksOnNode());
}

//------------------------------------------------------------------------------
int vtkFisheyeParallel::GetRanksOnNode()
{
  for (const char* name :
    { "OMPI_COMM_WORLD_LOCAL_SIZE", "MPI_LOCALNRANKS", "SLURM_NTASKS_PER_NODE" })
  {
    if (const char* value = std::getenv(name))
    {
      char* end = nullptr;
      const long n = std::strtol(value, &end, 10);
      if (end != value && n > 0 && n < 1 << 20)
      {
        return static_cast<int>(n);
      }
    }
  }
  return 1;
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
  Pool& pool = ThePool();
  if (count <= 1 || InsideFor || !pool.TryAcquire())
  {
    fn(begin, end);
    return;
  }
  // About 8 blocks per thread: small enough to even out threads that start late.
  const vtkIdType block = std::max(minChunk, (n + 8 * count - 1) / (8 * count));
  // Leave the pool to the next caller even when a block throws.
  struct Session
  {
    Pool& Owner;
    Session(Pool& owner)
      : Owner(owner)
    {
      InsideFor = true;
    }
    ~Session()
    {
      InsideFor = false;
      this->Owner.Release();
    }
  } session(pool);
  pool.Run(begin, end, block, count - 1, fn);
}
