#pragma once
// Jobs run one at a time, in submission order, on a worker thread (or at
// once on the caller's when disabled): work whose result is read only later,
// such as scan insertion or the evaluation's observed-area raster. The order
// is fixed, so the result does not depend on threads or timing.

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <functional>
#include <mutex>
#include <thread>

namespace fpx::explorer {

class OrderedWorker {
 public:
  /// `background`: run the jobs on a worker thread; `max_queued`: submit
  /// waits while this many jobs are pending (keeps the memory flat) [-].
  explicit OrderedWorker(bool background, std::size_t max_queued = 4);
  ~OrderedWorker();  ///< finishes the pending jobs
  OrderedWorker(const OrderedWorker&) = delete;
  OrderedWorker& operator=(const OrderedWorker&) = delete;

  void submit(std::function<void()> job);
  /// Waits until every submitted job has run (the worker keeps running).
  void drain();
  /// Waits until every submitted job has run and stops the worker.
  void finish();

 private:
  void run();

  std::size_t max_queued_;
  std::mutex mutex_;
  std::condition_variable ready_, space_;
  std::deque<std::function<void()>> queue_;
  bool done_ = false;
  bool busy_ = false;  // a job is running
  std::thread worker_;
};

}  // namespace fpx::explorer
