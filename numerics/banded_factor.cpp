#include "numerics/banded_factor.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <stdexcept>

// LAPACK's Fortran interface (reference LAPACK 3.11 or OpenBLAS); the trailing size_t is the
// hidden length of each character argument (gfortran's calling convention).
extern "C" {
void dpttrf_(const int* n, double* d, double* e, int* info);
void dpttrs_(const int* n, const int* nrhs, const double* d, const double* e, double* b,
             const int* ldb, int* info);
void dpbtrf_(const char* uplo, const int* n, const int* kd, double* ab, const int* ldab, int* info,
             std::size_t uplo_len);
void dpbtrs_(const char* uplo, const int* n, const int* kd, const int* nrhs, const double* ab,
             const int* ldab, double* b, const int* ldb, int* info, std::size_t uplo_len);
void dgbtrf_(const int* m, const int* n, const int* kl, const int* ku, double* ab, const int* ldab,
             int* ipiv, int* info);
void dgbtrs_(const char* trans, const int* n, const int* kl, const int* ku, const int* nrhs,
             const double* ab, const int* ldab, const int* ipiv, double* b, const int* ldb,
             int* info, std::size_t trans_len);
}

namespace vmbeam::numerics {

Band band_of(const Eigen::SparseMatrix<double>& pattern) {
  Band band;
  const int* outer = pattern.outerIndexPtr();
  const int* inner = pattern.innerIndexPtr();
  for (int j = 0; j < static_cast<int>(pattern.cols()); ++j) {
    for (int p = outer[j]; p < outer[j + 1]; ++p) {
      band.lower = std::max(band.lower, inner[p] - j);
      band.upper = std::max(band.upper, j - inner[p]);
    }
  }
  return band;
}

void BandedFactor::analyze(const Eigen::SparseMatrix<double>& pattern, Kind kind, Kernel kernel) {
  if (pattern.rows() != pattern.cols() || !pattern.isCompressed()) {
    throw std::invalid_argument("BandedFactor::analyze: the pattern must be square and compressed");
  }
  kind_ = kind;
  n_ = static_cast<int>(pattern.rows());
  band_ = band_of(pattern);
  const int kd = std::max(band_.lower, band_.upper);
  if (kind_ == Kind::tridiagonal && kd > 1) {
    throw std::invalid_argument("BandedFactor::analyze: a tridiagonal factor of a pattern of half-bandwidth " +
                                std::to_string(kd));
  }
  switch (kind_) {
    case Kind::tridiagonal: ldab_ = 1; break;
    case Kind::cholesky: ldab_ = kd + 1; break;
    case Kind::lu: ldab_ = 2 * band_.lower + band_.upper + 1; break;
  }
  ab_.assign(static_cast<std::size_t>(ldab_) * std::max(n_, 1) + (kind_ == Kind::tridiagonal ? n_ : 0), 0.0);
  ipiv_.assign(kind_ == Kind::lu ? static_cast<std::size_t>(n_) : 0, 0);
  inv_d_.assign(static_cast<std::size_t>(n_), 0.0);
  position_.assign(static_cast<std::size_t>(pattern.nonZeros()), -1);
  const int* outer = pattern.outerIndexPtr();
  const int* inner = pattern.innerIndexPtr();
  for (int j = 0; j < n_; ++j) {
    for (int p = outer[j]; p < outer[j + 1]; ++p) {
      const int i = inner[p];
      switch (kind_) {
        case Kind::tridiagonal:  // d_j = a_jj at j, e_j = a_{j+1,j} at n + j
          if (i == j) position_[p] = j;
          else if (i == j + 1) position_[p] = n_ + j;
          break;
        case Kind::cholesky:  // AB(1 + i - j, j) = A(i, j) for j <= i <= j + kd
          if (i >= j) position_[p] = j * ldab_ + (i - j);
          break;
        case Kind::lu:  // AB(kl + ku + 1 + i - j, j) = A(i, j); rows 1..kl hold the fill
          position_[p] = j * ldab_ + band_.lower + band_.upper + i - j;
          break;
      }
    }
  }
  source_.clear();
  target_.clear();
  for (std::size_t p = 0; p < position_.size(); ++p) {
    if (position_[p] >= 0) {
      source_.push_back(static_cast<int>(p));
      target_.push_back(position_[p]);
    }
  }
  lapack_ = kernel == Kernel::lapack || kind_ == Kind::lu || kd > 4;
  factored_ = false;
  clear_ = true;
}

int BandedFactor::factorize(const Eigen::SparseMatrix<double>& A) {
  if (A.nonZeros() != static_cast<Eigen::Index>(position_.size())) {
    throw std::invalid_argument("BandedFactor::factorize: the matrix is not on the analysed pattern");
  }
  factored_ = false;
  // A symmetric band has no fill outside the pattern's entries (an entry of L below the
  // pattern is a sum of products with a structural zero, so it stays exactly 0): only the
  // pattern's places are rewritten. LU's row interchanges fill the band, so it is cleared.
  if (clear_) std::fill(ab_.begin(), ab_.end(), 0.0);
  clear_ = kind_ == Kind::lu;
  const double* a = A.valuePtr();
  const int* src = source_.data();
  const int* dst = target_.data();
  double* ab = ab_.data();
  const std::size_t entries = source_.size();
  for (std::size_t k = 0; k < entries; ++k) ab[dst[k]] = a[src[k]];
  int info = 0;
  if (n_ == 0) return 0;
  if (!lapack_) {
    switch (ldab_ - 1) {
      case 0: info = kind_ == Kind::tridiagonal ? factor_tridiagonal() : factor_band<0>(); break;
      case 1: info = factor_band<1>(); break;
      case 2: info = factor_band<2>(); break;
      case 3: info = factor_band<3>(); break;
      case 4: info = factor_band<4>(); break;
    }
    if (info != 0) clear_ = true;
    factored_ = info == 0;
    return info;
  }
  switch (kind_) {
    case Kind::tridiagonal:
      dpttrf_(&n_, ab, ab + n_, &info);
      break;
    case Kind::cholesky: {
      const int kd = ldab_ - 1;
      dpbtrf_("L", &n_, &kd, ab, &ldab_, &info, 1);
      break;
    }
    case Kind::lu:
      dgbtrf_(&n_, &n_, &band_.lower, &band_.upper, ab, &ldab_, ipiv_.data(), &info);
      break;
  }
  if (info < 0) throw std::logic_error("BandedFactor: LAPACK refused argument " + std::to_string(-info));
  if (info != 0) clear_ = true;
  factored_ = info == 0;
  return info;
}

// L D L^T of a symmetric tridiagonal matrix, d in ab_[0, n), e in ab_[n, 2n - 1): on return
// d holds D, e the subdiagonal of the unit L and inv_d_ the reciprocals of D (dpttrf's
// recurrence, Golub & Van Loan Sec. 4.3.6). Returns k > 0 if the k-th pivot is not positive.
int BandedFactor::factor_tridiagonal() {
  double* __restrict d = ab_.data();
  double* __restrict e = d + n_;
  double* __restrict inv = inv_d_.data();
  for (int j = 0; j + 1 < n_; ++j) {
    if (!(d[j] > 0.0)) return j + 1;
    inv[j] = 1.0 / d[j];
    const double l = e[j] * inv[j];
    d[j + 1] -= l * e[j];
    e[j] = l;
  }
  if (!(d[n_ - 1] > 0.0)) return n_;
  inv[n_ - 1] = 1.0 / d[n_ - 1];
  return 0;
}

void BandedFactor::solve_tridiagonal(double* __restrict x) const {
  const double* __restrict l = ab_.data() + n_;
  const double* __restrict inv = inv_d_.data();
  for (int j = 1; j < n_; ++j) x[j] -= l[j - 1] * x[j - 1];
  x[n_ - 1] *= inv[n_ - 1];
  for (int j = n_ - 2; j >= 0; --j) x[j] = x[j] * inv[j] - l[j] * x[j + 1];
}

namespace {

// One column j of the band L D L^T (right-looking, as dpbtf2 but without the square roots):
// w = A(j+1 : j+kn, j) as updated so far, A(j+1+r, j+1+c) -= w_r w_c / d_j for c <= r, then
// l = w / d_j. Columns are KD + 1 apart in ab; kn < KD only in the last KD columns.
template <int KD, int KN>
inline void eliminate_column(double* col, double inv, int kn) {
  constexpr int ld = KD + 1;
  const int m = KN >= 0 ? KN : kn;  // KN >= 0: a compile-time count, the loops unroll
  double w[KD + 1];
  for (int r = 1; r <= m; ++r) w[r] = col[r];
  for (int c = 1; c <= m; ++c) {
    double* target = col + static_cast<std::size_t>(c) * ld;  // (j + c, j + c) on
    const double t = w[c] * inv;
    for (int r = c; r <= m; ++r) target[r - c] -= w[r] * t;
  }
  for (int r = 1; r <= m; ++r) col[r] = w[r] * inv;
}

}  // namespace

// Band L D L^T in LAPACK's lower band storage (d_j on the diagonal place, L's unit-diagonal
// columns below it), column by column (Golub & Van Loan Alg. 4.1.2 restricted to the band, the
// algorithm of dpbtf2 with D kept apart so that no square root or division is in the solves).
// Returns k > 0 if the k-th pivot is not positive (the leading k x k minor is not positive
// definite, as dpbtrf's info).
template <int KD>
int BandedFactor::factor_band() {
  constexpr int ld = KD + 1;
  double* ab = ab_.data();
  double* inv_d = inv_d_.data();
  const int interior = std::max(n_ - KD, 0);
  for (int j = 0; j < n_; ++j) {
    double* col = ab + static_cast<std::size_t>(j) * ld;
    if (!(col[0] > 0.0)) return j + 1;
    const double inv = 1.0 / col[0];
    inv_d[j] = inv;
    if (j < interior) eliminate_column<KD, KD>(col, inv, KD);
    else eliminate_column<KD, -1>(col, inv, n_ - 1 - j);
  }
  return 0;
}

// L y = b forward (unit L, by columns), z = D^-1 y, L^T x = z backward (by rows of L^T).
template <int KD>
void BandedFactor::solve_band(double* __restrict x) const {
  constexpr int ld = KD + 1;
  const double* __restrict ab = ab_.data();
  const double* __restrict inv_d = inv_d_.data();
  const int interior = std::max(n_ - KD, 0);
  for (int j = 0; j < interior; ++j) {
    const double* col = ab + static_cast<std::size_t>(j) * ld;
    const double xj = x[j];
    for (int r = 1; r <= KD; ++r) x[j + r] -= col[r] * xj;
    x[j] = xj * inv_d[j];
  }
  for (int j = interior; j < n_; ++j) {
    const double* col = ab + static_cast<std::size_t>(j) * ld;
    const double xj = x[j];
    for (int r = 1; r < n_ - j; ++r) x[j + r] -= col[r] * xj;
    x[j] = xj * inv_d[j];
  }
  for (int j = n_ - 1; j >= interior; --j) {
    const double* col = ab + static_cast<std::size_t>(j) * ld;
    double sum = x[j];
    for (int r = 1; r < n_ - j; ++r) sum -= col[r] * x[j + r];
    x[j] = sum;
  }
  for (int j = interior - 1; j >= 0; --j) {
    const double* col = ab + static_cast<std::size_t>(j) * ld;
    double sum = x[j];
    for (int r = 1; r <= KD; ++r) sum -= col[r] * x[j + r];
    x[j] = sum;
  }
}

void BandedFactor::solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) {
  if (!factored_) throw std::logic_error("BandedFactor::solve: no valid factorization");
  if (&x != &b) x = b;  // sizes match: a copy, no allocation
  if (n_ == 0) return;
  if (!lapack_) {
    if (kind_ == Kind::tridiagonal) {
      solve_tridiagonal(x.data());
      return;
    }
    switch (ldab_ - 1) {
      case 0: solve_band<0>(x.data()); break;
      case 1: solve_band<1>(x.data()); break;
      case 2: solve_band<2>(x.data()); break;
      case 3: solve_band<3>(x.data()); break;
      case 4: solve_band<4>(x.data()); break;
    }
    return;
  }
  const int one = 1;
  int info = 0;
  switch (kind_) {
    case Kind::tridiagonal:
      dpttrs_(&n_, &one, ab_.data(), ab_.data() + n_, x.data(), &n_, &info);
      break;
    case Kind::cholesky: {
      const int kd = ldab_ - 1;
      dpbtrs_("L", &n_, &kd, &one, ab_.data(), &ldab_, x.data(), &n_, &info, 1);
      break;
    }
    case Kind::lu:
      dgbtrs_("N", &n_, &band_.lower, &band_.upper, &one, ab_.data(), &ldab_, ipiv_.data(), x.data(),
              &n_, &info, 1);
      break;
  }
  if (info != 0) throw std::logic_error("BandedFactor: LAPACK refused argument " + std::to_string(-info));
}

}  // namespace vmbeam::numerics
