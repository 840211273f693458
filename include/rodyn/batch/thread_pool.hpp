#pragma once
/// A fixed pool of worker threads for data-parallel batches: parallel_for splits [0, n) into
/// one contiguous chunk per worker (the calling thread works chunk 0), so which worker computes
/// which item depends only on n and the pool size; exceptions thrown by a chunk are rethrown in
/// the caller (the first one, by worker order) after every chunk has finished.

#include <condition_variable>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace rodyn {

class ThreadPool {
 public:
  /// threads ≥ 1 workers in all (the caller and threads − 1 threads); 0: the hardware's count.
  /// @throws DomainError (threads < 0)
  explicit ThreadPool(int threads = 0);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  int threads() const { return threads_; }
  /// [begin, end) of worker w's chunk of n items.
  static void chunk(int n, int threads, int w, int& begin, int& end);
  /// Calls body(worker, begin, end) for every worker's chunk of [0, n) and waits for all.
  void parallel_for(int n, const std::function<void(int, int, int)>& body);

 private:
  void work(int w);

  int threads_ = 1;
  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable start_, done_;
  const std::function<void(int, int, int)>* body_ = nullptr;
  int n_ = 0;
  long generation_ = 0;
  int pending_ = 0;
  bool stop_ = false;
  std::vector<std::exception_ptr> errors_;
};

}  // namespace rodyn
