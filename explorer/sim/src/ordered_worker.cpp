#include "fpx/explorer/sim/ordered_worker.hpp"

#include <utility>

namespace fpx::explorer {

OrderedWorker::OrderedWorker(bool background, std::size_t max_queued) : max_queued_(max_queued) {
  if (background) worker_ = std::thread([this] { run(); });
}

OrderedWorker::~OrderedWorker() { finish(); }

void OrderedWorker::submit(std::function<void()> job) {
  if (!worker_.joinable()) {
    job();
    return;
  }
  std::unique_lock lock(mutex_);
  space_.wait(lock, [&] { return queue_.size() < max_queued_; });
  queue_.push_back(std::move(job));
  ready_.notify_one();
}

void OrderedWorker::drain() {
  if (!worker_.joinable()) return;
  std::unique_lock lock(mutex_);
  space_.wait(lock, [&] { return queue_.empty() && !busy_; });
}

void OrderedWorker::finish() {
  if (!worker_.joinable()) return;
  {
    std::lock_guard lock(mutex_);
    done_ = true;
  }
  ready_.notify_one();
  worker_.join();
}

void OrderedWorker::run() {
  while (true) {
    std::function<void()> job;
    {
      std::unique_lock lock(mutex_);
      ready_.wait(lock, [&] { return done_ || !queue_.empty(); });
      if (queue_.empty()) return;  // done and drained
      job = std::move(queue_.front());
      queue_.pop_front();
      busy_ = true;
    }
    job();
    {
      std::lock_guard lock(mutex_);
      busy_ = false;
    }
    space_.notify_all();
  }
}

}  // namespace fpx::explorer
