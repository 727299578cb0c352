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

namespace {

// The split point of the kernels' twisted order for n rows and half-bandwidth kd (the middle
// block is [split, split + kd)), or 0 (the natural order) when the matrix is too small for
// two chains to pay.
int twisted_split(int n, int kd) {
  if (kd < 1 || n < 4 * kd + 8) return 0;
  return (n - kd) / 2;
}

}  // namespace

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
  // Columns whose lower part is one run from the diagonal down: the refill copies each as a
  // block (at 1e5 elements the entry-by-entry index pairs are 6.4 MB read per refill).
  by_columns_ = kind_ != Kind::lu && ldab_ <= 255;
  run_first_.assign(by_columns_ ? static_cast<std::size_t>(n_) : 0, 0);
  run_count_.assign(by_columns_ ? static_cast<std::size_t>(n_) : 0, 0);
  for (int j = 0; j < n_ && by_columns_; ++j) {
    int count = 0;
    for (int p = outer[j]; p < outer[j + 1]; ++p) {
      const int i = inner[p];
      if (i < j) continue;
      if (count == 0) run_first_[j] = p;
      if (i != j + count || p != run_first_[j] + count) by_columns_ = false;
      ++count;
    }
    if (count == 0) by_columns_ = false;  // no diagonal entry
    run_count_[j] = static_cast<unsigned char>(count);
  }
  // The entry-by-entry map, for the patterns that are not column runs only.
  source_.clear();
  target_.clear();
  if (by_columns_) {
    source_.shrink_to_fit();
    target_.shrink_to_fit();
  } else {
    run_first_.clear();
    run_count_.clear();
    for (std::size_t p = 0; p < position_.size(); ++p) {
      if (position_[p] >= 0) {
        source_.push_back(static_cast<int>(p));
        target_.push_back(position_[p]);
      }
    }
  }
  // A gap inside a column's stored rows of the lower triangle (a place between two entries
  // of one column) lies inside the row envelope, where L D L^T fills: such a band is cleared
  // before each refill. Below a column's last entry there is no fill (the rows there start
  // further right), so a chain's columns, one run of rows each, need no clear.
  gaps_ = false;
  for (int j = 0; j < n_ && kind_ != Kind::lu; ++j) {
    int previous = -1;
    for (int p = outer[j]; p < outer[j + 1]; ++p) {
      const int i = inner[p];
      if (i < j) continue;
      if (previous >= 0 && i != previous + 1) gaps_ = true;
      previous = i;
    }
    if (previous >= 0 && previous != j && std::find(inner + outer[j], inner + outer[j + 1], j) == inner + outer[j + 1])
      gaps_ = true;  // no diagonal entry: the place (j, j) is a gap
  }
  lapack_ = kernel == Kernel::lapack || kind_ == Kind::lu || kd > 4;
  split_ = lapack_ ? 0 : twisted_split(n_, kind_ == Kind::tridiagonal ? 1 : ldab_ - 1);
  split_used_ = 0;
  factored_ = false;
  clear_ = true;
}

int BandedFactor::factorize(const Eigen::SparseMatrix<double>& A) {
  if (A.nonZeros() != static_cast<Eigen::Index>(position_.size())) {
    throw std::invalid_argument("BandedFactor::factorize: the matrix is not on the analysed pattern");
  }
  factored_ = false;
  // Only the pattern's places are rewritten where the factor leaves the others exactly 0: in
  // a symmetric band below each column's last entry (an entry of L there is a sum of products
  // with structural zeros). LU's row interchanges and the fill in a gap inside a column
  // (gaps_) write the other places, so such a band is cleared first.
  if (clear_ || gaps_) std::fill(ab_.begin(), ab_.end(), 0.0);
  clear_ = kind_ == Kind::lu;
  const double* a = A.valuePtr();
  double* ab = ab_.data();
  load(a);
  int info = 0;
  if (n_ == 0) return 0;
  if (!lapack_) {
    info = factor_kernel(split_);
    if (info != 0 && split_ > 0) {
      // The twisted order's failed pivot is not LAPACK's (the first leading minor that is not
      // positive definite): factor again in the natural order for that index. A matrix that
      // factors there after all (a borderline pivot) is solved with that factor. The band is
      // cleared first: past a zero pivot the twisted chains wrote 0 * inf into the places
      // outside the pattern, which a reload of the pattern's places would leave.
      std::fill(ab_.begin(), ab_.end(), 0.0);
      load(a);
      info = factor_kernel(0);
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

void BandedFactor::load(const double* __restrict a) {
  double* __restrict ab = ab_.data();
  if (!by_columns_) {
    const int* src = source_.data();
    const int* dst = target_.data();
    const std::size_t entries = source_.size();
    for (std::size_t k = 0; k < entries; ++k) ab[dst[k]] = a[src[k]];
    return;
  }
  const int* __restrict first = run_first_.data();
  const unsigned char* __restrict count = run_count_.data();
  if (kind_ == Kind::tridiagonal) {  // d_j at j, e_j at n + j
    for (int j = 0; j < n_; ++j) {
      ab[j] = a[first[j]];
      if (count[j] > 1) ab[n_ + j] = a[first[j] + 1];
    }
    return;
  }
  switch (ldab_) {  // the kernels' widths with a fixed-length copy of a full column
    case 1: load_columns<1>(a, first, count, ab); return;
    case 2: load_columns<2>(a, first, count, ab); return;
    case 3: load_columns<3>(a, first, count, ab); return;
    case 4: load_columns<4>(a, first, count, ab); return;
    case 5: load_columns<5>(a, first, count, ab); return;
  }
  for (int j = 0; j < n_; ++j) {  // AB(1 + i - j, j) = A(i, j)
    const double* __restrict from = a + first[j];
    double* __restrict to = ab + static_cast<std::size_t>(j) * ldab_;
    for (int t = 0; t < count[j]; ++t) to[t] = from[t];
  }
}

template <int LD>
void BandedFactor::load_columns(const double* __restrict a, const int* __restrict first,
                                const unsigned char* __restrict count, double* __restrict ab) const {
  for (int j = 0; j < n_; ++j, ab += LD) {  // AB(1 + i - j, j) = A(i, j)
    const double* __restrict from = a + first[j];
    if (count[j] == LD) {
      for (int t = 0; t < LD; ++t) ab[t] = from[t];
    } else {
      for (int t = 0; t < count[j]; ++t) ab[t] = from[t];
    }
  }
}

// The kernels factor in a twisted order (the twisted, "burn at both ends" factorization of a
// tridiagonal matrix, Parlett & Dhillon, Linear Algebra Appl. 267, 1997; here for a band): the rows
// [0, k) are eliminated downwards from the top, the rows [k + KD, n) upwards from the bottom,
// and the KD rows in between last. Both outer sets touch only themselves and the middle
// block (they are more than KD apart, so A has no entry between them), so the two
// eliminations are independent chains that the processor overlaps: the factorization of a
// narrow band is bound by the latency of one pivot's division and update feeding the next,
// not by its arithmetic. It is L D L^T of P A P^T for the order [0, k), then n - 1 down to
// k + KD, then [k, k + KD): P A P^T is positive definite with A, so its pivots are positive
// and the factorization is backward stable as Cholesky's is for any symmetric permutation
// (Higham, Accuracy and Stability of Numerical Algorithms, 2nd ed., 2002, Ch. 10); no entry
// falls outside the band. split = 0 factors in the
// natural order (dpttrf's and dpbtf2's), which is what reports LAPACK's failed pivot.
int BandedFactor::factor_kernel(int split) {
  split_used_ = split;
  if (kind_ == Kind::tridiagonal) return factor_tridiagonal(split);
  switch (ldab_ - 1) {
    case 0: return factor_band<0>(split);
    case 1: return factor_band<1>(split);
    case 2: return factor_band<2>(split);
    case 3: return factor_band<3>(split);
    case 4: return factor_band<4>(split);
  }
  throw std::logic_error("BandedFactor: no kernel for this bandwidth");
}

// L D L^T of a symmetric tridiagonal matrix, d in ab_[0, n), e in ab_[n, 2n - 1) (e_j =
// a_{j+1,j}): on return d holds D, e the off-diagonal of the unit factor (l_{j+1,j} above the
// split, u_{j,j+1} = l of the upward elimination below it) and inv_d_ the reciprocals of D
// (dpttrf's recurrence, Golub & Van Loan Sec. 4.3.6, run from both ends). Natural order
// (split = 0): returns k > 0 if the k-th pivot is not positive, as dpttrf's info; twisted: 1 if
// any pivot is not positive.
int BandedFactor::factor_tridiagonal(int split) {
  double* __restrict d = ab_.data();
  double* __restrict e = d + n_;
  double* __restrict inv = inv_d_.data();
  if (split == 0) {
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
  // Top rows [0, split) downwards, bottom rows (split, n) upwards; both end on d[split].
  const int bottom = n_ - 1 - split;
  const int both = std::min(split, bottom);
  bool ok = true;
  // The pivot chain d_{j+1} -= e_j^2 / d_j divides directly (as the band's eliminate_column).
  auto down = [&](int j) {
    ok &= d[j] > 0.0;
    inv[j] = 1.0 / d[j];
    const double ej = e[j];
    d[j + 1] -= (ej * ej) / d[j];
    e[j] = ej * inv[j];
  };
  auto up = [&](int j) {
    ok &= d[j] > 0.0;
    inv[j] = 1.0 / d[j];
    const double ej = e[j - 1];
    d[j - 1] -= (ej * ej) / d[j];
    e[j - 1] = ej * inv[j];
  };
  for (int s = 0; s < both; ++s) {
    down(s);
    up(n_ - 1 - s);
  }
  for (int j = both; j < split; ++j) down(j);
  for (int j = n_ - 1 - both; j > split; --j) up(j);
  ok &= d[split] > 0.0;
  if (!ok) return 1;  // some pivot failed: the caller refactors in the natural order
  inv[split] = 1.0 / d[split];
  return 0;
}

void BandedFactor::solve_tridiagonal(double* __restrict x) const {
  const double* __restrict l = ab_.data() + n_;
  const double* __restrict inv = inv_d_.data();
  const int split = split_used_;
  if (split == 0) {
    for (int j = 1; j < n_; ++j) x[j] -= l[j - 1] * x[j - 1];
    x[n_ - 1] *= inv[n_ - 1];
    for (int j = n_ - 2; j >= 0; --j) x[j] = x[j] * inv[j] - l[j] * x[j + 1];
    return;
  }
  const int bottom = n_ - 1 - split;
  const int both = std::min(split, bottom);
  // Forward: the unit factor's columns from both ends towards the split row. Each chain
  // carries its last value in a register (a store and reload would add the store-forwarding
  // latency to every link of the chain).
  double top = x[0], end = x[n_ - 1];
  for (int s = 0; s + 1 < both; ++s) {
    top = x[s + 1] - l[s] * top;
    x[s + 1] = top;
    end = x[n_ - 2 - s] - l[n_ - 2 - s] * end;
    x[n_ - 2 - s] = end;
  }
  // The last links may meet at the split row: through memory.
  for (int j = std::max(both - 1, 0); j < split; ++j) x[j + 1] -= l[j] * x[j];
  for (int j = n_ - std::max(both, 1); j > split; --j) x[j - 1] -= l[j - 1] * x[j];
  // D^-1 and the transposed factor, from the split row outwards.
  x[split] *= inv[split];
  top = end = x[split];
  for (int s = 1; s <= both; ++s) {
    top = x[split - s] * inv[split - s] - l[split - s] * top;
    x[split - s] = top;
    end = x[split + s] * inv[split + s] - l[split + s - 1] * end;
    x[split + s] = end;
  }
  for (int j = split - both - 1; j >= 0; --j) x[j] = x[j] * inv[j] - l[j] * x[j + 1];
  for (int j = split + both + 1; j < n_; ++j) x[j] = x[j] * inv[j] - l[j - 1] * x[j - 1];
}

namespace {

// One column j of the band L D L^T (right-looking, as dpbtf2 but without the square roots):
// w = A(j+1 : j+kn, j) as updated so far, A(j+1+r, j+1+c) -= w_r w_c / d_j for c <= r, then
// l = w / d_j. Columns are KD + 1 apart in ab; kn < KD only in the last KD columns.
// The next pivot, a_{j+1,j+1} -= w_1^2 / d_j, is divided directly rather than multiplied by
// the reciprocal: it is the one update on the chain from pivot to pivot, and a division there
// is one operation shorter (the reciprocal for the other multipliers runs beside it).
template <int KD, int KN>
inline void eliminate_column(double* col, double d, double inv, int kn) {
  if constexpr (KD == 0) return;  // a diagonal matrix: nothing below the pivots
  constexpr int ld = KD + 1;
  const int m = KN >= 0 ? KN : kn;  // KN >= 0: a compile-time count, the loops unroll
  double w[KD + 1];
  for (int r = 1; r <= m; ++r) w[r] = col[r];
  for (int c = 1; c <= m; ++c) {
    double* target = col + static_cast<std::size_t>(c) * ld;  // (j + c, j + c) on
    const double t = w[c] * inv;
    if (c == 1) target[0] -= (w[1] * w[1]) / d;
    else target[0] -= w[c] * t;
    for (int r = c + 1; r <= m; ++r) target[r - c] -= w[r] * t;
  }
  for (int r = 1; r <= m; ++r) col[r] = w[r] * inv;
}

// The same upwards: row j of the lower band, w_r = A(j, j - r) at ab[(j - r) ld + r],
// A(j - c, j - r) -= w_r w_c / d_j for c <= r (at ab[(j - r) ld + r - c]), then u = w / d_j in
// w's places. Rows j - KD .. j - 1 are all present (j >= KD).
template <int KD>
inline void eliminate_row(double* ab, int j, double d, double inv) {
  constexpr int ld = KD + 1;
  double w[KD + 1];
  for (int r = 1; r <= KD; ++r) w[r] = ab[static_cast<std::size_t>(j - r) * ld + r];
  for (int c = 1; c <= KD; ++c) {
    const double t = w[c] * inv;
    const double diagonal = c == 1 ? (w[1] * w[1]) / d : w[c] * t;  // as eliminate_column
    ab[static_cast<std::size_t>(j - c) * ld] -= diagonal;
    for (int r = c + 1; r <= KD; ++r) ab[static_cast<std::size_t>(j - r) * ld + (r - c)] -= w[r] * t;
  }
  for (int r = 1; r <= KD; ++r) ab[static_cast<std::size_t>(j - r) * ld + r] = w[r] * inv;
}

}  // namespace

// Band L D L^T in LAPACK's lower band storage (d_j on the diagonal place, the unit factor's
// entries below it), column by column (Golub & Van Loan Alg. 4.1.2 restricted to the band,
// the algorithm of dpbtf2 with D kept apart so that no square root or division is in the
// solves), in the twisted order of factor_kernel: the top columns [0, split) downwards, the
// bottom rows [split + KD, n) upwards (their multipliers u_{j-r,j} in the places of
// a_{j,j-r}), then the KD middle columns restricted to the middle block. Natural order
// (split = 0): returns k > 0 if the k-th pivot is not positive (the leading k x k minor is not
// positive definite, as dpbtrf's info); twisted: 1 if any pivot is not positive.
template <int KD>
int BandedFactor::factor_band(int split) {
  constexpr int ld = KD + 1;
  double* ab = ab_.data();
  double* inv_d = inv_d_.data();
  if (split == 0) {
    const int interior = std::max(n_ - KD, 0);
    for (int j = 0; j < n_; ++j) {
      double* col = ab + static_cast<std::size_t>(j) * ld;
      if (!(col[0] > 0.0)) return j + 1;
      const double inv = 1.0 / col[0];
      inv_d[j] = inv;
      if (j < interior) eliminate_column<KD, KD>(col, col[0], inv, KD);
      else eliminate_column<KD, -1>(col, col[0], inv, n_ - 1 - j);
    }
    return 0;
  }
  if constexpr (KD > 0) {
    const int mid_end = split + KD;  // the middle block is [split, mid_end)
    const int bottom = n_ - mid_end;
    const int both = std::min(split, bottom);
    bool ok = true;
    auto down = [&](int j) {
      double* col = ab + static_cast<std::size_t>(j) * ld;
      ok &= col[0] > 0.0;
      const double inv = 1.0 / col[0];
      inv_d[j] = inv;
      eliminate_column<KD, KD>(col, col[0], inv, KD);
    };
    auto up = [&](int j) {
      const double pivot = ab[static_cast<std::size_t>(j) * ld];
      ok &= pivot > 0.0;
      const double inv = 1.0 / pivot;
      inv_d[j] = inv;
      eliminate_row<KD>(ab, j, pivot, inv);
    };
    for (int s = 0; s < both; ++s) {
      down(s);
      up(n_ - 1 - s);
    }
    for (int j = both; j < split; ++j) down(j);
    for (int j = n_ - 1 - both; j >= mid_end; --j) up(j);
    for (int j = split; j < mid_end; ++j) {
      double* col = ab + static_cast<std::size_t>(j) * ld;
      ok &= col[0] > 0.0;
      const double inv = 1.0 / col[0];
      inv_d[j] = inv;
      eliminate_column<KD, -1>(col, col[0], inv, mid_end - 1 - j);
    }
    if (!ok) return 1;  // some pivot failed: the caller refactors in the natural order
  }
  return 0;
}

// L y = b forward (unit L, by columns), z = D^-1 y, L^T x = z backward (by rows of L^T), in
// the order of the factorization: both outer parts towards the middle block, then outwards.
template <int KD>
void BandedFactor::solve_band(double* __restrict x) const {
  constexpr int ld = KD + 1;
  const double* __restrict ab = ab_.data();
  const double* __restrict inv_d = inv_d_.data();
  const int split = split_used_;
  auto forward = [&](int j, int count) {  // column j of L, `count` rows below the diagonal
    const double* col = ab + static_cast<std::size_t>(j) * ld;
    const double xj = x[j];
    for (int r = 1; r <= count; ++r) x[j + r] -= col[r] * xj;
    x[j] = xj * inv_d[j];
  };
  auto backward = [&](int j, int count) {  // row j of L^T
    const double* col = ab + static_cast<std::size_t>(j) * ld;
    double sum = x[j];
    for (int r = 1; r <= count; ++r) sum -= col[r] * x[j + r];
    x[j] = sum;
  };
  if (split == 0) {
    const int interior = std::max(n_ - KD, 0);
    for (int j = 0; j < interior; ++j) forward(j, KD);
    for (int j = interior; j < n_; ++j) forward(j, n_ - 1 - j);
    for (int j = n_ - 1; j >= interior; --j) backward(j, n_ - 1 - j);
    for (int j = interior - 1; j >= 0; --j) backward(j, KD);
    return;
  }
  if constexpr (KD > 0) {
    // The bottom part's multipliers u_{j-r,j} sit at ab[(j - r) ld + r].
    auto forward_up = [&](int j) {
      const double xj = x[j];
      for (int r = 1; r <= KD; ++r) x[j - r] -= ab[static_cast<std::size_t>(j - r) * ld + r] * xj;
      x[j] = xj * inv_d[j];
    };
    auto backward_up = [&](int j) {
      double sum = x[j];
      for (int r = 1; r <= KD; ++r) sum -= ab[static_cast<std::size_t>(j - r) * ld + r] * x[j - r];
      x[j] = sum;
    };
    const int mid_end = split + KD;
    const int bottom = n_ - mid_end;
    const int both = std::min(split, bottom);
    // Forward, both ends towards the middle block. While neither chain reaches the middle
    // rows, each carries the KD values it is still updating in registers (a store and reload
    // would add the store-forwarding latency to every link of the chain): a[r] is x[j + r]
    // of the top chain's column j, c[r] x[j - r] of the bottom chain's row j.
    const int windowed = std::max(both - KD, 0);
    double a[KD], c[KD];
    for (int r = 0; r < KD; ++r) {
      a[r] = x[r];
      c[r] = x[n_ - 1 - r];
    }
    for (int s = 0; s < windowed; ++s) {
      const double* col = ab + static_cast<std::size_t>(s) * ld;
      const double xt = a[0];
      for (int r = 1; r < KD; ++r) a[r - 1] = a[r] - col[r] * xt;
      a[KD - 1] = x[s + KD] - col[KD] * xt;
      x[s] = xt * inv_d[s];
      const int j = n_ - 1 - s;
      const double xb = c[0];
      for (int r = 1; r < KD; ++r) c[r - 1] = c[r] - ab[static_cast<std::size_t>(j - r) * ld + r] * xb;
      c[KD - 1] = x[j - KD] - ab[static_cast<std::size_t>(j - KD) * ld + KD] * xb;
      x[j] = xb * inv_d[j];
    }
    for (int r = 0; r < KD; ++r) {
      x[windowed + r] = a[r];
      x[n_ - 1 - windowed - r] = c[r];
    }
    for (int j = windowed; j < split; ++j) forward(j, KD);
    for (int j = n_ - 1 - windowed; j >= mid_end; --j) forward_up(j);
    for (int j = split; j < mid_end; ++j) forward(j, mid_end - 1 - j);
    for (int j = mid_end - 1; j >= split; --j) backward(j, mid_end - 1 - j);
    // Backward, from the middle block outwards: a[r] is the final x[j + 1 + r] of the top
    // chain's row j, c[r] the final x[j - 1 - r] of the bottom chain's row j.
    for (int r = 0; r < KD; ++r) {
      a[r] = x[split + r];
      c[r] = x[mid_end - 1 - r];
    }
    for (int s = 1; s <= both; ++s) {
      const int i = split - s;
      const double* col = ab + static_cast<std::size_t>(i) * ld;
      double st = x[i];
      for (int r = KD; r >= 1; --r) st -= col[r] * a[r - 1];  // the newest value last
      for (int r = KD - 1; r >= 1; --r) a[r] = a[r - 1];
      a[0] = st;
      x[i] = st;
      const int j = mid_end - 1 + s;
      double sb = x[j];
      for (int r = KD; r >= 1; --r) sb -= ab[static_cast<std::size_t>(j - r) * ld + r] * c[r - 1];
      for (int r = KD - 1; r >= 1; --r) c[r] = c[r - 1];
      c[0] = sb;
      x[j] = sb;
    }
    for (int j = split - both - 1; j >= 0; --j) backward(j, KD);
    for (int j = mid_end + both; j < n_; ++j) backward_up(j);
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
