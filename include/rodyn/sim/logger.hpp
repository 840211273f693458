#pragma once
/// Streaming logs of a simulation: one row of numbers per logged step.

#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

namespace rodyn {

/// Receives the column names once, then one row per logged step. Simulator::run calls
/// begin(), row() for the initial state and every `log_every` steps (and the last state, also
/// after a divergence), then end() — also when it stops early.
class Logger {
 public:
  virtual ~Logger() = default;
  virtual void begin(const std::vector<std::string>& columns) = 0;
  /// `values` has columns.size() entries.
  virtual void row(const double* values) = 0;
  /// Makes everything written so far durable (called by run() before it returns).
  virtual void end() {}
};

/// CSV file: a header line of column names, then rows written with 12 significant digits
/// ("nan"/"inf" for non-finite values). Streamed: the file is flushed at least every
/// `flush_interval_s` of wall time (0: after every row), at end() and on destruction, so a
/// killed run keeps all rows up to the last flush and a divergence keeps every row.
/// row() formats into a preallocated buffer (no heap allocation).
class CsvLogger : public Logger {
 public:
  /// Opens (truncates) the file. @throws StateError naming the path when it cannot be opened.
  explicit CsvLogger(const std::string& path, double flush_interval_s = 0.02);
  ~CsvLogger() override;
  CsvLogger(const CsvLogger&) = delete;
  CsvLogger& operator=(const CsvLogger&) = delete;

  void begin(const std::vector<std::string>& columns) override;
  void row(const double* values) override;
  void end() override;

  const std::string& path() const { return path_; }
  long rows() const { return rows_; }  ///< data rows written

 private:
  std::string path_;
  std::FILE* file_ = nullptr;
  double flush_interval_s_;
  std::size_t ncols_ = 0;
  long rows_ = 0;
  std::vector<char> buffer_;
  std::chrono::steady_clock::time_point last_flush_;
};

/// Keeps the log in memory (tests, post-processing): columns and rows.
class MemoryLogger : public Logger {
 public:
  void begin(const std::vector<std::string>& columns) override;
  void row(const double* values) override;

  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
  /// Index of a column by name, or −1.
  int column(const std::string& name) const;
};

}  // namespace rodyn
