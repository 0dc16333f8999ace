// A small pool of threads that runs numbered tasks: the engine's only concurrency.
#pragma once

#include <condition_variable>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace slicecast
{

/// The threads a setting asks for (RenderSettings::Threads and the like): `requested` when it is
/// positive, else one per hardware thread, at least 1.
int ResolveThreadCount(int requested);

/// Runs tasks 0 .. n-1 on the calling thread and the pool's workers, each task on one
/// thread, handed out in order as threads become free; returns when all are done. Workers
/// are started once and wait between runs, so a frame starts no threads. Not reentrant:
/// one Run at a time.
class WorkerPool
{
public:
  WorkerPool() = default;
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  /// Threads taking part in Run, the caller included; at least 1.
  void SetThreadCount(int threads);
  int ThreadCount() const { return static_cast<int>(this->Workers.size()) + 1; }

  /// task(index, thread): thread is 0 for the caller, 1 .. ThreadCount() - 1 for workers.
  /// `waiting`, when given, is called on the calling thread about every two milliseconds
  /// once no task is left for it while workers still run theirs. A task that throws (say
  /// std::bad_alloc) stops the tasks not yet started; once the others have finished, Run
  /// rethrows the first exception on the calling thread.
  void Run(int tasks, const std::function<void(int, int)>& task,
    const std::function<void()>& waiting = nullptr);

private:
  void Work(int thread, unsigned seen);
  void Drain(int thread);

  std::vector<std::thread> Workers;
  std::mutex Lock;
  std::condition_variable Wake, Done;
  const std::function<void(int, int)>* Task = nullptr;
  int Tasks = 0, Next = 0, Busy = 0;
  std::exception_ptr Failure;
  unsigned Generation = 0;
  bool Stop = false;
};

} // namespace slicecast
