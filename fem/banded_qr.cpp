#include "fem/banded_qr.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace vmbeam::fem {

BandedQR::BandedQR(int n, int bandwidth)
    : n_(n), w_(bandwidth), R_(static_cast<std::size_t>(n) * bandwidth, 0.0), row_(bandwidth, 0.0) {
  if (n < 1 || bandwidth < 1) throw std::invalid_argument("banded QR: empty matrix or band");
}

void BandedQR::reset() {
  std::fill(R_.begin(), R_.end(), 0.0);
  last_first_ = 0;
}

void BandedQR::add_row(int first, std::span<const double> values) {
  const int width = static_cast<int>(values.size());
  if (first < last_first_ || width > w_ || first < 0 || first + width > n_) {
    throw std::logic_error("banded QR: rows out of order or outside the band");
  }
  last_first_ = first;
  std::copy(values.begin(), values.end(), row_.begin());
  std::fill(row_.begin() + width, row_.end(), 0.0);
  // row_[k] is the entry in column j + k. Rows so far reach at most column first + w - 1,
  // so R(j, .) has no entry beyond it either and the row never leaves the window.
  const int last = std::min(n_, first + w_);
  for (int j = first; j < last; ++j) {
    const double b = row_[0];
    const int span = std::min(w_, n_ - j);
    double* Rj = &R_[static_cast<std::size_t>(j) * w_];
    if (b != 0.0) {
      const double a = Rj[0];
      const double rho = std::hypot(a, b);
      const double c = a / rho, s = b / rho;
      Rj[0] = rho;
      for (int k = 1; k < span; ++k) {
        const double rk = Rj[k], xk = row_[k];
        Rj[k] = c * rk + s * xk;
        row_[k] = c * xk - s * rk;
      }
    }
    // Entry j is now zero: move the window one column on.
    for (int k = 0; k + 1 < w_; ++k) row_[k] = row_[k + 1];
    row_[w_ - 1] = 0.0;
  }
}

double BandedQR::diagonal_ratio() const {
  double lo = std::abs(R_[0]), hi = lo;
  for (int i = 1; i < n_; ++i) {
    const double d = std::abs(R_[static_cast<std::size_t>(i) * w_]);
    lo = std::min(lo, d);
    hi = std::max(hi, d);
  }
  return hi > 0.0 ? lo / hi : 0.0;
}

void BandedQR::solve_transposed(Eigen::Ref<Eigen::VectorXd> x) const {
  // Forward: column i of R holds R(i - k, i) at (i - k) * w + k.
  for (int i = 0; i < n_; ++i) {
    double s = x[i];
    for (int k = 1; k < w_ && k <= i; ++k) s -= R_[static_cast<std::size_t>(i - k) * w_ + k] * x[i - k];
    x[i] = s / R_[static_cast<std::size_t>(i) * w_];
  }
}

void BandedQR::solve_triangular(Eigen::Ref<Eigen::VectorXd> x) const {
  for (int i = n_ - 1; i >= 0; --i) {
    const double* Ri = &R_[static_cast<std::size_t>(i) * w_];
    double s = x[i];
    for (int k = 1; k < w_ && i + k < n_; ++k) s -= Ri[k] * x[i + k];
    x[i] = s / Ri[0];
  }
}

void BandedQR::multiply_triangular(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> y) const {
  for (int i = 0; i < n_; ++i) {
    const double* Ri = &R_[static_cast<std::size_t>(i) * w_];
    double s = 0.0;
    for (int k = 0; k < w_ && i + k < n_; ++k) s += Ri[k] * x[i + k];
    y[i] = s;
  }
}

void BandedQR::multiply_transposed(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> y) const {
  for (int i = 0; i < n_; ++i) {
    double s = 0.0;
    for (int k = 0; k < w_ && k <= i; ++k) s += R_[static_cast<std::size_t>(i - k) * w_ + k] * x[i - k];
    y[i] = s;
  }
}

}  // namespace vmbeam::fem
