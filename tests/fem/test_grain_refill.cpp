// The per-step refill of M(t) for non-uniform grains: the chained consistent refill (batched
// packed sums between breakpoints, values written without a clear) against an element-by-
// element assembly of KernelTables::bar_mass / beam_mass and a written-out rule on cut
// elements, on a mesh of three segments with graded elements; and every grain's point sampler
// (Grain::point_sampler) against Grain::mass at times stepping forward and backward across
// the table's rows and exactly at them.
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

constexpr int kPoints = 5;

// Three segments over [-50, 50]: a table grain on [-50, -10] whose entries -31.7 and -17.25
// fall inside elements, a tapered grain on [-10, 25] burning out from its aft end between
// 2.5 and 3.0 (a moving breakpoint), an end-burner on [25, 50] whose front crosses elements.
fem::Body three_segment_body() {
  auto table = std::make_shared<fem::TableGrain>(
      std::vector<double>{-50.0, -31.7, -17.25, -10.0}, std::vector<double>{0.0, 1.0, 2.0, 3.0},
      std::vector<std::vector<double>>{{0.014, 0.013, 0.011, 0.010},
                                       {0.010, 0.0095, 0.008, 0.007},
                                       {0.004, 0.005, 0.003, 0.002},
                                       {0.0, 0.0, 0.0, 0.0}},
      -50.0, -10.0);
  auto tapered = std::make_shared<fem::TaperedGrain>(-10.0, 25.0, 0.013, 0.007, 2.5, 3.0);
  auto burner = std::make_shared<fem::EndBurnerGrain>(25.0, 50.0, 0.009, fem::BurnFace::forward, 7.0);
  std::vector<fem::Section> s(3);
  for (fem::Section& x : s) {
    x.E = 30.0e6;
    x.area = 7.53;
    x.I = 92.79;
  }
  s[0].case_mass = 0.002;
  s[1].case_mass = 0.0015;
  s[2].case_mass = 0.001;
  return fem::Body(fem::make_mesh({{40.0, 13, 1.0}, {35.0, 11, 1.4}, {25.0, 9, 0.8}}), s, {table, tapered, burner}, {});
}

// M(t) element by element, as the refill was written before it was batched: on an element
// that a breakpoint cuts, the rule on each smooth piece with the shape functions at the
// mapped points; on the others, KernelTables::bar_mass or beam_mass of the line mass at the
// element's Gauss points, added through Assembler::add.
fem::SparseMatrix element_by_element(const fem::Body& b, const fem::StructuralMatrices& sm, double t) {
  const fem::Mesh& mesh = b.mesh();
  const fem::KernelTables tables(kPoints);
  const numerics::GaussRule& rule = tables.rule();
  const fem::Field field = sm.field();
  fem::SparseMatrix M = sm.assembler().zero_matrix();
  for (int e = 0; e < mesh.element_count(); ++e) {
    const double x0 = mesh.x[mesh.elements[e].n0], x1 = mesh.x[mesh.elements[e].n1], h = x1 - x0;
    const fem::Grain& g = b.element_grain(e);
    if (g.next_breakpoint(x0, t) < x1) {
      fem::Mat2 bar = fem::Mat2::Zero();
      fem::Mat4 beam = fem::Mat4::Zero();
      fem::for_each_smooth_piece(g, x0, x1, t, [&](double p, double q) {
        for (int k = 0; k < rule.size(); ++k) {
          const double x = p + 0.5 * (q - p) * (rule.points[k] + 1.0);
          const double xi = 2.0 * (x - x0) / h - 1.0;
          const double w = b.line_mass(e, x, t) * rule.weights[k] * 0.5 * (q - p);
          bar += w * fem::bar_shape(xi) * fem::bar_shape(xi).transpose();
          beam += w * fem::beam_shape(xi, h) * fem::beam_shape(xi, h).transpose();
        }
      });
      if (field == fem::Field::axial) sm.assembler().add(e, bar, M);
      if (field == fem::Field::lateral) sm.assembler().add(e, beam, M);
      continue;
    }
    std::vector<double> m(kPoints);
    for (int k = 0; k < kPoints; ++k) m[k] = b.line_mass(e, x0 + 0.5 * h * (rule.points[k] + 1.0), t);
    if (field == fem::Field::axial) sm.assembler().add(e, tables.bar_mass(m.data(), h), M);
    if (field == fem::Field::lateral) sm.assembler().add(e, tables.beam_mass(m.data(), h), M);
  }
  return M;
}

double relative_difference(const fem::SparseMatrix& A, const fem::SparseMatrix& B) {
  double diff = 0.0, scale = 0.0;
  for (Eigen::Index i = 0; i < B.nonZeros(); ++i) {
    diff = std::max(diff, std::abs(A.valuePtr()[i] - B.valuePtr()[i]));
    scale = std::max(scale, std::abs(B.valuePtr()[i]));
  }
  return diff / scale;
}

}  // namespace

// The packed sums of a run of elements are the entries of bar_mass and beam_mass before the
// h/2 and rotation factors: with h = 2 the rotation factor is 1, so each sum is the matrix's
// entry. Tolerance 1e-15 relative (the two add the same products in another grouping).
TEST(GrainRefill, RunSumsAreTheElementMatrices) {
  const fem::KernelTables tables(kPoints);
  constexpr std::size_t kElements = 7;
  std::vector<double> m(kElements * kPoints);
  for (std::size_t i = 0; i < m.size(); ++i) m[i] = 0.01 + 0.003 * std::sin(0.7 * static_cast<double>(i));
  std::vector<double> bar(kElements * 3), beam(kElements * 10);
  tables.bar_mass_sums(m.data(), kElements, bar.data());
  tables.beam_mass_sums(m.data(), kElements, beam.data());
  const int upper[10][2] = {{0, 0}, {0, 1}, {1, 1}, {0, 2}, {1, 2}, {2, 2}, {0, 3}, {1, 3}, {2, 3}, {3, 3}};
  for (std::size_t e = 0; e < kElements; ++e) {
    const fem::Mat2 Mb = tables.bar_mass(&m[e * kPoints], 2.0);
    const fem::Mat4 Mq = tables.beam_mass(&m[e * kPoints], 2.0);
    EXPECT_NEAR(bar[e * 3 + 0], Mb(0, 0), 1e-15 * Mb(0, 0));
    EXPECT_NEAR(bar[e * 3 + 1], Mb(0, 1), 1e-15 * Mb(0, 0));
    EXPECT_NEAR(bar[e * 3 + 2], Mb(1, 1), 1e-15 * Mb(0, 0));
    for (int k = 0; k < 10; ++k)
      EXPECT_NEAR(beam[e * 10 + k], Mq(upper[k][0], upper[k][1]), 1e-15 * Mq(0, 0)) << "element " << e << ", entry " << k;
  }
}

// The chained refill against the element-by-element assembly, both fields, at times when
// the table's entries, the taper's burnout point and the end-burner's front cut elements,
// at a table row time exactly and after burnout: 1e-14 of the largest entry. The matrix is
// filled with garbage first, since the refill writes every value instead of clearing.
TEST(GrainRefill, ChainedRefillAgainstElementByElementQuadrature) {
  const fem::Body b = three_segment_body();
  fem::LineMassSampler sampler(b, kPoints);
  for (fem::Field f : {fem::Field::axial, fem::Field::lateral}) {
    fem::StructuralMatrices sm(b, f, fem::MassScheme::consistent, kPoints);
    ASSERT_FALSE(sm.mass_is_separable());
    fem::SparseMatrix M = sm.assembler().zero_matrix();
    for (double t : {0.0, 0.37, 1.0, 1.3, 2.0, 2.61, 2.9, 3.0, 3.4, 1.7}) {
      for (Eigen::Index i = 0; i < M.nonZeros(); ++i) M.valuePtr()[i] = std::numeric_limits<double>::quiet_NaN();
      sm.fill_mass(t, sampler.at(t), M);
      const fem::SparseMatrix ref = element_by_element(b, sm, t);
      EXPECT_LT(relative_difference(M, ref), 1e-14) << "field " << static_cast<int>(f) << ", t = " << t;
      // Exactly symmetric, as the effective solver's check expects.
      const Eigen::MatrixXd D(M);
      EXPECT_EQ((D - D.transpose()).cwiseAbs().maxCoeff(), 0.0) << "field " << static_cast<int>(f) << ", t = " << t;
    }
  }
}

// Every grain's point sampler gives the doubles of Grain::mass at its points, at times going
// forward through the table's row intervals, exactly at its rows (0, 1, 2 and the last, 3),
// backward, before 0 and after the last row; the points are a mesh's Gauss points, the
// table's own entries and points outside the grain. Tolerance: none (the same double).
TEST(GrainRefill, PointSamplersAreMassAcrossIntervals) {
  const fem::Body b = three_segment_body();
  fem::PortGrainHistory h;
  h.stations = {-50.0, -23.3, 0.0, 26.7, 50.0};
  h.dt = 1.0;
  h.radius = {2.0, 2.0, 2.0, 2.0, 2.0, 3.2, 3.0, 2.8, 2.7, 2.6, 5.4, 4.9, 4.2, 3.9, 3.8};
  h.radius_rate = {1.4, 1.2, 1.0, 0.9, 0.8, 1.6, 1.4, 1.1, 1.0, 0.9, 2.0, 1.8, 1.3, 1.1, 1.0};
  h.face_aft = {-50.0, -47.5, -44.1};
  h.face_aft_rate = {2.4, 2.6, 3.1};
  h.face_fwd = {50.0, 50.0, 50.0};
  h.face_fwd_rate = {0.0, 0.0, 0.0};
  h.aft_face_burns = true;
  h.burned_out = false;
  const std::shared_ptr<const fem::Grain> grains[] = {
      std::make_shared<fem::TableGrain>(std::vector<double>{-50.0, -31.7, -17.25, -10.0},
                                        std::vector<double>{0.0, 1.0, 2.0, 3.0},
                                        std::vector<std::vector<double>>{{0.014, 0.013, 0.011, 0.010},
                                                                         {0.010, 0.0095, 0.008, 0.007},
                                                                         {0.004, 0.005, 0.003, 0.002},
                                                                         {0.0, 0.0, 0.0, 0.0}},
                                        -50.0, -10.0),
      std::make_shared<fem::TaperedGrain>(-50.0, 50.0, 0.014, 0.006, 2.5, 3.0),
      std::make_shared<fem::EndBurnerGrain>(-50.0, 50.0, 0.011, fem::BurnFace::aft, 50.0),
      std::make_shared<fem::UniformGrain>(0.011, 0.004),
      std::make_shared<fem::PortGrain>(5.0, 1.6e-4, std::move(h))};
  std::vector<double> x = fem::element_gauss_points(b.mesh(), numerics::gauss_legendre(kPoints));
  for (double v : {-60.0, -50.0, -31.7, -17.25, -10.0, 0.0, 26.7, 50.0, 60.0}) x.push_back(v);
  std::sort(x.begin(), x.end());
  const double times[] = {0.0, 0.25, 0.999, 1.0, 1.5, 2.0, 2.7, 1.2, 0.5, 1.0, -0.1, 0.0, 2.99, 3.0, 3.5, 2.2, 0.0};
  for (std::size_t g = 0; g < std::size(grains); ++g) {
    const auto sampler = grains[g]->point_sampler(x);
    ASSERT_EQ(sampler->size(), x.size());
    std::vector<double> m(x.size());
    for (double t : times) {
      std::fill(m.begin(), m.end(), -1.0);
      sampler->mass_at(t, m);
      for (std::size_t i = 0; i < x.size(); ++i)
        ASSERT_EQ(m[i], grains[g]->mass(x[i], t)) << "grain " << g << ", t = " << t << ", x = " << x[i];
    }
  }
}
