// The history row's number text (numerics::general_text, csv_line_text) against the C
// library's printf "%.*g" and a std::ostream at the same precision, digit for digit.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "numerics/csv_text.h"

namespace {

std::string printf_text(double x, int precision) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", precision, x);
  return buf;
}

std::string stream_text(double x, int precision) {
  std::ostringstream os;
  os.precision(precision);
  os << x;
  return os.str();
}

std::vector<double> samples() {
  std::vector<double> v = {0.0, -0.0, 1.0, -1.0, 2000.0, 36.4, 0.1, 1e-8, 1e21, 1e22, 123456789012.0,
                           1234567890123.0, 9.99999999999949e-5, 9.9999999999995e-5, 0.00012, 1e-300,
                           5e-324, std::numeric_limits<double>::max(), std::numeric_limits<double>::min(),
                           std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
                           0.5, 2.5, 1e16, 4.9344e-6};
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> mantissa(-10.0, 10.0);
  std::uniform_int_distribution<int> exponent(-310, 308);
  for (int k = 0; k < 20000; ++k) v.push_back(mantissa(rng) * std::pow(10.0, exponent(rng)));
  std::uniform_int_distribution<long long> bits(0, std::numeric_limits<long long>::max());
  for (int k = 0; k < 20000; ++k) {
    const long long b = bits(rng);
    double x;
    std::memcpy(&x, &b, sizeof x);
    if (std::isfinite(x)) v.push_back(x);
  }
  return v;
}

TEST(GeneralText, SameDigitsAsPrintfAndTheStream) {
  const std::vector<double> xs = samples();
  for (int precision : {1, 6, 12, 17}) {
    int mismatches = 0;
    for (double x : xs) {
      char buf[vmbeam::numerics::general_text_max];
      const std::string ours(buf, vmbeam::numerics::general_text(buf, x, precision));
      if (ours != printf_text(x, precision) || ours != stream_text(x, precision)) {
        if (++mismatches < 5)
          ADD_FAILURE() << "precision " << precision << ": " << ours << " against " << printf_text(x, precision);
      }
    }
    EXPECT_EQ(mismatches, 0) << "precision " << precision;
  }
}

TEST(GeneralText, CsvLineIsTheStreamsRow) {
  const std::vector<double> row = {4.9344e-6, 1.1, -0.0, 72800.0, 1e-300, -3.25e-12, 19.0};
  std::ostringstream os;
  os.precision(12);
  for (std::size_t i = 0; i < row.size(); ++i) os << (i ? "," : "") << row[i];
  os << '\n';
  std::vector<char> buf(row.size() * (vmbeam::numerics::general_text_max + 1) + 1);
  const char* end = vmbeam::numerics::csv_line_text(buf.data(), row, 12);
  EXPECT_EQ(std::string(static_cast<const char*>(buf.data()), end), os.str());
}

}  // namespace
