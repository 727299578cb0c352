// The per-step refill of M(t) and K_G without the per-field quadrature: each grain's batched
// mass_at against its mass(), the line mass sampled once against Body::line_mass, M(t) from
// the sampled values (the lean consistent sums, split at breakpoints) against an assembly of
// the Gauss sums written out here, and K_G through the assembler's column runs against the
// per-entry positions.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <vector>

#include "fem/end_burner_grain.h"
#include "fem/port_grain.h"
#include "fem/structural_matrices.h"
#include "fem/table_grain.h"
#include "fem/tapered_grain.h"
#include "numerics/gauss_legendre.h"

using namespace vmbeam;

namespace {

constexpr double kL = 100.0;

// A port grain with a hand-made history: five stations (two inside elements of a 100-element
// mesh), the aft face burning forward, and the port reaching the case wall near the head end
// in the last row, so stations, a face and a wall crossing are all breakpoints.
std::shared_ptr<const fem::PortGrain> port_grain() {
  fem::PortGrainHistory h;
  h.stations = {-50.0, -23.3, 0.0, 26.7, 50.0};
  h.dt = 1.0;
  h.radius = {2.0, 2.0, 2.0, 2.0, 2.0,  //
              3.2, 3.0, 2.8, 2.7, 2.6,  //
              5.4, 4.9, 4.2, 3.9, 3.8};
  h.radius_rate = {1.4, 1.2, 1.0, 0.9, 0.8,  //
                   1.6, 1.4, 1.1, 1.0, 0.9,  //
                   2.0, 1.8, 1.3, 1.1, 1.0};
  h.face_aft = {-50.0, -47.5, -44.1};
  h.face_aft_rate = {2.4, 2.6, 3.1};
  h.face_fwd = {50.0, 50.0, 50.0};
  h.face_fwd_rate = {0.0, 0.0, 0.0};
  h.aft_face_burns = true;
  h.burned_out = false;
  return std::make_shared<fem::PortGrain>(5.0, 1.6e-4, std::move(h));
}

struct Kind {
  const char* name;
  std::shared_ptr<const fem::Grain> grain;
  std::vector<double> times;  // inside the burn, at its kinks and after burnout
};

std::vector<Kind> kinds() {
  return {
      {"uniform", std::make_shared<fem::UniformGrain>(0.011, 0.004), {0.0, 0.7, 2.75, 3.0}},
      {"tapered, two burnout times", std::make_shared<fem::TaperedGrain>(-50.0, 50.0, 0.014, 0.006, 2.5, 3.0),
       {0.0, 1.2, 2.5, 2.77, 3.0, 3.5}},
      {"table",
       std::make_shared<fem::TableGrain>(std::vector<double>{-50.0, -12.5, 20.0, 50.0}, std::vector<double>{0.0, 1.0, 3.0},
                                         std::vector<std::vector<double>>{{0.014, 0.012, 0.008, 0.006},
                                                                          {0.008, 0.007, 0.005, 0.004},
                                                                          {0.0, 0.0, 0.0, 0.0}},
                                         -50.0, 50.0),
       {0.0, 0.4, 1.0, 2.2, 3.0, 4.0}},
      {"end-burner, aft face", std::make_shared<fem::EndBurnerGrain>(-50.0, 50.0, 0.011, fem::BurnFace::aft, 50.0),
       {0.0, 0.0123, 0.5, 1.37, 2.0, 2.5}},
      {"end-burner, forward face",
       std::make_shared<fem::EndBurnerGrain>(-50.0, 50.0, 0.011, fem::BurnFace::forward, 50.0), {0.0, 0.31, 1.99}},
      {"port", port_grain(), {0.0, 0.4, 1.0, 1.73, 2.0}},
  };
}

fem::Body body(std::shared_ptr<const fem::Grain> g, int elements, double case_mass) {
  fem::Section s;
  s.E = 30.0e6;
  s.area = 7.53;
  s.I = 92.79;
  s.case_mass = case_mass;
  return fem::Body(fem::make_mesh({{kL, elements, 1.0}}), {s}, {std::move(g)}, {});
}

// The largest |A_ij - B_ij| over the largest |B_ij|, over the values of one pattern.
double relative_difference(const fem::SparseMatrix& A, const fem::SparseMatrix& B) {
  double diff = 0.0, scale = 0.0;
  for (Eigen::Index i = 0; i < B.nonZeros(); ++i) {
    diff = std::max(diff, std::abs(A.valuePtr()[i] - B.valuePtr()[i]));
    scale = std::max(scale, std::abs(B.valuePtr()[i]));
  }
  return diff / scale;
}

// M(t) of one field written out: on every piece of every element between the grain's
// breakpoints, the 5-point rule sum of m(x) N(x) N(x)^T (h_piece / 2), the shape functions
// evaluated at the mapped points (fem::bar_shape, fem::beam_shape), added entry by entry
// into a dense matrix.
Eigen::MatrixXd written_out_mass(const fem::Body& b, fem::Field field, double t) {
  const fem::Mesh& mesh = b.mesh();
  const int dpn = fem::dofs_per_node(field);
  const int n = mesh.node_count() * dpn;
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n, n);
  const numerics::GaussRule& rule = numerics::gauss_legendre(5);
  for (int e = 0; e < mesh.element_count(); ++e) {
    const double x0 = mesh.x[mesh.elements[e].n0], x1 = mesh.x[mesh.elements[e].n1], h = x1 - x0;
    fem::for_each_smooth_piece(b.element_grain(e), x0, x1, t, [&](double a, double c) {
      for (int q = 0; q < rule.size(); ++q) {
        const double x = a + 0.5 * (c - a) * (rule.points[q] + 1.0);
        const double xi = 2.0 * (x - x0) / h - 1.0;
        const double w = b.line_mass(e, x, t) * rule.weights[q] * 0.5 * (c - a);
        Eigen::VectorXd N = field == fem::Field::axial ? Eigen::VectorXd(fem::bar_shape(xi))
                                                       : Eigen::VectorXd(fem::beam_shape(xi, h));
        const int d0 = mesh.elements[e].n0 * dpn;
        M.block(d0, d0, N.size(), N.size()) += w * N * N.transpose();
      }
    });
  }
  return M;
}

}  // namespace

// Every grain's batched mass_at gives the very doubles of mass(), for points in increasing
// order (the refill's case) and in a scrambled order, at times inside the burn, at its kinks
// and after it. Tolerance: none (the same double).
TEST(LineMassSampler, MassAtIsMassForEveryGrainKind) {
  std::vector<double> x;
  for (int i = 0; i <= 400; ++i) x.push_back(-50.0 + 0.25 * i - 1e-3 * std::sin(0.7 * i));
  x.push_back(-60.0);  // outside the segment, both ends
  x.push_back(60.0);
  std::vector<double> scrambled = x;
  std::sort(x.begin(), x.end());
  for (std::size_t i = 0; i < scrambled.size(); ++i) std::swap(scrambled[i], scrambled[(i * 7919) % scrambled.size()]);
  for (const Kind& k : kinds()) {
    for (double t : k.times) {
      for (const std::vector<double>* pts : {&x, &scrambled}) {
        std::vector<double> m(pts->size(), -1.0);
        k.grain->mass_at(*pts, t, m);
        for (std::size_t i = 0; i < pts->size(); ++i)
          ASSERT_EQ(m[i], k.grain->mass((*pts)[i], t)) << k.name << ", t = " << t << ", x = " << (*pts)[i];
      }
    }
  }
}

// The sampler's values are Body::line_mass at quadrature_x() (the same doubles), and at(t)
// gives the values of t whatever time was asked before.
TEST(LineMassSampler, ValuesAreTheLineMassAtTheGaussPoints) {
  for (const Kind& k : kinds()) {
    const fem::Body b = body(k.grain, 100, 0.002);
    fem::LineMassSampler sampler(b, 5);
    const fem::StructuralMatrices sm(b, fem::Field::lateral, fem::MassScheme::consistent, 5);
    ASSERT_EQ(sampler.x(), sm.quadrature_x());
    for (double t : k.times) {
      for (double t_before : {t, t + 0.1, 0.0}) {
        sampler.at(t_before);
        const std::span<const double> m = sampler.at(t);
        for (std::size_t i = 0; i < m.size(); ++i)
          ASSERT_EQ(m[i], b.line_mass(static_cast<int>(i) / 5, sampler.x()[i], t)) << k.name << ", t = " << t;
      }
    }
  }
}

// M(t) refilled from the sampled values, for every grain kind, both fields, at times where a
// front, a burnout point or a table entry cuts elements: against the sums written out above,
// to 1e-14 of the largest entry (round-off of sums of five terms; the beam's rotation scaling
// applied as one factor per entry instead of two).
TEST(LineMassSampler, MassFromSampledValuesAgainstWrittenOutQuadrature) {
  for (const Kind& k : kinds()) {
    for (int elements : {7, 100}) {
      const fem::Body b = body(k.grain, elements, 0.002);
      fem::LineMassSampler sampler(b, 5);
      for (fem::Field f : {fem::Field::axial, fem::Field::lateral}) {
        fem::StructuralMatrices sm(b, f, fem::MassScheme::consistent, 5);
        fem::SparseMatrix M = sm.assembler().zero_matrix(), M_own = M;
        for (double t : k.times) {
          sm.fill_mass(t, sampler.at(t), M);
          const Eigen::MatrixXd ref = written_out_mass(b, f, t);
          // The written-out matrix on the pattern's entries, then the relative difference.
          fem::SparseMatrix Rp = sm.assembler().zero_matrix();
          for (int j = 0; j < Rp.outerSize(); ++j)
            for (fem::SparseMatrix::InnerIterator it(Rp, j); it; ++it) it.valueRef() = ref(it.row(), it.col());
          EXPECT_LT(relative_difference(M, Rp), 1e-14) << k.name << ", " << elements << " elements, field "
                                                       << static_cast<int>(f) << ", t = " << t;
          EXPECT_NEAR(Eigen::MatrixXd(M).sum(), ref.sum(), 1e-14 * std::abs(ref.sum()));
          // fill_mass(t, M), which samples by itself, gives the same doubles.
          sm.fill_mass(t, M_own);
          for (Eigen::Index i = 0; i < M.nonZeros(); ++i) ASSERT_EQ(M.valuePtr()[i], M_own.valuePtr()[i]);
        }
      }
    }
  }
}

// The lean consistent path against the general element path of the same class: the lumped
// scheme goes through the general path, and its row sums (the lumped diagonal) are the
// consistent matrix's row sums for the bar, exactly in exact arithmetic: 1e-14 relative.
TEST(LineMassSampler, LeanBarMassKeepsTheLumpedRowSums) {
  for (const Kind& k : kinds()) {
    const fem::Body b = body(k.grain, 100, 0.002);
    fem::LineMassSampler sampler(b, 5);
    fem::StructuralMatrices consistent(b, fem::Field::axial, fem::MassScheme::consistent, 5);
    fem::StructuralMatrices lumped(b, fem::Field::axial, fem::MassScheme::lumped, 5);
    fem::SparseMatrix Mc = consistent.assembler().zero_matrix(), Ml = Mc;
    for (double t : k.times) {
      consistent.fill_mass(t, sampler.at(t), Mc);
      lumped.fill_mass(t, sampler.at(t), Ml);
      const Eigen::VectorXd rc = Eigen::MatrixXd(Mc).rowwise().sum(), rl = Eigen::MatrixXd(Ml).rowwise().sum();
      EXPECT_LT((rc - rl).lpNorm<Eigen::Infinity>(), 1e-14 * rc.lpNorm<Eigen::Infinity>()) << k.name << ", t = " << t;
    }
  }
}

// The sampled values must be those of the matrices' body and rule.
TEST(LineMassSampler, WrongSizeIsRefused) {
  const fem::Body b = body(kinds()[1].grain, 10, 0.0);
  fem::LineMassSampler three(b, 3);
  fem::StructuralMatrices sm(b, fem::Field::axial, fem::MassScheme::consistent, 5);
  fem::SparseMatrix M = sm.assembler().zero_matrix();
  EXPECT_THROW(sm.fill_mass(0.5, three.at(0.5), M), std::invalid_argument);
  std::vector<double> m(3);
  EXPECT_THROW(three.evaluate(0.5, m), std::invalid_argument);
}

// The chain's element blocks are runs of consecutive values in every column, and the block
// add writes the same values as the per-entry positions (exactly: the same additions).
TEST(AssemblerBlocks, ColumnRunsMatchTheEntryPositions) {
  const fem::Mesh mesh = fem::make_mesh({{40.0, 6, 1.0}, {60.0, 9, 1.5}});
  for (fem::Field f : {fem::Field::axial, fem::Field::lateral, fem::Field::frame}) {
    const fem::Assembler a(mesh, f);
    ASSERT_TRUE(a.contiguous_columns());
    const int nd = a.element_dofs();
    fem::SparseMatrix A = a.zero_matrix(), B = A;
    std::vector<double> ke(static_cast<std::size_t>(nd) * nd);
    for (int e = 0; e < mesh.element_count(); ++e) {
      for (std::size_t i = 0; i < ke.size(); ++i) ke[i] = std::sin(1.0 + e + 0.37 * static_cast<double>(i));
      const double s = 1.0 + 0.1 * e;
      a.add_scaled(e, ke.data(), s, A);
      if (nd == 2) a.add_scaled_block<2>(e, ke.data(), s, B);
      if (nd == 4) a.add_scaled_block<4>(e, ke.data(), s, B);
      if (nd == 6) a.add_scaled_block<6>(e, ke.data(), s, B);
    }
    for (Eigen::Index i = 0; i < A.nonZeros(); ++i) ASSERT_EQ(A.valuePtr()[i], B.valuePtr()[i]) << "field " << static_cast<int>(f);
  }
}

// K_G of constant element forces through the column runs against the same K_G from the
// forces at the Gauss points (beam_geometric's tables, the per-entry add): 1e-14 relative.
TEST(AssemblerBlocks, GeometricStiffnessPerElementAgainstGaussPoints) {
  const fem::Body b = body(kinds()[1].grain, 100, 0.0);
  fem::StructuralMatrices sm(b, fem::Field::lateral, fem::MassScheme::consistent, 5);
  std::vector<double> P_e(100), P_q(500);
  for (int e = 0; e < 100; ++e) {
    P_e[e] = 7.0e4 * std::cos(0.05 * e) - 1.0e4;
    for (int q = 0; q < 5; ++q) P_q[5 * e + q] = P_e[e];
  }
  fem::SparseMatrix A = sm.assembler().zero_matrix(), B = A;
  sm.fill_geometric_per_element(P_e, A);
  sm.fill_geometric(P_q, B);
  EXPECT_LT(relative_difference(A, B), 1e-14);
}

// K = K_EI + K_G in one pass (from the tables of each distinct element) against the copy of
// K_EI followed by the block add, on meshes of two segments: with different element lengths
// (every element its own table), and with the same lengths but different sections (the tables
// must tell the sections apart). The sums are associated per element in the one pass, so the
// values agree to round-off: a few units of the last place of the entry's scale
// sqrt(|K_ii K_jj|) + sqrt(|G_ii G_jj|) (an element matrix entry is bounded by its diagonals').
TEST(AssemblerBlocks, OnePassStiffnessIsCopyPlusGeometric) {
  fem::Section a, b;
  a.E = b.E = 30.0e6;
  a.area = 7.53;
  b.area = 5.1;
  a.I = 92.79;
  b.I = 61.0;
  fem::Section c = a;  // the same EA as a, another EI
  c.I = 61.0;
  struct Case {
    std::vector<fem::SegmentDivision> segments;
    fem::Section second;
  };
  for (const Case& k : {Case{{{40.0, 13, 1.0}, {60.0, 29, 1.3}}, b}, Case{{{50.0, 20, 1.0}, {50.0, 20, 1.0}}, c}}) {
    const fem::Body body2(fem::make_mesh(k.segments), {a, k.second}, {kinds()[0].grain, kinds()[0].grain}, {});
    fem::StructuralMatrices sm(body2, fem::Field::lateral, fem::MassScheme::consistent, 5);
    std::vector<double> P_e(static_cast<std::size_t>(body2.mesh().element_count()));
    for (std::size_t e = 0; e < P_e.size(); ++e) P_e[e] = 6.0e4 * std::sin(0.3 * static_cast<double>(e)) + 2.0e3;
    fem::SparseMatrix one = sm.assembler().zero_matrix(), two = one, G = one;
    for (Eigen::Index i = 0; i < one.nonZeros(); ++i) one.valuePtr()[i] = 1e300;  // every value must be written
    sm.stiffness_plus_geometric_per_element(P_e, one);
    std::copy(sm.stiffness().valuePtr(), sm.stiffness().valuePtr() + sm.stiffness().nonZeros(), two.valuePtr());
    sm.add_geometric_per_element(P_e, two);
    sm.fill_geometric_per_element(P_e, G);
    const fem::SparseMatrix& K0 = sm.stiffness();
    int compared = 0;
    for (int j = 0; j < one.outerSize(); ++j) {
      for (fem::SparseMatrix::InnerIterator it(one, j); it; ++it) {
        const Eigen::Index i = it.row();
        const double scale = std::sqrt(std::abs(K0.coeff(i, i) * K0.coeff(j, j))) +
                             std::sqrt(std::abs(G.coeff(i, i) * G.coeff(j, j)));
        ASSERT_LE(std::abs(it.value() - two.coeff(i, j)), 8.0 * std::numeric_limits<double>::epsilon() * scale)
            << "K(" << i << ", " << j << ") = " << it.value() << " against " << two.coeff(i, j);
        ++compared;
      }
    }
    EXPECT_EQ(compared, one.nonZeros());
  }
}
