// LAPACK banded factorizations on a fixed band: tridiagonal L D L^T, banded Cholesky, banded LU.
#pragma once

#include <Eigen/SparseCore>
#include <vector>

namespace vmbeam::numerics {

/// Half-bandwidths of a square pattern in its own (natural) order: every stored (i, j) has
/// j - upper <= i <= j + lower.
struct Band {
  int lower = 0;
  int upper = 0;
};

/// The half-bandwidths of a compressed column-major pattern (its values are ignored).
Band band_of(const Eigen::SparseMatrix<double>& pattern);

/// A factorization of a matrix with a fixed pattern inside a band: a symmetric tridiagonal
/// matrix by L D L^T (LAPACK dpttrf / dpttrs), a symmetric band by L L^T of its lower band
/// (dpbtrf / dpbtrs), a general band by L U with partial pivoting inside the band, which widens
/// the upper band by the lower one (dgbtrf / dgbtrs) (Anderson et al., LAPACK Users' Guide,
/// 3rd ed., 1999, Sec. 2.4.3 and 5.3.3; Golub & Van Loan, Matrix Computations, 4th ed., 2013,
/// Alg. 4.3.5 and 4.3.6 for the band Cholesky and its solves).
///
/// The symmetric kinds with a half-bandwidth of at most 4 (the slender chain: 1 axial, 3
/// lateral) run in this file's own loops instead, with the bandwidth a compile-time constant:
/// dpttrf's L D L^T, and for a band the algorithm of the unblocked dpbtf2 with D kept apart
/// (L D L^T, no square roots, no divisions in the solves): Debian's reference BLAS makes each of
/// dpbtf2's two calls per column (dscal, dsyr) and dpbtrs's dtbsv cost more than the
/// arithmetic of a 3-wide band (docs/benchmark.md, "The linear solver and the banded floor").
/// Above a few dozen rows they eliminate from both ends towards the middle (a twisted order,
/// two independent dependency chains; banded_factor.cpp), since a narrow band's factorization
/// is bound by one pivot's latency, not by its arithmetic; a failed pivot is still reported
/// as LAPACK's (the first leading minor that is not positive definite).
/// Kernel::lapack forces LAPACK for every kind. analyze() maps every entry of the pattern to
/// its place in band storage once and sizes all storage; factorize() and solve() then
/// allocate nothing (LAPACK's band routines take no workspace).
class BandedFactor {
 public:
  /// What the matrix is and so which LAPACK routines factor it.
  enum class Kind {
    tridiagonal,  ///< symmetric positive definite, half-bandwidth <= 1: dpttrf (L D L^T)
    cholesky,     ///< symmetric positive definite band: dpbtrf (L L^T of the lower band)
    lu,           ///< general band: dgbtrf (L U with row interchanges)
  };

  /// Who factors and solves.
  enum class Kernel {
    automatic,  ///< this file's loops for a symmetric band of half-bandwidth <= 4, else LAPACK
    lapack,     ///< LAPACK always
  };

  /// Maps the pattern (compressed, square) to band storage for `kind`. The symmetric kinds
  /// read the lower triangle only (the caller checks symmetry); a pattern wider than one
  /// off-diagonal is refused for `tridiagonal`.
  void analyze(const Eigen::SparseMatrix<double>& pattern, Kind kind, Kernel kernel = Kernel::automatic);

  /// Copies A's values (on the analysed pattern) into the band and factors it. Returns 0 on
  /// success, or LAPACK's info k > 0: the k-th (1-based) pivot is not positive (symmetric
  /// kinds: A is not positive definite) or exactly zero (lu: A is singular).
  int factorize(const Eigen::SparseMatrix<double>& A);

  /// Solves A x = b with the last successful factor; x must be pre-sized (it may be b).
  void solve(const Eigen::VectorXd& b, Eigen::VectorXd& x);

  /// The kind analysed.
  Kind kind() const { return kind_; }
  /// The band of the analysed pattern.
  Band band() const { return band_; }
  /// True if LAPACK factors and solves (false: this file's loops).
  bool uses_lapack() const { return lapack_; }
  /// True if the refill copies each column's lower run of values as a block (every column's
  /// stored rows from the diagonal down are one run, as in a chain's band), false if it goes
  /// entry by entry through the place of each.
  bool loads_by_columns() const { return by_columns_; }

 private:
  int factor_kernel(int split);
  template <int KD>
  int factor_band(int split);
  template <int KD>
  void solve_band(double* __restrict x) const;
  int factor_tridiagonal(int split);
  void solve_tridiagonal(double* __restrict x) const;
  // Copies A's values (a) into their places in ab_.
  void load(const double* __restrict a);
  // load()'s column blocks for a band of leading dimension LD.
  template <int LD>
  void load_columns(const double* __restrict a, const int* __restrict first,
                    const unsigned char* __restrict count, double* __restrict ab) const;

  Kind kind_ = Kind::cholesky;
  Band band_;
  int n_ = 0;
  int ldab_ = 0;               // leading dimension of the band array
  std::vector<double> ab_;     // band storage (cholesky, lu), or d then e (tridiagonal)
  std::vector<int> position_;  // place in ab_ of each pattern entry, or -1 (other triangle)
  std::vector<int> source_, target_;  // the entries with a place: value index -> ab_ index (!by_columns_)
  // by_columns_: column j's lower values are a[run_first_[j] + t], t < run_count_[j], rows
  // j + t, so the refill reads one index per column instead of two per entry.
  bool by_columns_ = false;
  std::vector<int> run_first_;
  std::vector<unsigned char> run_count_;
  std::vector<int> ipiv_;      // lu's row interchanges
  std::vector<double> inv_d_;  // 1 / d_j of this file's L D L^T kernels
  int split_ = 0;       // first middle row of the kernels' twisted order, 0: natural order
  int split_used_ = 0;  // the order of the factor held now (a failed twisted one falls back)
  bool factored_ = false;
  bool lapack_ = true;
  bool clear_ = true;  // ab_ must be zeroed before the next refill (LU fill, or a failure)
  bool gaps_ = false;  // a column of the lower triangle has a gap between entries: it fills
};

}  // namespace vmbeam::numerics
