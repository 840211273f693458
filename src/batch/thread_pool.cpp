// The thread pool (include/rodyn/batch/thread_pool.hpp).
#include "rodyn/batch/thread_pool.hpp"

#include <string>

#include "rodyn/core/error.hpp"

namespace rodyn {

ThreadPool::ThreadPool(int threads) {
  if (threads < 0)
    throw DomainError("ThreadPool: threads must be >= 0 (0: the hardware's count), got " +
                      std::to_string(threads));
  if (threads == 0) threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  threads_ = threads;
  errors_.resize(threads_);
  for (int w = 1; w < threads_; ++w) workers_.emplace_back([this, w] { work(w); });
}

ThreadPool::~ThreadPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  start_.notify_all();
  for (std::thread& t : workers_) t.join();
}

void ThreadPool::chunk(int n, int threads, int w, int& begin, int& end) {
  const long long b = static_cast<long long>(n) * w / threads;
  const long long e = static_cast<long long>(n) * (w + 1) / threads;
  begin = static_cast<int>(b);
  end = static_cast<int>(e);
}

void ThreadPool::work(int w) {
  long seen = 0;
  for (;;) {
    const std::function<void(int, int, int)>* body;
    int n;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      start_.wait(lock, [&] { return stop_ || generation_ != seen; });
      if (stop_) return;
      seen = generation_;
      body = body_;
      n = n_;
    }
    int begin, end;
    chunk(n, threads_, w, begin, end);
    try {
      if (begin < end) (*body)(w, begin, end);
    } catch (...) {
      errors_[w] = std::current_exception();
    }
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (--pending_ == 0) done_.notify_one();
    }
  }
}

void ThreadPool::parallel_for(int n, const std::function<void(int, int, int)>& body) {
  if (n <= 0) return;
  for (std::exception_ptr& e : errors_) e = nullptr;
  if (threads_ > 1) {
    std::lock_guard<std::mutex> lock(mutex_);
    body_ = &body;
    n_ = n;
    pending_ = threads_ - 1;
    ++generation_;
  }
  start_.notify_all();
  int begin, end;
  chunk(n, threads_, 0, begin, end);
  try {
    if (begin < end) body(0, begin, end);
  } catch (...) {
    errors_[0] = std::current_exception();
  }
  if (threads_ > 1) {
    std::unique_lock<std::mutex> lock(mutex_);
    done_.wait(lock, [&] { return pending_ == 0; });
  }
  for (const std::exception_ptr& e : errors_)
    if (e) std::rethrow_exception(e);
}

}  // namespace rodyn
