// K, M(t) and K_G(P) of a body for one field, and the line mass sampled at their Gauss points.
#pragma once

#include <memory>
#include <span>
#include <vector>

#include "fem/assembler.h"
#include "fem/body.h"
#include "fem/element_kernels.h"
#include "fem/mass_scheme.h"

namespace vmbeam::fem {

/// The Gauss points of every element, element by element: x_0 + (h/2)(s_q + 1) for the
/// rule's points s_q (StructuralMatrices::quadrature_x()).
std::vector<double> element_gauss_points(const Mesh& mesh, const GaussRule& rule);

/// The line mass m(x, t) = m_case + m_prop(x, t) at the Gauss points of every element (the
/// order of StructuralMatrices::quadrature_x()), each grain asked once per run of its
/// elements (Grain::mass_at). The axial and lateral fields refill M(t) from the same values
/// at the same times, so one sampler made by the transient's set-up and handed to both
/// evaluates the grains once per step instead of once per field (dyn::FieldSystem). Each run
/// has its grain's point sampler (Grain::point_sampler), which may cache what depends on the
/// points, so a sampler is used from one thread (the transient's); the grains are not
/// changed by it.
class LineMassSampler {
 public:
  /// The Gauss points of `quadrature_points` per element on the body's mesh.
  LineMassSampler(const Body& body, int quadrature_points);
  /// The body sampled (a system checks that it is its own).
  const Body& body() const { return body_; }
  /// Gauss points per element.
  int quadrature_points() const { return nq_; }
  /// The Gauss points, element by element.
  const std::vector<double>& x() const { return x_; }
  /// m at the Gauss points at time t into m (x().size() values), each the same double as
  /// Body::line_mass at that point.
  void evaluate(double t, std::span<double> m);
  /// m at the Gauss points at time t: evaluated when t is not the time of the last call,
  /// else that call's values (they depend on t alone). Valid until the next call.
  std::span<const double> at(double t);

 private:
  struct Run {  // consecutive elements of one segment: one point sampler
    int segment = 0;
    std::size_t first = 0, count = 0;  // Gauss points
    std::unique_ptr<GrainPointSampler> grain;
  };
  const Body& body_;
  int nq_;
  std::vector<double> x_, m_;
  std::vector<Run> runs_;
  double t_ = 0.0;
  bool valid_ = false;
};

/// Builds the constant elastic stiffness once and refills M(t) and K_G(P) in place on the
/// shared pattern. m(x, t) and P(x) are sampled at the Gauss points of each element, so any
/// grain shape and any axial force field are integrated to the rule's degree; an element
/// that a grain breakpoint cuts (a burning front) is integrated piece by piece instead.
class StructuralMatrices {
 public:
  StructuralMatrices(const Body& body, Field field, MassScheme scheme, int quadrature_points);

  const Assembler& assembler() const { return assembler_; }
  const Body& body() const { return body_; }
  Field field() const { return assembler_.field(); }
  int size() const { return assembler_.size(); }
  MassScheme mass_scheme() const { return scheme_; }
  int quadrature_points() const { return tables_.points(); }
  /// Body coordinates of the Gauss points, element by element (element_count * points).
  const std::vector<double>& quadrature_x() const { return xq_; }

  /// The elastic stiffness (bar EA and beam EI parts); constant in time.
  const SparseMatrix& stiffness() const { return K_; }
  /// Refills M with the mass at time t (line mass plus point masses).
  void fill_mass(double t, SparseMatrix& M);
  /// The same from the line mass m_q at quadrature_x() at time t (LineMassSampler::at(t),
  /// shared with the other field), which a separable mass does not need. Elements cut by a
  /// grain breakpoint are integrated piece by piece from the grain itself, as fill_mass.
  void fill_mass(double t, std::span<const double> m_q, SparseMatrix& M);
  /// True when M(t) = M_0 + sum_k a_k(t) M_k with constant M_0 (point masses, case mass) and
  /// M_k (one per segment): every grain separable in time (Grain::separable_in_time), and
  /// the scheme linear in m or the segment's m(x, t) a scaled fixed profile. fill_mass and
  /// fill_mass_rate are then one combination of precomputed value arrays, no quadrature.
  bool mass_is_separable() const { return separable_mass_; }
  /// True when M(t) = a(t) M_1 exactly: a separable mass of one term over the whole pattern
  /// and no constant part (one segment, no point masses). fill_mass then writes a M_1, and a
  /// caller that can use the scaled matrix itself need not form M (mass_scale, unit_mass).
  bool mass_is_scaled() const { return mass_is_scaled_; }
  /// a(t) of M(t) = a(t) M_1 (mass_is_scaled() only); also sets mass_coefficients() as
  /// fill_mass(t, ...) would.
  double mass_scale(double t);
  /// M_1 of M(t) = a(t) M_1 (mass_is_scaled() only; empty otherwise).
  const SparseMatrix& unit_mass() const { return unit_mass_; }
  /// Number of the time-dependent terms M_k (0 when the mass is not separable).
  int mass_term_count() const { return static_cast<int>(mass_terms_.size()); }
  /// Writes M_0 (k = -1) or M_k (0 <= k < mass_term_count()) into A's values (A on the pattern).
  void mass_term(int k, SparseMatrix& A) const;
  /// The coefficients a_k(t) of the last fill_mass (mass_term_count() values).
  std::span<const double> mass_coefficients() const { return mass_coef_; }
  /// Refills Mdot with dM/dt at time t (point masses are constant), a burning front's
  /// concentrated rate r delta(x - x_f) included as r N(x_f) N(x_f)^T; for lumped mass, the
  /// time derivative of the lumped M(t).
  void fill_mass_rate(double t, SparseMatrix& Mdot);
  /// Refills K_G from the axial force at the Gauss points (quadrature_x() order); acts on
  /// the lateral dofs only. P > 0 is tension and stiffens.
  void fill_geometric(std::span<const double> P_q, SparseMatrix& KG) const;
  /// Adds that K_G to A's values (A holds, e.g., the elastic K already): one pass, no clear.
  void add_geometric(std::span<const double> P_q, SparseMatrix& A) const;
  /// The same for an axial force constant in each element (P = EA u_x of linear bars):
  /// a scaled sum of precomputed unit-force element matrices, no quadrature.
  void fill_geometric_per_element(std::span<const double> P_e, SparseMatrix& KG) const;
  /// Adds that K_G to A's values (A holds, e.g., the elastic K already): one pass, no clear.
  void add_geometric_per_element(std::span<const double> P_e, SparseMatrix& A) const;
  /// K = stiffness() + K_G(P_e) written in one pass over the element blocks, each value the
  /// sum of k_e + P_e g_e over the elements touching it (written by the first, added to by the
  /// others), from the tables of each distinct element: neither the elastic K nor per-element
  /// tables are read. Equal to the copy followed by add_geometric_per_element to round-off
  /// (the sums are associated per element), and mirrors exactly.
  void stiffness_plus_geometric_per_element(std::span<const double> P_e, SparseMatrix& K) const;
  /// Per-element largest eigenvalues at time t: of (K_e, M_e) and of (K_G1,e, M_e) with the
  /// unit-tension geometric stiffness. The largest element eigenvalue bounds the assembled
  /// one (Irons 1970), so sqrt(max_e (stiffness_e + P_e geometric_e)) bounds the highest
  /// natural frequency under a tension P_e (compression only lowers it).
  struct ElementEigenBound {
    double stiffness = 0.0;
    double geometric = 0.0;
  };
  std::vector<ElementEigenBound> element_eigen_bounds(double t) const;
  /// Upper bound of the highest natural frequency sqrt(lambda_max(K + K_G, M)) at time t;
  /// P_q empty means no prestress. The explicit step limit is 2 / this, the discrete form
  /// of the paper's (6.17)-(6.18). Point masses only lower it and are left out.
  double highest_frequency_bound(double t, std::span<const double> P_q) const;
  /// The same from bounds computed earlier at t0, for a mass that has since fallen to at
  /// least `mass_ratio` times its t0 value at every Gauss point (M_e(t) >= ratio M_e(t0)
  /// for the consistent mass, each Gauss term being positive semi-definite).
  double highest_frequency_bound(const std::vector<ElementEigenBound>& at_t0, double mass_ratio,
                                 std::span<const double> P_q) const;

 private:
  // Consistent bar and beam mass of one element for a line density (mass or its rate), and
  // the element's integral of it.
  struct ElementMass {
    Mat2 bar;
    Mat4 beam;
    double total = 0.0;
  };
  // One quadrature point's share dm = m w dx at reference coordinate xi of an element of
  // length h: dm into the total, dm N N^T into the field's bar and beam parts.
  static void add_point_share(Field field, double xi, double h, double dm, ElementMass& out);
  // The element matrices of density(e, x) at time t: from the shared Gauss tables where the
  // grain is smooth on the element (or split is false), else by the rule on each smooth
  // piece (Grain::next_breakpoint). m_q is scratch of quadrature_points() values.
  template <class Density>
  void element_mass(int e, double t, Density&& density, bool split, double* m_q, ElementMass& out) const;
  // Row-sum (bar) and HRZ (beam) lumping of an element mass.
  void lump(ElementMass& m) const;
  // The scheme's element mass from the consistent one: lumped, or the bar transformed
  // (fem/mass_scheme.h).
  void apply_scheme(ElementMass& m) const;
  template <class Density>
  void fill_line_mass(double t, Density&& density, bool split, bool with_points, SparseMatrix& M);
  // The consistent (or the scheme's) element mass from m at the element's Gauss points.
  void element_mass_at_points(int e, const double* m_q, ElementMass& out) const;
  void add_point_masses(SparseMatrix& M) const;
  // The consistent matrices of the concentrated rates (burning fronts) in element e at time
  // t; false when there are none.
  bool add_point_rates(int e, double t, ElementMass& out) const;
  void precompute_fast_paths();
  // a_k(t) of the separable mass into mass_coef_.
  void update_mass_coefficients(double t);
  // Adds the field's element matrix from its bar and beam parts into A's values.
  void add_element(int e, const Mat2& bar, const Mat4& beam, SparseMatrix& A) const;
  // element_mass of the line mass on an element that a breakpoint cuts (a piece by piece
  // rule), the grain's values of each piece taken at once, the sums exactly symmetric.
  void cut_element_mass(int e, double t, ElementMass& out);
  // The consistent mass of one field from sampled values with no clear: the uncut elements
  // of each run in batches between breakpoints, the cut ones piece by piece, every value
  // written (the first element to touch it) or added to (the others) in element order.
  template <int N>
  void fill_mass_chained(double t, std::span<const double> m_q, SparseMatrix& M);
  // Writes the N x N element block ke (column by column) of element e into v: the values an
  // earlier element has written are added to, the rest are set (written_prefix_).
  template <int N>
  void write_block(int e, const double* ke, double* v) const;

  const Body& body_;
  Assembler assembler_;
  MassScheme scheme_;
  KernelTables tables_;
  std::vector<double> xq_;
  std::vector<double> mq_;  // scratch: m at one element's Gauss points
  std::vector<double> xpiece_;  // scratch: the Gauss points of a piece of a cut element
  std::vector<double> mq_all_;  // scratch: m at all Gauss points (fill_mass without a sampler)
  std::vector<double> block_;   // scratch: one element matrix, column by column
  SparseMatrix K_;
  // Fast paths. Separable mass: M(t) = M_0 + sum_k a_k(t) M_k; a segment uniform in x has
  // M_k its unit-mass matrix and a_k = m_case + m_prop(t), a separable one M_k the matrix
  // of its profile p(x) and a_k = s(t) (its case mass in M_0). M_k is kept as the dense
  // slice [lo, lo + size) of the value array that its segment's elements touch.
  // K_G from per-element P is a sum of unit-force element matrices.
  struct MassTerm {
    int segment = 0;
    bool uniform = false;
    int lo = 0;
    std::vector<double> values;
  };
  bool separable_mass_ = false;
  bool mass_is_scaled_ = false;
  SparseMatrix unit_mass_;  // M_1 when mass_is_scaled_
  bool constant_is_zero_ = true;
  std::vector<double> mass_constant_;  // M_0's values, pattern order
  std::vector<MassTerm> mass_terms_;
  std::vector<double> mass_coef_, rate_coef_;
  // The unit-force geometric and the elastic element matrices (element_dofs^2 values each, column
  // by column) of each distinct (length, section), and which of them each element has.
  std::vector<double> unit_geometric_;
  std::vector<double> unit_elastic_;
  std::vector<int> element_table_;
  // Per element and column of a single field's column runs, how many leading values of the
  // run an earlier element has written (the rest are first touched here); empty when the
  // runs do not cover the pattern that way. Used by the one-pass K = K_EI + K_G (lateral)
  // and the consistent mass written without a clear (fill_mass_chained).
  std::vector<unsigned char> written_prefix_;
  // fill_mass_chained: runs of consecutive elements of one grain, each starting where the
  // one before ends (a chain), so that a breakpoint found once holds for the elements up to
  // it; the element ends and lengths; scratch for the packed sums of a batch.
  struct MassRun {
    const Grain* grain = nullptr;
    int first = 0, end = 0;  // elements [first, end)
  };
  bool chained_mass_ = false;
  std::vector<MassRun> mass_runs_;
  std::vector<double> x0_, x1_, h_;
  std::vector<double> sums_;
  LineMassSampler sampler_;  // for fill_mass(t, M): evaluated afresh at every call
};

}  // namespace vmbeam::fem
