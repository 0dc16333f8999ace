#include "WorkerPool.h"

#include <algorithm>
#include <chrono>

namespace slicecast
{

int ResolveThreadCount(int requested)
{
  return requested > 0 ? requested
                       : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

WorkerPool::~WorkerPool()
{
  this->SetThreadCount(1);
}

void WorkerPool::SetThreadCount(int threads)
{
  threads = std::max(threads, 1);
  if (threads == this->ThreadCount())
  {
    return;
  }
  {
    std::lock_guard<std::mutex> guard(this->Lock);
    this->Stop = true;
  }
  this->Wake.notify_all();
  for (std::thread& t : this->Workers)
  {
    t.join();
  }
  this->Workers.clear();
  this->Stop = false;
  const unsigned generation = this->Generation; // new workers wait for the next Run
  for (int i = 1; i < threads; ++i)
  {
    this->Workers.emplace_back([this, i, generation] { this->Work(i, generation); });
  }
}

void WorkerPool::Run(
  int tasks, const std::function<void(int, int)>& task, const std::function<void()>& waiting)
{
  {
    std::lock_guard<std::mutex> guard(this->Lock);
    this->Task = &task;
    this->Tasks = tasks;
    this->Next = 0;
    this->Busy = static_cast<int>(this->Workers.size());
    ++this->Generation;
  }
  this->Wake.notify_all();
  this->Drain(0);
  std::unique_lock<std::mutex> lock(this->Lock);
  auto allDone = [this] { return this->Busy == 0; };
  if (waiting)
  {
    while (!this->Done.wait_for(lock, std::chrono::milliseconds(2), allDone))
    {
      lock.unlock();
      waiting();
      lock.lock();
    }
  }
  else
  {
    this->Done.wait(lock, allDone);
  }
  this->Task = nullptr;
  if (this->Failure)
  {
    std::exception_ptr failure = nullptr;
    std::swap(failure, this->Failure);
    lock.unlock();
    std::rethrow_exception(failure);
  }
}

// Takes tasks until none is left.
void WorkerPool::Drain(int thread)
{
  for (;;)
  {
    int index;
    {
      std::lock_guard<std::mutex> guard(this->Lock);
      if (this->Next >= this->Tasks)
      {
        return;
      }
      index = this->Next++;
    }
    try
    {
      (*this->Task)(index, thread);
    }
    catch (...)
    {
      // The first failure is kept for Run to rethrow; no further task starts.
      std::lock_guard<std::mutex> guard(this->Lock);
      if (!this->Failure)
        this->Failure = std::current_exception();
      this->Next = this->Tasks;
      return;
    }
  }
}

void WorkerPool::Work(int thread, unsigned seen)
{
  for (;;)
  {
    {
      std::unique_lock<std::mutex> lock(this->Lock);
      this->Wake.wait(lock, [&] { return this->Stop || this->Generation != seen; });
      if (this->Stop)
      {
        return;
      }
      seen = this->Generation;
    }
    this->Drain(thread);
    {
      std::lock_guard<std::mutex> guard(this->Lock);
      if (--this->Busy == 0)
      {
        this->Done.notify_one();
      }
    }
  }
}

} // namespace slicecast
