#include "fem/structural_matrices.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <map>
#include <stdexcept>

#include "numerics/gauss_legendre.h"

namespace vmbeam::fem {

namespace {

using Mat6 = Eigen::Matrix<double, 6, 6>;

// Element matrix of the field from its bar and beam parts; frame dof order per node is
// (u, y, theta), so the bar sits on local dofs {0, 3} and the beam on {1, 2, 4, 5}.
Mat6 field_matrix(Field f, const Mat2& bar, const Mat4& beam) {
  Mat6 k = Mat6::Zero();
  switch (f) {
    case Field::axial: k.topLeftCorner<2, 2>() = bar; break;
    case Field::lateral: k.topLeftCorner<4, 4>() = beam; break;
    case Field::frame: {
      constexpr int ba[2] = {0, 3};
      constexpr int be[4] = {1, 2, 4, 5};
      for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 2; ++j) k(ba[i], ba[j]) = bar(i, j);
      for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) k(be[i], be[j]) = beam(i, j);
      break;
    }
  }
  return k;
}

// The first k in [e, end) with x1[k] > x (end if none; std::upper_bound's answer): a few
// steps from e first, as a grain's breakpoints (a port grain's stations) are often a few
// elements apart, then a binary search over the rest.
int first_ending_after(const double* x1, int e, int end, double x) {
  const int stop = std::min(end, e + 8);
  int k = e;
  while (k < stop && !(x < x1[k])) ++k;
  if (k < stop || k == end) return k;
  return static_cast<int>(std::upper_bound(x1 + k, x1 + end, x) - x1);
}

}  // namespace

std::vector<double> element_gauss_points(const Mesh& mesh, const GaussRule& rule) {
  std::vector<double> x;
  x.reserve(static_cast<std::size_t>(mesh.element_count()) * rule.size());
  for (int e = 0; e < mesh.element_count(); ++e) {
    const double x0 = mesh.x[mesh.elements[e].n0];
    const double h = mesh.element_length(e);
    for (double s : rule.points) x.push_back(x0 + 0.5 * h * (s + 1.0));
  }
  return x;
}

LineMassSampler::LineMassSampler(const Body& body, int quadrature_points)
    : body_(body), nq_(quadrature_points) {
  x_ = element_gauss_points(body.mesh(), numerics::gauss_legendre(quadrature_points));
  m_.assign(x_.size(), 0.0);
  const Mesh& mesh = body.mesh();
  const std::size_t nq = static_cast<std::size_t>(nq_);
  for (int e = 0; e < mesh.element_count(); ++e) {
    const int k = mesh.elements[e].segment;
    if (runs_.empty() || runs_.back().segment != k)
      runs_.push_back({k, static_cast<std::size_t>(e) * nq, 0, nullptr});
    runs_.back().count += nq;
  }
  for (Run& run : runs_) {
    const auto first = x_.begin() + static_cast<std::ptrdiff_t>(run.first);
    run.grain = body.segment_grain(run.segment).point_sampler(
        std::vector<double>(first, first + static_cast<std::ptrdiff_t>(run.count)));
  }
}

void LineMassSampler::evaluate(double t, std::span<double> m) {
  if (m.size() != x_.size()) throw std::invalid_argument("line mass sampler: wrong output size");
  for (Run& run : runs_) {
    const std::span<double> out = m.subspan(run.first, run.count);
    run.grain->mass_at(t, out);
    const double m_case = body_.section(run.segment).case_mass;
    for (double& v : out) v = m_case + v;  // Body::line_mass's sum
  }
}

std::span<const double> LineMassSampler::at(double t) {
  if (!valid_ || t != t_) {
    evaluate(t, m_);
    t_ = t;
    valid_ = true;
  }
  return m_;
}

StructuralMatrices::StructuralMatrices(const Body& body, Field field, MassScheme scheme,
                                       int quadrature_points)
    : body_(body),
      assembler_(body.mesh(), field),
      scheme_(scheme),
      tables_(quadrature_points),
      xq_(element_gauss_points(body.mesh(), tables_.rule())),
      mq_(quadrature_points),
      xpiece_(quadrature_points),
      mq_all_(xq_.size()),
      block_(static_cast<std::size_t>(assembler_.element_dofs()) * assembler_.element_dofs()),
      sampler_(body, quadrature_points) {
  const Mesh& mesh = body.mesh();
  K_ = assembler_.zero_matrix();
  for (int e = 0; e < mesh.element_count(); ++e) {
    const double h = mesh.element_length(e);
    const Section& sec = body.element_section(e);
    assembler_.add(e, field_matrix(field, bar_stiffness(sec.EA(), h), beam_stiffness(sec.EI(), h)),
                   K_);
  }
  precompute_fast_paths();
}

void StructuralMatrices::precompute_fast_paths() {
  const Mesh& mesh = body_.mesh();
  const int nd = assembler_.element_dofs();
  const int nq = tables_.points();
  // Unit-force geometric stiffness (and the elastic block) of each element, in the assembler's
  // entry order, kept once per distinct (length, section): a uniform mesh has only a few distinct
  // lengths (its node coordinates' round-off), so the one-pass K refill of a step reads a table
  // set that stays in the first-level cache instead of element_count * nd^2 values from memory.
  if (has_lateral(field())) {
    const int ne = mesh.element_count();
    std::map<std::array<std::uint64_t, 3>, int> seen;
    const std::vector<double> ones(nq, 1.0);
    element_table_.resize(ne);
    unit_geometric_.clear();
    unit_elastic_.clear();
    for (int e = 0; e < ne; ++e) {
      const double h = mesh.element_length(e);
      const Section& sec = body_.element_section(e);
      const std::array<std::uint64_t, 3> key{std::bit_cast<std::uint64_t>(h),
                                             std::bit_cast<std::uint64_t>(sec.EA()),
                                             std::bit_cast<std::uint64_t>(sec.EI())};
      const auto [at, fresh] = seen.emplace(key, static_cast<int>(seen.size()));
      element_table_[e] = at->second;
      if (!fresh) continue;
      // Symmetric to the last bit (the table's quadrature sums are not: their products are
      // rounded in another order), so that every K from these has exactly symmetric mirror
      // entries and passes the effective solver's exact-equality check at once.
      const Mat6 g0 = field_matrix(field(), Mat2::Zero(), tables_.beam_geometric(ones.data(), h));
      const Mat6 g = 0.5 * (g0 + g0.transpose());
      const Mat6 k0 = field_matrix(field(), bar_stiffness(sec.EA(), h), beam_stiffness(sec.EI(), h));
      const Mat6 k = 0.5 * (k0 + k0.transpose());
      for (int b = 0; b < nd; ++b)
        for (int a = 0; a < nd; ++a) {
          unit_geometric_.push_back(g(a, b));
          unit_elastic_.push_back(k(a, b));
        }
    }
  }
  if (field() != Field::frame && assembler_.contiguous_columns()) {
    // Walk the elements in order, marking the values written: the one-pass refills need the
    // written values of each run to be its leading ones, and every value to be written.
    std::vector<unsigned char> written(static_cast<std::size_t>(K_.nonZeros()), 0);
    written_prefix_.assign(static_cast<std::size_t>(mesh.element_count()) * nd, 0);
    bool ok = true;
    for (int e = 0; e < mesh.element_count() && ok; ++e) {
      const int* start = assembler_.column_starts(e);
      for (int b = 0; b < nd; ++b) {
        int prefix = 0;
        while (prefix < nd && written[start[b] + prefix]) ++prefix;
        for (int a = prefix; a < nd; ++a) ok = ok && !written[start[b] + a];
        for (int a = 0; a < nd; ++a) written[start[b] + a] = 1;
        written_prefix_[static_cast<std::size_t>(e) * nd + b] = static_cast<unsigned char>(prefix);
      }
    }
    ok = ok && std::all_of(written.begin(), written.end(), [](unsigned char w) { return w != 0; });
    if (!ok) written_prefix_.clear();
  }
  // The chained consistent refill: runs of one grain along a chain of elements.
  chained_mass_ = scheme_ == MassScheme::consistent && !written_prefix_.empty();
  if (chained_mass_) {
    const int ne = mesh.element_count();
    x0_.resize(ne);
    x1_.resize(ne);
    h_.resize(ne);
    for (int e = 0; e < ne; ++e) {
      x0_[e] = mesh.x[mesh.elements[e].n0];
      x1_[e] = mesh.x[mesh.elements[e].n1];
      h_[e] = x1_[e] - x0_[e];
      const Grain* g = &body_.element_grain(e);
      if (mass_runs_.empty() || mass_runs_.back().grain != g || x0_[e] != x1_[e - 1]) mass_runs_.push_back({g, e, e});
      mass_runs_.back().end = e + 1;
    }
    sums_.resize(static_cast<std::size_t>(ne) * (field() == Field::lateral ? 10 : 3));
  }
  // The separable refill (class comment): the scheme's element mass of m_case + s(t) p(x)
  // is M(m_case) + s(t) M(p) when the scheme is linear in m (consistent, blended), and for
  // any scheme (all are homogeneous of degree one in m) when m is s(t) p(x) alone or
  // uniform in the segment.
  const bool linear_scheme = scheme_ == MassScheme::consistent || scheme_ == MassScheme::blended;
  separable_mass_ = true;
  for (int k = 0; k < body_.segment_count(); ++k) {
    const Grain& g = body_.segment_grain(k);
    if (g.uniform_in_x()) continue;
    if (!g.separable_in_time() || g.point_rate_count() > 0 ||
        !(linear_scheme || body_.section(k).case_mass == 0.0))
      separable_mass_ = false;
  }
  if (!separable_mass_) return;
  SparseMatrix M = assembler_.zero_matrix();
  add_point_masses(M);
  for (int k = 0; k < body_.segment_count(); ++k) {
    const double m_case = body_.section(k).case_mass;
    if (body_.segment_grain(k).uniform_in_x() || m_case == 0.0) continue;
    SparseMatrix C = assembler_.zero_matrix();
    fill_line_mass(0.0, [&](int e, double) { return mesh.elements[e].segment == k ? m_case : 0.0; }, false, false, C);
    for (Eigen::Index i = 0; i < M.nonZeros(); ++i) M.valuePtr()[i] += C.valuePtr()[i];
  }
  mass_constant_.assign(M.valuePtr(), M.valuePtr() + M.nonZeros());
  constant_is_zero_ = std::all_of(mass_constant_.begin(), mass_constant_.end(), [](double v) { return v == 0.0; });
  SparseMatrix U = assembler_.zero_matrix();
  for (int k = 0; k < body_.segment_count(); ++k) {
    const Grain& g = body_.segment_grain(k);
    MassTerm term;
    term.segment = k;
    term.uniform = g.uniform_in_x();
    Assembler::clear(U);
    if (term.uniform)
      fill_line_mass(0.0, [&](int e, double) { return mesh.elements[e].segment == k ? 1.0 : 0.0; }, false, false, U);
    else
      fill_line_mass(0.0, [&](int e, double x) { return mesh.elements[e].segment == k ? g.mass_profile(x) : 0.0; },
                     false, false, U);
    const double* u = U.valuePtr();
    const int nnz = static_cast<int>(U.nonZeros());
    int lo = 0, hi = nnz;
    while (lo < nnz && u[lo] == 0.0) ++lo;
    while (hi > lo && u[hi - 1] == 0.0) --hi;
    term.lo = lo;
    term.values.assign(u + lo, u + hi);
    mass_terms_.push_back(std::move(term));
  }
  mass_coef_.assign(mass_terms_.size(), 0.0);
  rate_coef_.assign(mass_terms_.size(), 0.0);
  const std::size_t nnz = static_cast<std::size_t>(U.nonZeros());
  if (constant_is_zero_ && mass_terms_.size() == 1 && mass_terms_[0].lo == 0 && mass_terms_[0].values.size() == nnz) {
    unit_mass_ = assembler_.zero_matrix();
    std::copy(mass_terms_[0].values.begin(), mass_terms_[0].values.end(), unit_mass_.valuePtr());
    mass_is_scaled_ = true;
  }
}

void StructuralMatrices::update_mass_coefficients(double t) {
  for (std::size_t k = 0; k < mass_terms_.size(); ++k) {
    const MassTerm& term = mass_terms_[k];
    const Grain& g = body_.segment_grain(term.segment);
    mass_coef_[k] = term.uniform ? body_.section(term.segment).case_mass + g.mass(0.0, t) : g.time_factor(t);
  }
}

double StructuralMatrices::mass_scale(double t) {
  if (!mass_is_scaled_) throw std::logic_error("mass_scale: the mass is not a scaled constant matrix");
  update_mass_coefficients(t);
  return mass_coef_[0];
}

void StructuralMatrices::mass_term(int k, SparseMatrix& A) const {
  if (!separable_mass_ || k < -1 || k >= mass_term_count())
    throw std::invalid_argument("mass_term: no such term of a separable mass");
  if (k < 0) {
    std::copy(mass_constant_.begin(), mass_constant_.end(), A.valuePtr());
    return;
  }
  Assembler::clear(A);
  const MassTerm& term = mass_terms_[k];
  std::copy(term.values.begin(), term.values.end(), A.valuePtr() + term.lo);
}

void StructuralMatrices::add_element(int e, const Mat2& bar, const Mat4& beam, SparseMatrix& A) const {
  // The single fields add their 2 x 2 or 4 x 4 part directly (no 6 x 6 staging).
  switch (field()) {
    case Field::axial: assembler_.add(e, bar, A); return;
    case Field::lateral: assembler_.add(e, beam, A); return;
    case Field::frame: assembler_.add(e, field_matrix(Field::frame, bar, beam), A); return;
  }
}

void StructuralMatrices::fill_geometric_per_element(std::span<const double> P_e, SparseMatrix& KG) const {
  Assembler::clear(KG);
  add_geometric_per_element(P_e, KG);
}

void StructuralMatrices::add_geometric_per_element(std::span<const double> P_e, SparseMatrix& KG) const {
  if (P_e.size() != static_cast<std::size_t>(body_.mesh().element_count()))
    throw std::invalid_argument("geometric stiffness: wrong P size");
  if (!has_lateral(field())) return;
  const int nd2 = assembler_.element_dofs() * assembler_.element_dofs();
  const double* g = unit_geometric_.data();
  if (field() == Field::lateral && assembler_.contiguous_columns()) {
    // The 4 x 4 blocks by their column starts: four runs of four values per element.
    for (std::size_t e = 0; e < P_e.size(); ++e)
      assembler_.add_scaled_block<4>(static_cast<int>(e), g + element_table_[e] * 16, P_e[e], KG);
    return;
  }
  for (std::size_t e = 0; e < P_e.size(); ++e)
    assembler_.add_scaled(static_cast<int>(e), g + element_table_[e] * nd2, P_e[e], KG);
}

void StructuralMatrices::stiffness_plus_geometric_per_element(std::span<const double> P_e, SparseMatrix& K) const {
  if (P_e.size() != static_cast<std::size_t>(body_.mesh().element_count()))
    throw std::invalid_argument("geometric stiffness: wrong P size");
  if (field() != Field::lateral || written_prefix_.empty()) {
    std::copy(K_.valuePtr(), K_.valuePtr() + K_.nonZeros(), K.valuePtr());
    add_geometric_per_element(P_e, K);
    return;
  }
  // Each value is the sum over the elements that touch it, in element order, of
  // k_e + P_e g_e (the element's elastic and unit geometric tables): mirror entries take the
  // same sums in the same order from exactly symmetric tables, so K mirrors exactly.
  using Run2 = Eigen::Vector2d;
  using Run4 = Eigen::Vector4d;
  double* v = K.valuePtr();
  const unsigned char* prefix = written_prefix_.data();
  for (std::size_t e = 0; e < P_e.size(); ++e, prefix += 4) {
    const int* start = assembler_.column_starts(static_cast<int>(e));
    const std::size_t table = static_cast<std::size_t>(element_table_[e]) * 16;
    const double* g = unit_geometric_.data() + table;
    const double* k = unit_elastic_.data() + table;
    const double s = P_e[e];
    for (int b = 0; b < 4; ++b) {
      double* run = v + start[b];
      const double* kb = k + 4 * b;
      const double* gb = g + 4 * b;
      if (prefix[b] == 0) {
        Eigen::Map<Run4> out(run);
        out = Eigen::Map<const Run4>(kb) + s * Eigen::Map<const Run4>(gb);
      } else if (prefix[b] == 2) {  // a chain: the node shared with the element before
        Eigen::Map<Run2> shared(run), fresh(run + 2);
        shared += Eigen::Map<const Run2>(kb) + s * Eigen::Map<const Run2>(gb);
        fresh = Eigen::Map<const Run2>(kb + 2) + s * Eigen::Map<const Run2>(gb + 2);
      } else {
        for (int a = 0; a < 4; ++a) {
          const double term = kb[a] + s * gb[a];
          run[a] = a < prefix[b] ? run[a] + term : term;
        }
      }
    }
  }
}

void StructuralMatrices::add_point_share(Field field, double xi, double h, double dm, ElementMass& out) {
  out.total += dm;
  if (has_axial(field)) {
    const Vec2 n = bar_shape(xi);
    out.bar.noalias() += dm * n * n.transpose();
  }
  if (has_lateral(field)) {
    const Vec4 n = beam_shape(xi, h);
    out.beam.noalias() += dm * n * n.transpose();
  }
}

template <class Density>
void StructuralMatrices::element_mass(int e, double t, Density&& density, bool split, double* m_q,
                                      ElementMass& out) const {
  const Mesh& mesh = body_.mesh();
  const double x0 = mesh.x[mesh.elements[e].n0];
  const double x1 = mesh.x[mesh.elements[e].n1];
  const double h = x1 - x0;
  const GaussRule& rule = tables_.rule();
  const int nq = rule.size();
  const Grain& grain = body_.element_grain(e);
  out.total = 0.0;
  if (!split || !(grain.next_breakpoint(x0, t) < x1)) {
    // Smooth on the element: the density at the shared Gauss points and the reference tables.
    for (int q = 0; q < nq; ++q) {
      m_q[q] = density(e, xq_[static_cast<std::size_t>(e) * nq + q]);
      out.total += m_q[q] * rule.weights[q] * 0.5 * h;
    }
    out.bar = has_axial(field()) ? tables_.bar_mass(m_q, h) : Mat2::Zero();
    out.beam = has_lateral(field()) ? tables_.beam_mass(m_q, h) : Mat4::Zero();
    return;
  }
  // A breakpoint (a burning front, a table entry) inside the element: the rule on each smooth
  // piece, with the shape functions at the mapped points, so the integral stays exact for a
  // piecewise-polynomial density and continuous in t as the front moves.
  out.bar.setZero();
  out.beam.setZero();
  for_each_smooth_piece(grain, x0, x1, t, [&](double a, double b) {
    for (int q = 0; q < nq; ++q) {
      const double x = a + 0.5 * (b - a) * (rule.points[q] + 1.0);
      const double xi = 2.0 * (x - x0) / h - 1.0;
      add_point_share(field(), xi, h, density(e, x) * rule.weights[q] * 0.5 * (b - a), out);
    }
  });
}

void StructuralMatrices::lump(ElementMass& m) const {
  m.bar = lump_bar(m.bar);
  m.beam = lump_beam(m.beam, m.total);
}

void StructuralMatrices::apply_scheme(ElementMass& m) const {
  if (scheme_ == MassScheme::lumped) lump(m);
  if (transforms_bar_mass(scheme_)) m.bar = scheme_bar_mass(scheme_, m.bar);
}

template <class Density>
void StructuralMatrices::fill_line_mass(double t, Density&& density, bool split, bool with_points, SparseMatrix& M) {
  Assembler::clear(M);
  ElementMass em;
  for (int e = 0; e < body_.mesh().element_count(); ++e) {
    element_mass(e, t, density, split, mq_.data(), em);
    apply_scheme(em);
    add_element(e, em.bar, em.beam, M);
  }
  if (with_points) add_point_masses(M);
}

void StructuralMatrices::fill_mass(double t, SparseMatrix& M) {
  if (separable_mass_) {
    update_mass_coefficients(t);
    double* v = M.valuePtr();
    const std::size_t nnz = static_cast<std::size_t>(M.nonZeros());
    if (mass_terms_.size() == 1 && mass_terms_[0].lo == 0 && mass_terms_[0].values.size() == nnz) {
      // One segment over the whole pattern: one pass, M = M_0 + a M_1.
      const double a = mass_coef_[0];
      const double* m1 = mass_terms_[0].values.data();
      if (constant_is_zero_) {
        for (std::size_t i = 0; i < nnz; ++i) v[i] = a * m1[i];
      } else {
        const double* m0 = mass_constant_.data();
        for (std::size_t i = 0; i < nnz; ++i) v[i] = m0[i] + a * m1[i];
      }
      return;
    }
    std::copy(mass_constant_.begin(), mass_constant_.end(), v);
    for (std::size_t k = 0; k < mass_terms_.size(); ++k) {
      const double a = mass_coef_[k];
      const std::vector<double>& mk = mass_terms_[k].values;
      double* w = v + mass_terms_[k].lo;
      for (std::size_t i = 0; i < mk.size(); ++i) w[i] += a * mk[i];
    }
    return;
  }
  sampler_.evaluate(t, mq_all_);
  fill_mass(t, mq_all_, M);
}

void StructuralMatrices::element_mass_at_points(int e, const double* m_q, ElementMass& out) const {
  const double h = body_.mesh().element_length(e);
  const GaussRule& rule = tables_.rule();
  out.total = 0.0;
  for (int q = 0; q < rule.size(); ++q) out.total += m_q[q] * rule.weights[q] * 0.5 * h;
  out.bar = has_axial(field()) ? tables_.bar_mass(m_q, h) : Mat2::Zero();
  out.beam = has_lateral(field()) ? tables_.beam_mass(m_q, h) : Mat4::Zero();
  apply_scheme(out);
}

void StructuralMatrices::fill_mass(double t, std::span<const double> m_q, SparseMatrix& M) {
  if (separable_mass_) {
    fill_mass(t, M);
    return;
  }
  if (m_q.size() != xq_.size()) throw std::invalid_argument("fill_mass: wrong size of the Gauss-point mass");
  if (chained_mass_) {
    if (field() == Field::lateral)
      fill_mass_chained<4>(t, m_q, M);
    else
      fill_mass_chained<2>(t, m_q, M);
    return;
  }
  const Mesh& mesh = body_.mesh();
  const int nq = tables_.points();
  // (G0.1) by the rule (G0.3) of docs/grains.md on each element.
  // The consistent mass of a single field goes straight from the sums to the value array:
  // the element's distinct entries (3 for the bar, 10 for the beam) and one run of values
  // per column (Assembler::add_block); other schemes and the frame go through the matrices.
  const bool lean = scheme_ == MassScheme::consistent && field() != Field::frame && assembler_.contiguous_columns();
  Assembler::clear(M);
  ElementMass em;
  // The next grain breakpoint after the element's start, carried along the chain: an
  // element is cut when it lies before the element's end. Only when the element does not
  // start where the last one ended, or the breakpoint is behind it, is the grain asked again
  // (Grain::next_breakpoint gives the first one strictly after its x).
  double next = 0.0, last_end = 0.0;
  const Grain* last_grain = nullptr;
  for (int e = 0; e < mesh.element_count(); ++e) {
    const double x0 = mesh.x[mesh.elements[e].n0];
    const double x1 = mesh.x[mesh.elements[e].n1];
    const Grain& grain = body_.element_grain(e);
    if (&grain != last_grain || x0 != last_end || !(next > x0)) next = grain.next_breakpoint(x0, t);
    last_grain = &grain;
    last_end = x1;
    if (next < x1) {
      element_mass(e, t, [&](int el, double x) { return body_.line_mass(el, x, t); }, true, mq_.data(), em);
      apply_scheme(em);
      add_element(e, em.bar, em.beam, M);
      continue;
    }
    const double* m_e = &m_q[static_cast<std::size_t>(e) * nq];
    if (lean) {
      if (field() == Field::lateral) {
        tables_.beam_mass_values(m_e, x1 - x0, block_.data());
        assembler_.add_block<4>(e, block_.data(), M);
      } else {
        tables_.bar_mass_values(m_e, x1 - x0, block_.data());
        assembler_.add_block<2>(e, block_.data(), M);
      }
      continue;
    }
    element_mass_at_points(e, m_e, em);
    add_element(e, em.bar, em.beam, M);
  }
  add_point_masses(M);
}

void StructuralMatrices::cut_element_mass(int e, double t, ElementMass& out) {
  // element_mass's split path with the grain asked once per piece (Grain::mass_at: the
  // doubles of mass(), so the same densities as Body::line_mass point by point).
  const double x0 = x0_[e], h = h_[e];
  const GaussRule& rule = tables_.rule();
  const int nq = rule.size();
  const Grain& grain = body_.element_grain(e);
  const double m_case = body_.element_section(e).case_mass;
  out.total = 0.0;
  out.bar.setZero();
  out.beam.setZero();
  const std::span<double> xs(xpiece_), ms(mq_);
  for_each_smooth_piece(grain, x0, x1_[e], t, [&](double a, double b) {
    for (int q = 0; q < nq; ++q) xs[q] = a + 0.5 * (b - a) * (rule.points[q] + 1.0);
    grain.mass_at(xs, t, ms);
    for (int q = 0; q < nq; ++q) {
      const double xi = 2.0 * (xs[q] - x0) / h - 1.0;
      add_point_share(field(), xi, h, (m_case + ms[q]) * rule.weights[q] * 0.5 * (b - a), out);
    }
  });
  // (dm N) N^T rounds entry (a, b) and (b, a) differently; the upper triangle mirrored, so
  // that M mirrors exactly (the effective solver's symmetry check then passes on its fast
  // equality test instead of the tolerance pass).
  out.bar = out.bar.selfadjointView<Eigen::Lower>();
  out.beam = out.beam.selfadjointView<Eigen::Lower>();
}

template <int N>
inline void StructuralMatrices::write_block(int e, const double* ke, double* v) const {
  const int* start = assembler_.column_starts(e);
  const unsigned char* prefix = &written_prefix_[static_cast<std::size_t>(e) * N];
  using Half = Eigen::Matrix<double, N / 2, 1>;
  using Column = Eigen::Matrix<double, N, 1>;
  for (int b = 0; b < N; ++b) {
    double* run = v + start[b];
    const double* kb = ke + b * N;
    const int p = prefix[b];
    if (p == 0) {  // a column no element before has touched
      Eigen::Map<Column> fresh(run);
      fresh = Eigen::Map<const Column>(kb);
    } else if (p == N / 2) {  // a chain: the rows of the node shared with the element before
      Eigen::Map<Half> shared(run), fresh(run + N / 2);
      shared += Eigen::Map<const Half>(kb);
      fresh = Eigen::Map<const Half>(kb + N / 2);
    } else {
      for (int a = 0; a < p; ++a) run[a] += kb[a];
      for (int a = p; a < N; ++a) run[a] = kb[a];
    }
  }
}

template <int N>
void StructuralMatrices::fill_mass_chained(double t, std::span<const double> m_q, SparseMatrix& M) {
  // (G0.1) by the rule (G0.3) of docs/grains.md on each element, the values in element order
  // as Assembler::clear followed by the element adds would leave them (a set value is the
  // add to zero), so the same doubles.
  constexpr int K = N == 4 ? 10 : 3;  // distinct entries of the symmetric element matrix
  const std::size_t nq = static_cast<std::size_t>(tables_.points());
  double* v = M.valuePtr();
  double block[N * N];
  ElementMass em;
  for (const MassRun& run : mass_runs_) {
    const Grain& grain = *run.grain;
    int e = run.first;
    while (e < run.end) {
      // The first breakpoint after the element's start; the elements that end at or before
      // it are smooth (uncut), as are those of a run without breakpoints.
      const int asked = e;
      const double next = grain.next_breakpoint(x0_[e], t);
      const int last = first_ending_after(x1_.data(), e, run.end, next);
      if (last > e) {
        const std::size_t count = static_cast<std::size_t>(last - e);
        double* s = sums_.data();
        const double* m = m_q.data() + static_cast<std::size_t>(e) * nq;
        if constexpr (N == 4) {
          tables_.beam_mass_sums(m, count, s);
        } else {
          tables_.bar_mass_sums(m, count, s);
        }
        for (int k = e; k < last; ++k, s += K) {
          if constexpr (N == 4) {
            KernelTables::beam_mass_block(s, h_[k], block);
          } else {
            KernelTables::bar_mass_block(s, h_[k], block);
          }
          write_block<N>(k, block, v);
        }
        e = last;
        if (e == run.end) break;
      }
      // Element e ends after the breakpoint: cut when the breakpoint is inside it (else it
      // is at e's start, and the next pass asks the grain from there). The element the
      // grain was asked at is cut whatever the answer, as before (a breakpoint not after x
      // leaves it to the piece loop's guard).
      if (x0_[e] < next || e == asked) {
        cut_element_mass(e, t, em);
        if constexpr (N == 4) {
          Eigen::Map<Mat4> out(block);
          out = em.beam;
        } else {
          Eigen::Map<Mat2> out(block);
          out = em.bar;
        }
        write_block<N>(e, block, v);
        ++e;
      }
    }
  }
  add_point_masses(M);
}

void StructuralMatrices::fill_mass_rate(double t, SparseMatrix& Mdot) {
  if (separable_mass_) {
    // dM/dt = sum_k a_k'(t) M_k (M_0 is constant).
    for (std::size_t k = 0; k < mass_terms_.size(); ++k) {
      const MassTerm& term = mass_terms_[k];
      const Grain& g = body_.segment_grain(term.segment);
      rate_coef_[k] = term.uniform ? g.rate(0.0, t) : g.time_factor_rate(t);
    }
    double* v = Mdot.valuePtr();
    const std::size_t nnz = static_cast<std::size_t>(Mdot.nonZeros());
    if (mass_terms_.size() == 1 && mass_terms_[0].lo == 0 && mass_terms_[0].values.size() == nnz) {
      const double r = rate_coef_[0];
      const double* m1 = mass_terms_[0].values.data();
      for (std::size_t i = 0; i < nnz; ++i) v[i] = r * m1[i];
      return;
    }
    Assembler::clear(Mdot);
    for (std::size_t k = 0; k < mass_terms_.size(); ++k) {
      const double r = rate_coef_[k];
      const std::vector<double>& mk = mass_terms_[k].values;
      double* w = v + mass_terms_[k].lo;
      for (std::size_t i = 0; i < mk.size(); ++i) w[i] += r * mk[i];
    }
    return;
  }
  auto rate = [&](int e, double x) { return body_.line_mass_rate(e, x, t); };
  if (scheme_ == MassScheme::consistent || scheme_ == MassScheme::blended) {
    // Both are linear in m: the scheme's matrix of the rate is the rate of its matrix.
    fill_line_mass(t, rate, true, false, Mdot);
    for (int e = 0; e < body_.mesh().element_count(); ++e) {
      ElementMass em;
      if (!add_point_rates(e, t, em)) continue;
      em.bar = scheme_bar_mass(scheme_, em.bar);
      assembler_.add(e, field_matrix(field(), em.bar, em.beam), Mdot);
    }
    return;
  }
  if (scheme_ == MassScheme::centroid) {
    // Not linear in m: d/dt of w w^T / W from the consistent mass and its rate.
    Assembler::clear(Mdot);
    ElementMass em, er, point;
    for (int e = 0; e < body_.mesh().element_count(); ++e) {
      element_mass(e, t, [&](int el, double x) { return body_.line_mass(el, x, t); }, true, mq_.data(), em);
      element_mass(e, t, rate, true, mq_.data(), er);
      if (add_point_rates(e, t, point)) {
        er.bar += point.bar;
        er.beam += point.beam;
      }
      assembler_.add(e, field_matrix(field(), scheme_bar_mass_rate(scheme_, em.bar, er.bar), er.beam), Mdot);
    }
    return;
  }
  // Lumped: the derivative of the lumped M_e(t), whose HRZ scale changes with time when m is
  // not uniform in the element, so both M_e and dM_e/dt are needed.
  Assembler::clear(Mdot);
  std::vector<double>& m_q = mq_;
  ElementMass em, er;
  for (int e = 0; e < body_.mesh().element_count(); ++e) {
    element_mass(e, t, [&](int el, double x) { return body_.line_mass(el, x, t); }, true, m_q.data(), em);
    element_mass(e, t, rate, true, m_q.data(), er);
    ElementMass point;
    if (add_point_rates(e, t, point)) {
      er.bar += point.bar;
      er.beam += point.beam;
      er.total += point.total;
    }
    er.bar = lump_bar(er.bar);
    const Vec4 d = em.beam.diagonal(), dd = er.beam.diagonal();
    const double trans = d(0) + d(2), trans_rate = dd(0) + dd(2);
    Mat4 beam = Mat4::Zero();
    if (trans > 0.0) {
      // HRZ: (total / trans) diag(M_e); its derivative by the quotient rule.
      const double s = em.total / trans;
      const double s_rate = er.total / trans - em.total * trans_rate / (trans * trans);
      beam.diagonal() = s * dd + s_rate * d;
    }
    assembler_.add(e, field_matrix(field(), er.bar, beam), Mdot);
  }
}

bool StructuralMatrices::add_point_rates(int e, double t, ElementMass& out) const {
  // A front's rate r delta(x - x_f) integrates against the shape functions to r N(x_f) N(x_f)^T,
  // in the element that holds x_f (Mesh::locate: at a node, the one forward of it; the nodal
  // shape functions make the assembled result the same either way).
  const Mesh& mesh = body_.mesh();
  const Grain& grain = body_.element_grain(e);
  bool any = false;
  out.bar.setZero();
  out.beam.setZero();
  out.total = 0.0;
  const double x0 = mesh.x[mesh.elements[e].n0];
  const double h = mesh.element_length(e);
  for (int j = 0; j < grain.point_rate_count(); ++j) {
    const PointRate pr = grain.point_rate(j, t);
    if (pr.rate == 0.0 || pr.x < x0 || pr.x > x0 + h || mesh.locate(pr.x) != e) continue;
    const double xi = std::clamp(2.0 * (pr.x - x0) / h - 1.0, -1.0, 1.0);
    if (has_axial(field())) {
      const Vec2 n = bar_shape(xi);
      out.bar.noalias() += pr.rate * n * n.transpose();
    }
    if (has_lateral(field())) {
      const Vec4 n = beam_shape(xi, h);
      out.beam.noalias() += pr.rate * n * n.transpose();
    }
    out.total += pr.rate;
    any = true;
  }
  return any;
}

void StructuralMatrices::add_point_masses(SparseMatrix& M) const {
  const Mesh& mesh = body_.mesh();
  for (const PointMass& p : body_.point_masses()) {
    const int e = mesh.locate(p.x);
    const double x0 = mesh.x[mesh.elements[e].n0];
    const double h = mesh.element_length(e);
    const double xi = 2.0 * (p.x - x0) / h - 1.0;
    // Consistent distribution through the shape functions: exact rigid-body inertia for a
    // point anywhere in the element (translation m, rotation m x^2 + I).
    const Vec2 nb = bar_shape(xi);
    const Vec4 n = beam_shape(xi, h), dn = beam_shape_dx(xi, h);
    Mat2 bar = p.mass * nb * nb.transpose();
    Mat4 beam = p.mass * n * n.transpose() + p.inertia * dn * dn.transpose();
    if (scheme_ == MassScheme::lumped) {
      bar = lump_bar(bar);
      const double rot = (p.inertia * dn * dn.transpose()).diagonal().sum();
      beam = lump_beam(p.mass * n * n.transpose(), p.mass);
      // Rotary inertia on the rotation dofs, shared as the shape functions share it.
      const Vec4 d = (p.inertia * dn * dn.transpose()).diagonal();
      if (rot > 0.0) {
        beam(1, 1) += p.inertia * d(1) / (d(1) + d(3));
        beam(3, 3) += p.inertia * d(3) / (d(1) + d(3));
      }
    }
    assembler_.add(e, field_matrix(field(), bar, beam), M);
  }
}

void StructuralMatrices::fill_geometric(std::span<const double> P_q, SparseMatrix& KG) const {
  Assembler::clear(KG);
  add_geometric(P_q, KG);
}

void StructuralMatrices::add_geometric(std::span<const double> P_q, SparseMatrix& A) const {
  const int nq = tables_.points();
  if (P_q.size() != xq_.size()) throw std::invalid_argument("fill_geometric: wrong P size");
  if (!has_lateral(field())) return;
  const Mesh& mesh = body_.mesh();
  for (int e = 0; e < mesh.element_count(); ++e) {
    const Mat4 g = tables_.beam_geometric(&P_q[static_cast<std::size_t>(e) * nq],
                                          mesh.element_length(e));
    add_element(e, Mat2::Zero(), g, A);
  }
}

std::vector<StructuralMatrices::ElementEigenBound> StructuralMatrices::element_eigen_bounds(
    double t) const {
  const Mesh& mesh = body_.mesh();
  const int nq = tables_.points();
  const int nd = assembler_.element_dofs();
  std::vector<double> m(nq), unit(nq, 1.0);
  std::vector<ElementEigenBound> out(mesh.element_count());
  auto lambda_max = [nd](const Mat6& K, const Mat6& M) {
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(
        K.topLeftCorner(nd, nd), M.topLeftCorner(nd, nd), Eigen::EigenvaluesOnly);
    return es.eigenvalues().maxCoeff();
  };
  ElementMass em;
  for (int e = 0; e < mesh.element_count(); ++e) {
    const double h = mesh.element_length(e);
    element_mass(e, t, [&](int el, double x) { return body_.line_mass(el, x, t); }, true, m.data(), em);
    apply_scheme(em);
    const Section& sec = body_.element_section(e);
    const Mat6 Me = field_matrix(field(), em.bar, em.beam);
    out[e].stiffness = lambda_max(
        field_matrix(field(), bar_stiffness(sec.EA(), h), beam_stiffness(sec.EI(), h)), Me);
    if (has_lateral(field())) {
      out[e].geometric =
          lambda_max(field_matrix(field(), Mat2::Zero(), tables_.beam_geometric(unit.data(), h)), Me);
    }
  }
  return out;
}

double StructuralMatrices::highest_frequency_bound(const std::vector<ElementEigenBound>& at_t0,
                                                   double mass_ratio,
                                                   std::span<const double> P_q) const {
  const int nq = tables_.points();
  double lambda = 0.0;
  for (std::size_t e = 0; e < at_t0.size(); ++e) {
    double P_max = 0.0;
    if (!P_q.empty())
      for (int q = 0; q < nq; ++q) P_max = std::max(P_max, P_q[e * nq + q]);
    lambda = std::max(lambda, at_t0[e].stiffness + P_max * at_t0[e].geometric);
  }
  return std::sqrt(lambda / mass_ratio);
}

double StructuralMatrices::highest_frequency_bound(double t, std::span<const double> P_q) const {
  return highest_frequency_bound(element_eigen_bounds(t), 1.0, P_q);
}

}  // namespace vmbeam::fem
