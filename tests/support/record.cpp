#include "support/record.hpp"

#include <cstdio>
#include <sstream>

#include <gtest/gtest.h>

namespace rodyn {
namespace test {

void record(const char* key, double value) {
  std::ostringstream os;
  os << value;
  ::testing::Test::RecordProperty(key, os.str());
}

void record(const std::string& key, double value) { record(key.c_str(), value); }

std::string sci(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2e", x);
  return buf;
}

}  // namespace test
}  // namespace rodyn
