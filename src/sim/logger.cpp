#include "rodyn/sim/logger.hpp"

#include <cmath>

#include "rodyn/core/error.hpp"

namespace rodyn {

namespace {
// Longest formatted number: "-1.23456789012e-308" (19) + separator.
constexpr std::size_t kMaxCellChars = 32;
}  // namespace

CsvLogger::CsvLogger(const std::string& path, double flush_interval_s)
    : path_(path), flush_interval_s_(flush_interval_s) {
  file_ = std::fopen(path.c_str(), "w");
  if (file_ == nullptr) throw StateError("CsvLogger: cannot open '" + path + "' for writing");
  last_flush_ = std::chrono::steady_clock::now();
}

CsvLogger::~CsvLogger() {
  if (file_ != nullptr) std::fclose(file_);
}

void CsvLogger::begin(const std::vector<std::string>& columns) {
  ncols_ = columns.size();
  buffer_.assign(ncols_ * kMaxCellChars + 2, '\0');
  for (std::size_t i = 0; i < columns.size(); ++i) {
    if (i > 0) std::fputc(',', file_);
    std::fputs(columns[i].c_str(), file_);
  }
  std::fputc('\n', file_);
  std::fflush(file_);
}

void CsvLogger::row(const double* values) {
  char* p = buffer_.data();
  char* const end = p + buffer_.size();
  for (std::size_t i = 0; i < ncols_; ++i) {
    const double x = values[i];
    const char* sep = i + 1 < ncols_ ? "," : "\n";
    int n;
    if (std::isnan(x)) n = std::snprintf(p, end - p, "nan%s", sep);
    else if (std::isinf(x)) n = std::snprintf(p, end - p, "%sinf%s", x < 0 ? "-" : "", sep);
    else n = std::snprintf(p, end - p, "%.12g%s", x, sep);
    p += n;
  }
  if (ncols_ == 0) *p++ = '\n';
  std::fwrite(buffer_.data(), 1, static_cast<std::size_t>(p - buffer_.data()), file_);
  ++rows_;
  const auto now = std::chrono::steady_clock::now();
  if (flush_interval_s_ <= 0.0 ||
      std::chrono::duration<double>(now - last_flush_).count() >= flush_interval_s_) {
    std::fflush(file_);
    last_flush_ = now;
  }
}

void CsvLogger::end() {
  if (file_ != nullptr) std::fflush(file_);
}

void MemoryLogger::begin(const std::vector<std::string>& cols) {
  columns = cols;
  rows.clear();
}

void MemoryLogger::row(const double* values) { rows.emplace_back(values, values + columns.size()); }

int MemoryLogger::column(const std::string& name) const {
  for (std::size_t i = 0; i < columns.size(); ++i)
    if (columns[i] == name) return static_cast<int>(i);
  return -1;
}

}  // namespace rodyn
