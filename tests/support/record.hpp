#pragma once
// Recording measured figures: achieved errors, settling times, rates go into the XML report
// (--gtest_output=xml) as test properties, never onto stdout (STYLE.md: no printing in tests).

#include <string>

namespace rodyn {
namespace test {

/// Records a measured value in the XML report as the property `key` (snake_case, naming the
/// quantity and its unit, e.g. "max_position_error_m"). Call it inside a test body or a helper
/// that a test calls; gtest attaches it to the running test.
void record(const char* key, double value);

/// record() with a key built at run time, e.g. record(std::string(name) + "_overshoot", x).
void record(const std::string& key, double value);

/// "%.2e" of x, for RecordProperty(key, sci(x)) where two digits of an error are enough.
std::string sci(double x);

}  // namespace test
}  // namespace rodyn
