// history.csv's number text (app::history_number_text) against the C library's printf
// "%.12g", character for character, over the fast path's range and its edges.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "apps/output_sinks.h"

namespace {

std::string printf_text(double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.12g", x);
  return buf;
}

std::vector<double> samples() {
  std::vector<double> v = {0.0, -0.0, 1.0, -1.0, 2000.0, 36.4, 0.1, 1e-8, 1e21, 1e22, 123456789012.0,
                           1234567890123.0, 999999999999.0, 999999999999.5, 999999999999.49, 99999999999.95,
                           9.99999999999949e-5, 9.9999999999995e-5, 9.99999999999951e-5, 0.00012, 1e-4,
                           0.0001, 1e-5, 1e-300, 5e-324, 1e-15, 9.999999999999e-16, 1e38, 9.99999999999e37,
                           std::numeric_limits<double>::max(), std::numeric_limits<double>::min(),
                           std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
                           std::numeric_limits<double>::quiet_NaN(), 0.5, 2.5, 1e16, 4.9344e-6, 0.2,
                           40532.0, 1e11, 1e12, 1e-12, 123456789012.5, 0.0358746909965828};
  // Ties and near-ties of the twelfth digit: d.ddddddddddd5 10^j, exact or one ulp away.
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<long long> digits(100000000000LL, 999999999999LL);
  std::uniform_int_distribution<int> exponent(-15, 37);
  for (int k = 0; k < 20000; ++k) {
    const double tie = (static_cast<double>(digits(rng)) + 0.5) * std::pow(10.0, exponent(rng) - 11);
    v.push_back(tie);
    v.push_back(std::nextafter(tie, 0.0));
    v.push_back(std::nextafter(tie, 1e300));
    v.push_back(-tie);
  }
  // Integers and small binary fractions (exact ties in the fixed notation).
  for (int k = 0; k < 4000; ++k) v.push_back(std::ldexp(static_cast<double>(digits(rng)), -(k % 60)));
  std::uniform_real_distribution<double> mantissa(-10.0, 10.0);
  std::uniform_int_distribution<int> wide(-20, 40);
  for (int k = 0; k < 100000; ++k) v.push_back(mantissa(rng) * std::pow(10.0, wide(rng)));
  std::uniform_int_distribution<long long> bits(0, std::numeric_limits<long long>::max());
  for (int k = 0; k < 20000; ++k) {
    const long long b = bits(rng);
    double x;
    std::memcpy(&x, &b, sizeof x);
    v.push_back(x);
  }
  return v;
}

}  // namespace

TEST(HistoryText, SameTextAsPrintf) {
  int mismatches = 0;
  for (double x : samples()) {
    char buf[vmbeam::numerics::general_text_max];
    const std::string ours(buf, vmbeam::app::history_number_text(buf, x));
    const std::string ref = printf_text(x);
    if (ours != ref && ++mismatches < 10) ADD_FAILURE() << ours << " against " << ref;
  }
  EXPECT_EQ(mismatches, 0);
}
