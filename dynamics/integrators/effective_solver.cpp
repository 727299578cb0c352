#include "dynamics/integrators/effective_solver.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>

#include "numerics/number_text.h"
#include "dynamics/integrators/pattern_ops.h"

namespace vmbeam::dyn {

namespace {

std::string matrix_description(const std::string& matrix) {
  if (matrix == "M") return "the mass matrix M";
  if (matrix == "C") return "the damping matrix C";
  if (matrix == "K") return "the stiffness matrix K";
  return "the effective matrix S = c_m M + c_c C + c_k K";
}


// max(|a|, |b|, sqrt|d_i| sqrt|d_j|): the scale an entry pair (a, b) is judged against (the
// square roots taken apart so that large diagonals do not overflow).
double entry_scale(double a, double b, double d_i, double d_j) {
  return std::max({std::abs(a), std::abs(b), std::sqrt(std::abs(d_i)) * std::sqrt(std::abs(d_j))});
}

// s = c_m m + c_c c + c_k k over the value arrays, with only the terms flagged.
template <bool UseM, bool UseC, bool UseK>
void combine(double* __restrict s, Eigen::Index nnz, double c_m, const double* __restrict m, double c_c,
             const double* __restrict c, double c_k, const double* __restrict k) {
  for (Eigen::Index i = 0; i < nnz; ++i) {
    double value = 0.0;
    if constexpr (UseM) value += c_m * m[i];
    if constexpr (UseC) value += c_c * c[i];
    if constexpr (UseK) value += c_k * k[i];
    s[i] = value;
  }
}

}  // namespace

NonSymmetricMatrixError::NonSymmetricMatrixError(const std::string& matrix, Eigen::Index row,
                                                 Eigen::Index col, double value,
                                                 double mirror_value, double asymmetry,
                                                 double tolerance)
    : LinearSolveError(
          matrix_description(matrix) + " is not symmetric: " + matrix + "(" + std::to_string(row) +
          ", " + std::to_string(col) + ") = " + numerics::number_text(value) + " but " + matrix +
          "(" + std::to_string(col) + ", " + std::to_string(row) + ") = " +
          numerics::number_text(mirror_value) + ", a difference of " +
          numerics::number_text(asymmetry) + " of the entry's scale (tolerance " +
          numerics::number_text(tolerance) +
          "); a Cholesky factor would solve a different system: a system with a skew or "
          "non-symmetric matrix declares itself non-symmetric, which selects an LU backend"),
      matrix_(matrix),
      row_(row),
      col_(col),
      value_(value),
      mirror_value_(mirror_value),
      asymmetry_(asymmetry),
      tolerance_(tolerance) {}

EffectiveSolver::EffectiveSolver(const SolverOptions& options)
    : options_(options) {
  if (!(options_.pcg_tolerance > 0.0)) {
    throw std::invalid_argument("SolverOptions.pcg_tolerance must be positive, got " +
                                numerics::number_text(options_.pcg_tolerance));
  }
  if (options_.max_pcg_iterations < 1) {
    throw std::invalid_argument("SolverOptions.max_pcg_iterations must be at least 1, got " +
                                std::to_string(options_.max_pcg_iterations));
  }
  if (!(options_.symmetry_tolerance >= 0.0)) {
    throw std::invalid_argument("SolverOptions.symmetry_tolerance must not be negative, got " +
                                numerics::number_text(options_.symmetry_tolerance));
  }
}

EffectiveSolver::~EffectiveSolver() = default;

bool EffectiveSolver::supernodal() const {
  return analyzed_ && factor_->backend() == SolverBackend::cholmod && !factor_->cheap_refactorization();
}

void EffectiveSolver::analyze(const SparseMatrix& pattern, bool symmetric) {
  if (pattern.rows() != pattern.cols() || !pattern.isCompressed()) {
    throw std::invalid_argument(
        "EffectiveSolver::analyze: the pattern must be square and compressed");
  }
  S_ = pattern;  // the working copies of the pattern, made once
  F_ = pattern;
  s_stale_ = false;
  const Eigen::Index n = S_.rows();
  // Where each entry's mirror image lives, so that set_matrix checks symmetry in one pass.
  const int* outer = S_.outerIndexPtr();
  const int* inner = S_.innerIndexPtr();
  auto position = [&](int row, int col) {
    const int* first = inner + outer[col];
    const int* last = inner + outer[col + 1];
    const int* it = std::lower_bound(first, last, row);
    if (it == last || *it != row) it = std::find(first, last, row);  // unsorted column
    return it == last ? -1 : static_cast<int>(it - inner);
  };
  pairs_.clear();
  unmirrored_.clear();
  diagonal_.assign(static_cast<std::size_t>(n), -1);
  for (int j = 0; j < static_cast<int>(n); ++j) {
    for (int p = outer[j]; p < outer[j + 1]; ++p) {
      const int i = inner[p];
      if (i == j) {
        diagonal_[j] = p;
      } else if (const int q = position(j, i); q < 0) {
        unmirrored_.push_back(p);
      } else if (i < j) {
        pairs_.push_back({p, q, -1, -1});
      }
    }
  }
  pair_p_.clear();
  pair_q_.clear();
  for (const MirrorPair& pq : pairs_) {
    pair_p_.push_back(pq.p);
    pair_q_.push_back(pq.q);
  }
  all_diagonals_ = true;
  for (MirrorPair& pq : pairs_) {
    const auto [i, j] = row_col(pq.p);
    pq.dp = diagonal_[i];
    pq.dq = diagonal_[j];
    all_diagonals_ = all_diagonals_ && pq.dp >= 0 && pq.dq >= 0;
  }
  r_.setZero(n);
  z_.setZero(n);
  p_.setZero(n);
  q_.setZero(n);
  const SolverBackend backend = options_.backend == SolverBackend::automatic
                                    ? choose_backend(S_, symmetric)
                                    : options_.backend;
  factor_ = make_linear_solver(backend);
  factor_->analyze(S_);
  stats_.backend = backend;
  check_symmetry_ = symmetric_backend(backend);
  policy_ = options_.refactor;
  if (policy_ == RefactorPolicy::automatic) {
    policy_ = factor_->cheap_refactorization() ? RefactorPolicy::every_change : RefactorPolicy::when_drifted;
  }
  if (!check_symmetry_) policy_ = RefactorPolicy::every_change;  // CG needs an SPD matrix
  analyzed_ = true;
  refused_ = false;
  factored_ = false;
  differs_from_factor_ = true;
  refactor_pending_ = false;
  solves_since_factor_ = 0;
}

void EffectiveSolver::require_pattern(const SparseMatrix& M, const SparseMatrix& C,
                                      const SparseMatrix& K) const {
  if (!analyzed_) throw std::logic_error("EffectiveSolver::set_matrix before analyze()");
  // Cheap per-step guard; the element-by-element pattern check belongs to set-up.
  if (M.nonZeros() != S_.nonZeros() || C.nonZeros() != S_.nonZeros() ||
      K.nonZeros() != S_.nonZeros()) {
    throw std::invalid_argument(
        "EffectiveSolver::set_matrix: matrices do not share the analysed pattern");
  }
}

void EffectiveSolver::set_matrix(double c_m, const SparseMatrix& M, double c_c,
                                 const SparseMatrix& C, double c_k, const SparseMatrix& K) {
  require_pattern(M, C, K);
  const Eigen::Index nnz = S_.nonZeros();
  double* s = S_.valuePtr();
  const double* m = M.valuePtr();
  const double* c = C.valuePtr();
  const double* k = K.valuePtr();
  // One loop per combination of non-zero coefficients, so that each vectorizes (a skipped
  // term is not read: 0 * inf would be a NaN).
  const int terms = (c_m != 0.0 ? 1 : 0) | (c_c != 0.0 ? 2 : 0) | (c_k != 0.0 ? 4 : 0);
  switch (terms) {
    case 0: std::fill(s, s + nnz, 0.0); break;
    case 1: combine<true, false, false>(s, nnz, c_m, m, c_c, c, c_k, k); break;
    case 2: combine<false, true, false>(s, nnz, c_m, m, c_c, c, c_k, k); break;
    case 3: combine<true, true, false>(s, nnz, c_m, m, c_c, c, c_k, k); break;
    case 4: combine<false, false, true>(s, nnz, c_m, m, c_c, c, c_k, k); break;
    case 5: combine<true, false, true>(s, nnz, c_m, m, c_c, c, c_k, k); break;
    case 6: combine<false, true, true>(s, nnz, c_m, m, c_c, c, c_k, k); break;
    default: combine<true, true, true>(s, nnz, c_m, m, c_c, c, c_k, k); break;
  }
  settle(c_m, M, c_c, C, c_k, K);
}

void EffectiveSolver::set_matrix_with_residual(double c_m, const SparseMatrix& M, const SparseMatrix& C,
                                               double c_k, const SparseMatrix& K,
                                               const ContiguousColumns& columns, const Eigen::VectorXd& f,
                                               const Eigen::VectorXd& x, Eigen::VectorXd& y) {
  require_pattern(M, C, K);
  const int n = static_cast<int>(K.cols());
  const bool large = static_cast<std::size_t>(S_.nonZeros()) * sizeof(double) > kFusedBytes;
  if (!large || c_m == 0.0 || c_k == 0.0 || !columns.contiguous() ||
      columns.first_rows().size() != static_cast<std::size_t>(n)) {
    symmetric_residual(columns, f, K, x, y);
    set_matrix(c_m, M, 0.0, C, c_k, K);
    return;
  }
  const int* __restrict outer = K.outerIndexPtr();
  const int* __restrict first = columns.first_rows().data();
  const double* __restrict m = M.valuePtr();
  const double* __restrict k = K.valuePtr();
  const double* __restrict xs = x.data();
  const double* __restrict fs = f.data();
  double* __restrict s = S_.valuePtr();
  double* __restrict ys = y.data();
  for (int j = 0; j < n; ++j) {
    const int begin = outer[j], count = outer[j + 1] - begin;
    const double* __restrict xx = xs + first[j];
    double sum = 0.0;
    for (int t = 0; t < count; ++t) {
      const double kt = k[begin + t];
      // combine's sums and symmetric_residual's, term for term.
      double value = 0.0;
      value += c_m * m[begin + t];
      value += c_k * kt;
      s[begin + t] = value;
      sum += kt * xx[t];
    }
    ys[j] = count == 0 ? fs[j] : fs[j] - sum;
  }
  settle(c_m, M, 0.0, C, c_k, K);
}

void EffectiveSolver::settle(double c_m, const SparseMatrix& M, double c_c, const SparseMatrix& C,
                             double c_k, const SparseMatrix& K) {
  const Eigen::Index nnz = S_.nonZeros();
  const double* s = S_.valuePtr();
  s_stale_ = false;
  coefficients_[0] = c_m;
  coefficients_[1] = c_c;
  coefficients_[2] = c_k;
  // Exact comparison on purpose: an unchanged matrix (constant mass, constant step) must reuse
  // its factor for a direct solve, anything else goes through PCG or a refactorization.
  differs_from_factor_ = !factored_;
  if (factored_) {
    const double* f = F_.valuePtr();
    for (Eigen::Index i = 0; i < nnz; ++i) {
      if (s[i] != f[i]) {
        differs_from_factor_ = true;
        break;
      }
    }
  }
  // A matrix equal to the factored one was checked when it was formed.
  refused_ = check_symmetry_ && differs_from_factor_ && !symmetric();
  if (refused_) throw_asymmetry(c_m, M, c_c, C, c_k, K);
}

// One branch-free pass over the mirrored pairs: |a - b| <= tol max(|a|, |b|, sqrt|d_i d_j|),
// compared in squares (no square root, no division; values below 1e150 do not overflow), then
// the entries without a mirror against zero. A NaN passes here (and fails the factorization).
bool EffectiveSolver::symmetric() const {
  const double* __restrict s = S_.valuePtr();
  const double tol2 = options_.symmetry_tolerance * options_.symmetry_tolerance;
  // A symmetric assembly gives mirror entries the same sums in the same order, so they are
  // usually equal to the last bit: that is checked first, in a third of the work of the
  // tolerance test (two loads per pair instead of four, no arithmetic), which runs only if
  // some pair differs.
  bool differ = false;
  const std::size_t pair_count = pair_p_.size();
  const int* __restrict pp = pair_p_.data();
  const int* __restrict pq = pair_q_.data();
  for (std::size_t k = 0; k < pair_count; ++k) differ |= s[pp[k]] != s[pq[k]];
  bool fail = false;
  if (!differ) {
    // Equal pairs pass whatever the tolerance (NaN pairs differ and are judged below).
  } else if (all_diagonals_) {
    const std::size_t count = pairs_.size();
    const MirrorPair* __restrict pairs = pairs_.data();
    for (std::size_t k = 0; k < count; ++k) {
      const double a = s[pairs[k].p], b = s[pairs[k].q];
      const double d = std::abs(s[pairs[k].dp] * s[pairs[k].dq]);
      const double e = a - b;
      fail |= e * e > tol2 * std::max(std::max(a * a, b * b), d);
    }
  } else {
    for (const MirrorPair& pq : pairs_) {
      const double a = s[pq.p], b = s[pq.q];
      const double d = (pq.dp >= 0 && pq.dq >= 0) ? s[pq.dp] * s[pq.dq] : 0.0;
      const double scale2 = std::max({a * a, b * b, std::abs(d)});
      fail |= (a - b) * (a - b) > tol2 * scale2;
    }
  }
  if (fail) return false;
  for (int p : unmirrored_) {
    if (s[p] != 0.0 && relative_asymmetry(s, p, -1) > options_.symmetry_tolerance) return false;
  }
  return true;
}

std::pair<int, int> EffectiveSolver::row_col(int p) const {
  const int* outer = S_.outerIndexPtr();
  const int j = static_cast<int>(std::upper_bound(outer, outer + S_.cols() + 1, p) - outer) - 1;
  return {S_.innerIndexPtr()[p], j};
}

double EffectiveSolver::relative_asymmetry(const double* v, int p, int q) const {
  const auto [i, j] = row_col(p);
  const double a = v[p];
  const double b = q >= 0 ? v[q] : 0.0;
  const double d_i = diagonal_[i] >= 0 ? v[diagonal_[i]] : 0.0;
  const double d_j = diagonal_[j] >= 0 ? v[diagonal_[j]] : 0.0;
  const double scale = entry_scale(a, b, d_i, d_j);
  return scale > 0.0 ? std::abs(a - b) / scale : 0.0;
}

// Only on failure: finds the entry of S with the largest relative asymmetry and the term of
// c_m M + c_c C + c_k K that contributes most to it.
void EffectiveSolver::throw_asymmetry(double c_m, const SparseMatrix& M, double c_c,
                                      const SparseMatrix& C, double c_k,
                                      const SparseMatrix& K) const {
  const double* s = S_.valuePtr();
  double worst = -1.0;
  MirrorPair at{-1, -1, -1, -1};
  auto consider = [&](int p, int q) {
    const double r = relative_asymmetry(s, p, q);
    if (r > worst) {
      worst = r;
      at = {p, q, -1, -1};
    }
  };
  for (const MirrorPair& pq : pairs_) consider(pq.p, pq.q);
  for (int p : unmirrored_) consider(p, -1);
  struct Term {
    const char* name;
    double c;
    const double* v;
  };
  const Term terms[3] = {{"M", c_m, M.valuePtr()}, {"C", c_c, C.valuePtr()}, {"K", c_k, K.valuePtr()}};
  const Term* culprit = nullptr;
  double largest = 0.0;
  for (const Term& t : terms) {
    if (t.c == 0.0) continue;
    const double contribution = std::abs(t.c * (t.v[at.p] - (at.q >= 0 ? t.v[at.q] : 0.0)));
    if (contribution > largest) {
      largest = contribution;
      culprit = &t;
    }
  }
  const double* v = culprit ? culprit->v : s;
  const auto [i, j] = row_col(at.p);
  throw NonSymmetricMatrixError(culprit ? culprit->name : "S", i, j, v[at.p],
                                at.q >= 0 ? v[at.q] : 0.0, relative_asymmetry(v, at.p, at.q),
                                options_.symmetry_tolerance);
}

bool EffectiveSolver::coefficients_drifted() const {
  for (int i = 0; i < 3; ++i) {
    const double now = coefficients_[i];
    const double then = factored_coefficients_[i];
    if (now == then) continue;
    if (then == 0.0 || std::abs(now - then) > options_.max_coefficient_change * std::abs(then)) {
      return true;
    }
  }
  return false;
}

void EffectiveSolver::refactor() {
  const FactorStatus status = factor_->factorize(S_);
  ++stats_.factorizations;
  if (!status.ok()) {
    factored_ = false;
    throw FactorizationError(
        factor_->backend(), status.failed_pivot,
        "the effective matrix c_m M + c_c C + c_k K (c_m = " + numerics::number_text(coefficients_[0]) +
            ", c_c = " + numerics::number_text(coefficients_[1]) +
            ", c_k = " + numerics::number_text(coefficients_[2]) + ")");
  }
  // The factored values are kept by swapping the two matrices' storage (no copy): S_ is
  // rewritten whole by the next set_matrix().
  S_.swap(F_);
  s_stale_ = true;
  for (int i = 0; i < 3; ++i) factored_coefficients_[i] = coefficients_[i];
  factored_ = true;
  differs_from_factor_ = false;
  refactor_pending_ = false;
  solves_since_factor_ = 0;
}

void EffectiveSolver::solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) {
  if (!analyzed_) throw std::logic_error("EffectiveSolver::solve before analyze()");
  if (refused_) throw std::logic_error("EffectiveSolver::solve after a refused set_matrix()");
  ++stats_.solves;
  stats_.last_iterations = 0;
  stats_.last_error_estimate = 0.0;
  if (differs_from_factor_) {
    const bool due =
        options_.refactor_interval > 0 && solves_since_factor_ + 1 >= options_.refactor_interval;
    if (!factored_ || policy_ == RefactorPolicy::every_change || refactor_pending_ || due ||
        coefficients_drifted()) {
      refactor();
    }
  }
  if (!differs_from_factor_) {
    factor_->solve(b, x);
    ++stats_.direct_solves;
    return;
  }
  ++solves_since_factor_;
  if (pcg(b, x)) {
    ++stats_.pcg_solves;
    if (stats_.last_iterations > options_.refactor_after_iterations) refactor_pending_ = true;
    return;
  }
  // The old factor is too far from S to converge in the allowed iterations: refactor now.
  refactor();
  factor_->solve(b, x);
  ++stats_.direct_solves;
}

// Preconditioned conjugate gradients (Hestenes & Stiefel 1952; Golub & Van Loan, 4th ed.,
// Alg. 11.5.1) with the Cholesky factor F of an earlier S as preconditioner. S changes by a
// small relative amount delta per step, so F^-1 S has its spectrum in about [1 - delta, 1 + delta]
// and each iteration gains a factor ~delta/4. The stopping test is MFEM's CGSolver one: the
// preconditioned residual sqrt(r' F^-1 r), which is the energy norm ||x - x*||_S up to the
// factor F ~ S, relative to its initial value sqrt(b' F^-1 b) ~ ||x*||_S. A normwise residual
// test would be fooled here: S = M + c K is dominated by the stiff part, and a residual that
// ignores a mass change entirely can look small against ||S|| ||x||. Returns false if it did
// not converge.
bool EffectiveSolver::pcg(const Eigen::VectorXd& b, Eigen::VectorXd& x) {
  x.setZero();
  r_ = b;
  factor_->solve(r_, z_);
  double rz = r_.dot(z_);
  const double rz0 = rz;
  if (!(rz0 > 0.0)) return rz0 == 0.0;  // b = 0 gives x = 0
  const double tol2 = options_.pcg_tolerance * options_.pcg_tolerance;
  p_ = z_;
  for (int it = 1; it <= options_.max_pcg_iterations; ++it) {
    multiply(S_, p_, q_);
    const double pq = p_.dot(q_);
    if (!(pq > 0.0)) break;  // S not positive definite along p, or breakdown
    const double alpha = rz / pq;
    x.noalias() += alpha * p_;
    r_.noalias() -= alpha * q_;
    factor_->solve(r_, z_);
    const double rz_new = r_.dot(z_);
    stats_.last_iterations = it;
    stats_.last_error_estimate = std::sqrt(std::max(rz_new, 0.0) / rz0);
    ++stats_.pcg_iterations;
    if (rz_new <= tol2 * rz0) return true;
    p_ = z_ + (rz_new / rz) * p_;
    rz = rz_new;
  }
  return false;
}

}  // namespace vmbeam::dyn
