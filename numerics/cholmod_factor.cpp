#include "numerics/cholmod_factor.h"

#include <algorithm>
#include <stdexcept>

namespace vmbeam::numerics {

CholmodFactor::CholmodFactor() {
  // Numerical code never prints: failures are reported by ok() and turned into exceptions.
  cholmod().print = 0;
}

CholmodFactor::~CholmodFactor() {
  // The handles belong to this object's cholmod_common, which the base destructor finishes.
  if (X_ != nullptr) cholmod_free_dense(&X_, &cholmod());
  if (Y_ != nullptr) cholmod_free_dense(&Y_, &cholmod());
  if (E_ != nullptr) cholmod_free_dense(&E_, &cholmod());
}

void CholmodFactor::analyze_full(const SparseMatrix& pattern) {
  const int n = static_cast<int>(pattern.rows());
  cholmod_common& common = cholmod();

  // 1. CHOLMOD's own choice of fill-reducing ordering (AMD, or METIS when it pays) on the
  //    lower triangle of the full pattern.
  cholmod_sparse A = Eigen::viewAsCholmod(pattern.selfadjointView<Eigen::Lower>());
  cholmod_factor* probe = cholmod_analyze(&A, &common);
  if (probe == nullptr) throw std::runtime_error("CholmodFactor: cholmod_analyze failed");
  const int* probe_perm = static_cast<const int*>(probe->Perm);
  perm_.assign(probe_perm, probe_perm + n);
  cholmod_free_factor(&probe, &common);

  // 2. The upper triangle of P A P' and, for every entry (i, j) of the full pattern, where its
  //    value goes (entries below the permuted diagonal are the mirror images and are skipped).
  std::vector<int> inverse(n);
  for (int k = 0; k < n; ++k) inverse[perm_[k]] = k;
  std::vector<Eigen::Triplet<double>> upper;
  const int* outer = pattern.outerIndexPtr();
  const int* inner = pattern.innerIndexPtr();
  long above = 0, below = 0;
  for (int j = 0; j < n; ++j) {
    for (int p = outer[j]; p < outer[j + 1]; ++p) {
      const int pi = inverse[inner[p]], pj = inverse[j];
      if (pi <= pj) upper.emplace_back(pi, pj, 0.0);
      if (pi < pj) ++above;
      if (pi > pj) ++below;
    }
  }
  if (above != below) {
    throw std::invalid_argument("CholmodFactor: the pattern is not in full symmetric storage");
  }
  U_.resize(n, n);
  U_.setFromTriplets(upper.begin(), upper.end());
  U_.makeCompressed();
  position_.assign(static_cast<std::size_t>(pattern.nonZeros()), -1);
  const int* u_outer = U_.outerIndexPtr();
  const int* u_inner = U_.innerIndexPtr();
  for (int j = 0; j < n; ++j) {
    for (int p = outer[j]; p < outer[j + 1]; ++p) {
      const int pi = inverse[inner[p]], pj = inverse[j];
      if (pi > pj) continue;
      const int* first = u_inner + u_outer[pj];
      const int* last = u_inner + u_outer[pj + 1];
      position_[p] = static_cast<int>(std::lower_bound(first, last, pi) - u_inner);
    }
  }
  bp_.setZero(n);

  // 3. Symbolic analysis of the permuted matrix in its own (natural) order; no postordering,
  //    which would reintroduce a permutation.
  common.nmethods = 1;
  common.method[0].ordering = CHOLMOD_NATURAL;
  common.postorder = 0;
  analyzePattern(U_);
}

void CholmodFactor::factorize_full(const SparseMatrix& A) {
  double* u = U_.valuePtr();
  const double* a = A.valuePtr();
  const Eigen::Index nnz = A.nonZeros();
  for (Eigen::Index p = 0; p < nnz; ++p) {
    if (position_[p] >= 0) u[position_[p]] = a[p];
  }
  factorize(U_);
}

bool CholmodFactor::ok() const {
  const cholmod_factor* L = this->m_cholmodFactor;
  if (!this->m_factorizationIsOk || L == nullptr || L->minor != L->n) return false;
  // CHOLMOD flags a failed LL' (supernodal or simplicial) through minor, but a simplicial LDL'
  // with negative pivots succeeds: the effective matrix must be positive definite, so check D,
  // the first entry of each column of L.
  if (!L->is_ll && !L->is_super) {
    const int* p = static_cast<const int*>(L->p);
    const double* x = static_cast<const double*>(L->x);
    for (size_t j = 0; j < L->n; ++j) {
      if (!(x[p[j]] > 0.0)) return false;
    }
  }
  return true;
}

Eigen::Index CholmodFactor::failed_pivot() const {
  const cholmod_factor* L = this->m_cholmodFactor;
  if (L == nullptr || ok()) return -1;
  // The factor is of P A P' in its natural order: position k is the caller's perm_[k].
  if (L->minor < L->n) return perm_[L->minor];
  if (!L->is_ll && !L->is_super) {
    const int* p = static_cast<const int*>(L->p);
    const double* x = static_cast<const double*>(L->x);
    for (size_t j = 0; j < L->n; ++j) {
      if (!(x[p[j]] > 0.0)) return perm_[j];
    }
  }
  return -1;
}

bool CholmodFactor::supernodal() const {
  return this->m_cholmodFactor != nullptr && this->m_cholmodFactor->is_super;
}

void CholmodFactor::solve_into(const Eigen::VectorXd& b, Eigen::VectorXd& x) {
  if (!ok()) throw std::logic_error("CholmodFactor::solve_into: no valid factorization");
  const Eigen::Index n = b.size();
  for (Eigen::Index k = 0; k < n; ++k) bp_[k] = b[perm_[k]];
  // A view of bp_, as Eigen's viewAsCholmod does it; cholmod_solve2 only reads B.
  cholmod_dense B;
  B.nrow = static_cast<size_t>(n);
  B.ncol = 1;
  B.nzmax = B.nrow;
  B.d = B.nrow;
  B.x = bp_.data();
  B.z = nullptr;
  B.xtype = CHOLMOD_REAL;
  B.dtype = CHOLMOD_DOUBLE;
  // cholmod_solve2 reuses a workspace only if it has exactly the shape requested
  // (cholmod_ensure_dense, CHOLMOD 3.0); the simplicial solve asks for Y of 4 x n, leading
  // dimension 4 (up to four right-hand sides at a time), but leaves it reshaped to 1 x n.
  // Restoring the shape avoids a free and an allocation per solve; the supernodal solve keeps
  // its Y and E shapes.
  const cholmod_factor* L = this->m_cholmodFactor;
  if (Y_ != nullptr && !L->is_super && Y_->nzmax >= 4 * L->n) {
    Y_->nrow = 4;
    Y_->ncol = L->n;
    Y_->d = 4;
  }
  if (!cholmod_solve2(CHOLMOD_A, this->m_cholmodFactor, &B, nullptr, &X_, nullptr, &Y_, &E_,
                      &cholmod())) {
    throw std::runtime_error("CholmodFactor::solve_into: cholmod_solve2 failed");
  }
  const double* xs = static_cast<const double*>(X_->x);
  for (Eigen::Index k = 0; k < n; ++k) x[perm_[k]] = xs[k];
}

}  // namespace vmbeam::numerics
