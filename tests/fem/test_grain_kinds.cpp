// The table, tapered and end-burner grains against hand integration: mass, centre of mass and
// mass rate of the grain and of the assembled element matrices, with the element integrals
// split at the grains' breakpoints; the uniform grain as a special case of table and tapered.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "fem/end_burner_grain.h"
#include "fem/quasi_static_force.h"
#include "fem/rigid_modes.h"
#include "fem/structural_matrices.h"
#include "fem/table_grain.h"
#include "fem/tapered_grain.h"
#include "numerics/parameter_error.h"

using namespace vmbeam::fem;

namespace {

constexpr double L = 10.0;        // body [-5, 5]
constexpr double kCase = 0.25;    // case mass per length

// One segment over [-L/2, L/2] with n elements (graded, so element ends fall anywhere).
Body body_with(std::shared_ptr<const Grain> grain, int n, double case_mass = kCase, double grading = 1.7) {
  Section s{1.0e3, 1.0, 1.0, case_mass};
  return Body(make_mesh({{L, n, grading}}), {s}, {std::move(grain)}, {});
}

// 1^T M 1 for the bar, and r^T M r for the lateral translation and rotation: M(t), S(t), J(t)
// of the line mass as the assembled matrices carry them.
struct AssembledMoments {
  double bar_mass, beam_mass, beam_first, beam_second;
};
AssembledMoments assembled(const Body& body, double t, MassScheme scheme = MassScheme::consistent, bool rate = false) {
  AssembledMoments out{};
  for (Field f : {Field::axial, Field::lateral}) {
    StructuralMatrices sm(body, f, scheme, 5);
    SparseMatrix M = sm.assembler().zero_matrix();
    if (rate) sm.fill_mass_rate(t, M); else sm.fill_mass(t, M);
    const RigidBasis rb = rigid_basis(body.mesh(), f);
    const Eigen::MatrixXd G = rb.vectors.transpose() * (M * rb.vectors);
    if (f == Field::axial) {
      out.bar_mass = G(0, 0);
    } else {
      out.beam_mass = G(0, 0);
      out.beam_first = G(0, 1);
      out.beam_second = G(1, 1);
    }
  }
  return out;
}

// Hand integrals of a function linear between the points (a, f_a) and (b, f_b): the
// trapezoid for int f, and int x f = (b - a)/6 (f_a (2a + b) + f_b (a + 2b)).
double linear_mass(double a, double b, double fa, double fb) { return 0.5 * (b - a) * (fa + fb); }
double linear_moment(double a, double b, double fa, double fb) {
  return (b - a) / 6.0 * (fa * (2 * a + b) + fb * (a + 2 * b));
}
double linear_second(double a, double b, double fa, double fb) {
  // int x^2 f over [a, b] for linear f: Simpson's rule is exact for the cubic.
  const double c = 0.5 * (a + b);
  return (b - a) / 6.0 * (a * a * fa + 4.0 * c * c * 0.5 * (fa + fb) + b * b * fb);
}

// ---- the table ----------------------------------------------------------------------------

// x entries that fall inside elements of the graded 4-element mesh (nodes -5, -2.9, 0, 2.9, 5).
const std::vector<double> kTx{-5.0, -1.3, 2.2, 5.0};
const std::vector<double> kTt{0.0, 1.0, 2.0};
const std::vector<std::vector<double>> kTm{{3.0, 2.0, 1.5, 1.0}, {2.0, 1.5, 1.5, 0.5}, {0.0, 0.0, 0.0, 0.0}};

std::shared_ptr<TableGrain> table() { return std::make_shared<TableGrain>(kTx, kTt, kTm, -5.0, 5.0); }

// The table's row at time t by hand (bilinear: linear in t between rows).
std::vector<double> row_at(double t) {
  std::vector<double> r(kTx.size(), 0.0);
  if (t >= kTt.back()) return r;
  const int i = t < 1.0 ? 0 : 1;
  const double b = (t - kTt[i]) / (kTt[i + 1] - kTt[i]);
  for (std::size_t j = 0; j < r.size(); ++j) r[j] = (1 - b) * kTm[i][j] + b * kTm[i + 1][j];
  return r;
}

TEST(TableGrain, BilinearBetweenEntries) {
  const auto g = table();
  // x = 0.45 is halfway between -1.3 and 2.2; t = 0.25 a quarter of the way to the second row.
  const double m0 = 0.5 * (2.0 + 1.5), m1 = 0.5 * (1.5 + 1.5);
  EXPECT_NEAR(g->mass(0.45, 0.25), 0.75 * m0 + 0.25 * m1, 1e-15);
  EXPECT_NEAR(g->rate(0.45, 0.25), (m1 - m0) / 1.0, 1e-15);  // the rate of the first interval
  EXPECT_NEAR(g->rate(0.45, 1.5), (0.0 - m1) / 1.0, 1e-15);  // the second
  EXPECT_EQ(g->mass(0.45, 2.5), 0.0);                        // zero after the last time
  EXPECT_EQ(g->rate(0.45, 2.5), 0.0);
  EXPECT_EQ(g->burnout_time(), 2.0);
  EXPECT_EQ(g->next_breakpoint(-5.0, 0.3), -1.3);
  EXPECT_EQ(g->next_breakpoint(-1.3, 0.3), 2.2);
}

// M(t), S(t), J(t) and dM/dt of the body, from mass_moments, mass_rate and the assembled bar and
// beam matrices, against the hand integrals of the interpolated rows (1e-13 relative).
TEST(TableGrain, MassMomentsAndRateAgainstHandIntegration) {
  const Body body = body_with(table(), 4);
  for (double t : {0.0, 0.3, 1.0, 1.7, 2.0, 2.5}) {
    const std::vector<double> r = row_at(t);
    double M = kCase * L, S = 0.0, J = kCase * 2.0 * 125.0 / 3.0;
    for (std::size_t j = 0; j + 1 < kTx.size(); ++j) {
      M += linear_mass(kTx[j], kTx[j + 1], r[j], r[j + 1]);
      S += linear_moment(kTx[j], kTx[j + 1], r[j], r[j + 1]);
      J += linear_second(kTx[j], kTx[j + 1], r[j], r[j + 1]);
    }
    const auto mm = body.mass_moments(t);
    EXPECT_NEAR(mm.mass, M, 1e-13 * M) << t;
    EXPECT_NEAR(mm.first, S, 1e-13 * M * L) << t;
    EXPECT_NEAR(mm.second, J, 1e-13 * J) << t;
    const auto a = assembled(body, t);
    EXPECT_NEAR(a.bar_mass, M, 1e-13 * M) << t;
    EXPECT_NEAR(a.beam_mass, M, 1e-13 * M) << t;
    EXPECT_NEAR(a.beam_first, S, 1e-13 * M * L) << t;
    EXPECT_NEAR(a.beam_second, J, 1e-13 * J) << t;
    // The rate of a row interval: the difference of its rows over its length.
    double rate = 0.0;
    if (t < 2.0) {
      const int i = t < 1.0 ? 0 : 1;
      for (std::size_t j = 0; j + 1 < kTx.size(); ++j)
        rate += linear_mass(kTx[j], kTx[j + 1], kTm[i + 1][j] - kTm[i][j], kTm[i + 1][j + 1] - kTm[i][j + 1]);
    }
    EXPECT_NEAR(body.mass_rate(t), rate, 1e-13 * M) << t;
    EXPECT_NEAR(assembled(body, t, MassScheme::consistent, true).bar_mass, rate, 1e-13 * M) << t;
  }
}

// The burnout and depletion times are those of the segment's part of the rows: a zero beyond
// the segment's end does not count.
TEST(TableGrain, BurnoutAndDepletionOverTheSegment) {
  const TableGrain g({-6.0, -5.5, 0.0, 6.0}, {0.0, 1.0, 2.0, 3.0},
                     {{2.0, 2.0, 2.0, 2.0}, {0.0, 1.0, 0.5, 1.0}, {0.0, 0.5, 0.0, 0.5}, {0.0, 0.0, 0.0, 0.0}},
                     -5.0, 5.0);
  EXPECT_EQ(g.depletion_time(), 2.0);  // the zero at x = -6 (t = 1) is off the segment
  EXPECT_EQ(g.burnout_time(), 3.0);
  const TableGrain h({-5.0, 5.0}, {0.0, 1.0, 2.0}, {{2.0, 2.0}, {0.0, 1.0}, {0.0, 0.0}}, -5.0, 5.0);
  EXPECT_EQ(h.depletion_time(), 1.0);
  EXPECT_EQ(h.burnout_time(), 2.0);
}

// Each bad table is refused with the parameter and the entry named.
void expect_refused(const std::vector<double>& x, const std::vector<double>& t,
                    const std::vector<std::vector<double>>& m, const std::string& parameter,
                    std::optional<std::size_t> index) {
  try {
    TableGrain(x, t, m, -5.0, 5.0);
    ADD_FAILURE() << "accepted; expected a refusal naming " << parameter;
  } catch (const vmbeam::numerics::ParameterError& e) {
    EXPECT_EQ(e.parameter(), parameter) << e.what();
    EXPECT_EQ(e.index(), index) << e.what();
  }
}

TEST(TableGrain, BadTablesAreRefusedNamingTheEntry) {
  const std::vector<double> x{-5.0, 0.0, 5.0}, t{0.0, 1.0};
  const std::vector<std::vector<double>> m{{1.0, 1.0, 1.0}, {0.0, 0.0, 0.0}};
  expect_refused({-5.0, 0.0, 0.0, 5.0}, t, {{1, 1, 1, 1}, {0, 0, 0, 0}}, "x", 2);  // not increasing
  expect_refused({-4.0, 0.0, 5.0}, t, m, "x", 0);                                  // misses the aft end
  expect_refused({-5.0, 0.0, 4.0}, t, m, "x", 2);                                  // misses the forward end
  expect_refused(x, {0.5, 1.0}, m, "t", 0);                                        // not from 0
  expect_refused(x, {0.0, 1.0, 1.0}, {{1, 1, 1}, {1, 1, 1}, {0, 0, 0}}, "t", 2);    // not increasing
  expect_refused(x, t, {{1.0, 1.0, 1.0}}, "mass", std::nullopt);                   // a row missing
  expect_refused(x, t, {{1.0, 1.0}, {0.0, 0.0, 0.0}}, "mass", 0);                  // a short row
  expect_refused(x, t, {{1.0, -1.0, 1.0}, {0.0, 0.0, 0.0}}, "mass[0]", 1);         // negative
  expect_refused(x, {0.0, 1.0, 2.0}, {{1, 1, 1}, {1, 2, 1}, {0, 0, 0}}, "mass[1]", 1);  // increasing
  expect_refused(x, t, {{1.0, 1.0, 1.0}, {0.0, 0.1, 0.0}}, "mass[1]", 1);          // not burned out
}

// ---- the tapered grain --------------------------------------------------------------------

constexpr double kMa = 3.0, kMf = 1.0;  // propellant per length at the aft and forward ends

// int of P(s) / (a + b s) over [s0, s1] for P(s) = p0 + p1 s + p2 s^2 (b != 0), by division:
// P = (q0 + q1 s)(a + b s) + r, so the integral is that of q0 + q1 s plus r/b ln(a + b s).
double rational_integral(double p0, double p1, double p2, double a, double b, double s0, double s1) {
  const double q1 = p2 / b;
  const double q0 = (p1 - q1 * a) / b;
  const double r = p0 - q0 * a;
  return q0 * (s1 - s0) + 0.5 * q1 * (s1 * s1 - s0 * s0) + r / b * std::log((a + b * s1) / (a + b * s0));
}

// M_p(t), S_p(t) and dM_p/dt of the tapered grain in closed form. With s = (x + L/2) / L,
// m0 = kMa + (kMf - kMa) s and t_b = ta + (tf - ta) s, the burning points are those with
// t_b(s) > t, and m = m0 - t m0 / t_b there.
struct Closed {
  double M, S, rate;
};
Closed tapered_closed(double ta, double tf, double t) {
  const double dm = kMf - kMa, dt = tf - ta;
  double s0 = 0.0, s1 = 1.0;  // the burning range of s
  if (dt != 0.0) {
    const double sb = std::clamp((t - ta) / dt, 0.0, 1.0);
    if (dt > 0.0) s0 = sb; else s1 = sb;
  } else if (t >= ta) {
    s1 = s0;
  }
  if (!(s1 > s0)) return {0.0, 0.0, 0.0};
  // x = -L/2 + L s: int m dx = L int m ds, int x m dx = L int (-L/2 + L s) m ds.
  const double m_int = kMa * (s1 - s0) + 0.5 * dm * (s1 * s1 - s0 * s0);
  const double ms_int = 0.5 * kMa * (s1 * s1 - s0 * s0) + dm / 3.0 * (s1 * s1 * s1 - s0 * s0 * s0);
  double over = 0.0, over_s = 0.0;  // int m0 / t_b ds and int s m0 / t_b ds
  if (dt != 0.0) {
    over = rational_integral(kMa, dm, 0.0, ta, dt, s0, s1);
    over_s = rational_integral(0.0, kMa, dm, ta, dt, s0, s1);
  } else {
    over = m_int / ta;
    over_s = ms_int / ta;
  }
  Closed c;
  c.M = L * (m_int - t * over);
  c.S = L * (-0.5 * L * (m_int - t * over) + L * (ms_int - t * over_s));
  c.rate = -L * over;
  return c;
}

// Every point burning out together, and point by point (the aft end first, then the forward
// end first), on a graded mesh where the burnout point lies inside elements: M, S and dM/dt
// against the closed forms (1e-12 relative), from the grain, the body and the matrices.
TEST(TaperedGrain, MassMomentsAndRateAgainstClosedForms) {
  for (auto [ta, tf] : {std::pair{2.0, 2.0}, std::pair{1.0, 3.0}, std::pair{3.0, 1.5}}) {
    const auto grain = std::make_shared<TaperedGrain>(-5.0, 5.0, kMa, kMf, ta, tf);
    EXPECT_FALSE(grain->uniform_in_x());
    EXPECT_EQ(grain->burnout_time(), std::max(ta, tf));
    EXPECT_EQ(grain->depletion_time(), std::min(ta, tf));
    const Body body = body_with(grain, 7);
    for (double t : {0.0, 0.4, 1.2, 1.77, 2.3, 2.95, 3.5}) {
      const Closed c = tapered_closed(ta, tf, t);
      const double M = c.M + kCase * L;
      const auto mm = body.mass_moments(t);
      // m_prop is rational in x with two burnout times: 8 points over the whole segment give
      // 1e-9, the 5-point rule on each of the 7 elements round-off.
      EXPECT_NEAR(propellant_mass(*grain, -5.0, 5.0, t), c.M, 1e-8 * M) << ta << " " << tf << " " << t;
      EXPECT_NEAR(mm.mass, M, 1e-12 * M) << ta << " " << tf << " " << t;
      EXPECT_NEAR(mm.first, c.S, 1e-12 * M * L) << ta << " " << tf << " " << t;
      EXPECT_NEAR(body.mass_rate(t), c.rate, 1e-12 * M) << ta << " " << tf << " " << t;
      const auto a = assembled(body, t);
      EXPECT_NEAR(a.bar_mass, M, 1e-12 * M) << ta << " " << tf << " " << t;
      EXPECT_NEAR(a.beam_first, c.S, 1e-12 * M * L) << ta << " " << tf << " " << t;
      EXPECT_NEAR(assembled(body, t, MassScheme::consistent, true).bar_mass, c.rate, 1e-12 * M);
    }
  }
}

TEST(TaperedGrain, BadParametersAreRefusedByName) {
  auto name_of = [](auto&& make) {
    try {
      make();
    } catch (const vmbeam::numerics::ParameterError& e) {
      return e.parameter();
    }
    return std::string("accepted");
  };
  EXPECT_EQ(name_of([] { TaperedGrain(-5, 5, -1.0, 1.0, 1.0, 1.0); }), "propellant_mass_aft");
  EXPECT_EQ(name_of([] { TaperedGrain(-5, 5, 1.0, NAN, 1.0, 1.0); }), "propellant_mass_fwd");
  EXPECT_EQ(name_of([] { TaperedGrain(-5, 5, 1.0, 1.0, 0.0, 1.0); }), "burnout_time_aft");
  EXPECT_EQ(name_of([] { TaperedGrain(-5, 5, 1.0, 1.0, 1.0, -2.0); }), "burnout_time_fwd");
  EXPECT_EQ(name_of([] { EndBurnerGrain(-5, 5, 0.0, BurnFace::aft, 1.0); }), "propellant_mass");
  EXPECT_EQ(name_of([] { EndBurnerGrain(-5, 5, 1.0, BurnFace::aft, 0.0); }), "front_speed");
}

// ---- the end-burner -----------------------------------------------------------------------

constexpr double kMp = 2.0, kV = 4.0;  // propellant per length and front speed: t_b = 2.5

// The front's place, and M, S, dM/dt by hand: the grain fills [x_f, 5] (aft face) or [-5, x_f].
Closed end_burner_closed(BurnFace face, double t) {
  const double tb = L / kV;
  const double tt = std::clamp(t, 0.0, tb);
  const double a = face == BurnFace::aft ? -5.0 + kV * tt : -5.0;
  const double b = face == BurnFace::aft ? 5.0 : 5.0 - kV * tt;
  return {kMp * (b - a) + kCase * L, 0.5 * kMp * (b * b - a * a), t < tb ? -kMp * kV : 0.0};
}

// The front at times that put it on a node, on a Gauss point and between them: M, S, dM/dt of
// the body and of the assembled consistent and lumped matrices, both faces (1e-13).
TEST(EndBurnerGrain, MassMomentsAndRateAgainstHandIntegration) {
  for (BurnFace face : {BurnFace::aft, BurnFace::forward}) {
    const auto grain = std::make_shared<EndBurnerGrain>(-5.0, 5.0, kMp, face, kV);
    EXPECT_EQ(grain->burnout_time(), 2.5);
    const Body body = body_with(grain, 5, kCase, 1.0);  // nodes at -5, -3, ..., 5
    const double xg = -3.0 + 1.0 * (1.0 - 0.9061798459386640);  // the 5-point rule's first point in [-3, -1]
    for (double t : {0.0, 0.1, 0.5, (xg + 5.0) / kV, 0.77, 1.25, 2.4999, 2.5, 3.0}) {
      const Closed c = end_burner_closed(face, t);
      const auto mm = body.mass_moments(t);
      EXPECT_NEAR(mm.mass, c.M, 1e-13 * c.M) << t;
      EXPECT_NEAR(mm.first, c.S, 1e-13 * c.M * L) << t;
      EXPECT_NEAR(body.mass_rate(t), c.rate, 1e-13 * c.M) << t;
      for (MassScheme scheme : {MassScheme::consistent, MassScheme::lumped}) {
        const auto a = assembled(body, t, scheme);
        EXPECT_NEAR(a.bar_mass, c.M, 1e-13 * c.M) << t;
        EXPECT_NEAR(a.beam_mass, c.M, 1e-13 * c.M) << t;
        if (scheme == MassScheme::consistent) {
          EXPECT_NEAR(a.beam_first, c.S, 1e-13 * c.M * L) << t;
        }
        const auto r = assembled(body, t, scheme, true);
        EXPECT_NEAR(r.bar_mass, c.rate, 1e-13 * c.M) << t;
        EXPECT_NEAR(r.beam_mass, c.rate, 1e-13 * c.M) << t;
      }
    }
  }
}

// As the front crosses an element (its five Gauss points and the node at its end) M(t) falls
// linearly, without the jumps a Gauss rule over the cut element would give: 400 times across
// [-3, -1], every one within 1e-13 of the line.
TEST(EndBurnerGrain, AssembledMassFallsLinearlyAcrossGaussPointsAndNodes) {
  const auto grain = std::make_shared<EndBurnerGrain>(-5.0, 5.0, kMp, BurnFace::aft, kV);
  const Body body = body_with(grain, 5, kCase, 1.0);
  StructuralMatrices bar(body, Field::axial, MassScheme::consistent, 5);
  StructuralMatrices beam(body, Field::lateral, MassScheme::consistent, 5);
  SparseMatrix Mb = bar.assembler().zero_matrix(), Ml = beam.assembler().zero_matrix();
  const RigidBasis rl = rigid_basis(body.mesh(), Field::lateral);
  const Eigen::VectorXd ones = Eigen::VectorXd::Ones(bar.size());
  double worst = 0.0;
  for (int k = 0; k <= 400; ++k) {
    const double t = (2.0 + 2.0 * k / 400.0) / kV;  // front from -3 to -1
    bar.fill_mass(t, Mb);
    beam.fill_mass(t, Ml);
    const double exact = end_burner_closed(BurnFace::aft, t).M;
    worst = std::max({worst, std::abs(ones.dot(Mb * ones) - exact), std::abs(rl.vectors.col(0).dot(Ml * rl.vectors.col(0)) - exact)});
  }
  EXPECT_LT(worst, 1e-13 * end_burner_closed(BurnFace::aft, 0.0).M);
}

// dM/dt of the matrices is the time derivative of M(t), entry by entry: the front's
// concentrated rate -m_p v N(x_f) N(x_f)^T against a central difference of fill_mass
// (M_e(t) is a polynomial of degree 7 in t while the front is in the element: the difference
// is exact to O(dt^2); 1e-7 of the largest entry).
TEST(EndBurnerGrain, MassRateMatrixIsTheDerivativeOfTheMassMatrix) {
  for (BurnFace face : {BurnFace::aft, BurnFace::forward}) {
    const auto grain = std::make_shared<EndBurnerGrain>(-5.0, 5.0, kMp, face, kV);
    const Body body = body_with(grain, 5, kCase, 1.0);
    for (Field f : {Field::axial, Field::lateral}) {
      for (MassScheme scheme : {MassScheme::consistent, MassScheme::lumped}) {
        StructuralMatrices sm(body, f, scheme, 5);
        SparseMatrix Mp = sm.assembler().zero_matrix(), Mm = Mp, R = Mp;
        const double t = 0.61, dt = 1e-5;
        sm.fill_mass(t + dt, Mp);
        sm.fill_mass(t - dt, Mm);
        sm.fill_mass_rate(t, R);
        const Eigen::MatrixXd fd = (Eigen::MatrixXd(Mp) - Eigen::MatrixXd(Mm)) / (2 * dt);
        const Eigen::MatrixXd exact = Eigen::MatrixXd(R);
        EXPECT_GT(exact.cwiseAbs().maxCoeff(), 0.1);
        EXPECT_LT((fd - exact).cwiseAbs().maxCoeff(), 1e-7 * exact.cwiseAbs().maxCoeff())
            << static_cast<int>(f) << " " << static_cast<int>(scheme);
      }
    }
  }
}

// The quasi-static axial force P(x) = F_a + (T/M) m_aft(x) and the gas mass flow Mdot(x) (the
// front's rate passes every point aft of it) at points on both sides of the front (1e-12).
TEST(EndBurnerGrain, QuasiStaticForceAndMassFlowAroundTheFront) {
  const auto grain = std::make_shared<EndBurnerGrain>(-5.0, 5.0, kMp, BurnFace::aft, kV);
  const Body body = body_with(grain, 5, kCase, 1.0);
  const double t = 0.7;  // the front at -2.2, inside the second element
  const double xf = -5.0 + kV * t;
  const std::vector<double> x{-4.5, -2.5, -2.21, -2.19, -1.0, 3.0};
  QuasiStaticAxialForce qs(body, x);
  EndForces ends;
  ends.forward = 10.0;
  ends.nozzle = 3.0;
  std::vector<double> P(x.size()), Mdot(x.size());
  qs.evaluate(t, ends, P);
  qs.mass_flow(t, Mdot);
  const double M = end_burner_closed(BurnFace::aft, t).M;
  for (std::size_t k = 0; k < x.size(); ++k) {
    const double m_aft = kCase * (x[k] + 5.0) + kMp * std::max(0.0, x[k] - xf);
    EXPECT_NEAR(P[k], ends.nozzle + ends.thrust() / M * m_aft, 1e-12 * ends.forward) << x[k];
    EXPECT_NEAR(Mdot[k], x[k] < xf ? kMp * kV : 0.0, 1e-12 * kMp * kV) << x[k];
  }
}

// ---- the uniform grain as a special case --------------------------------------------------

// A table [[m, m], [0, 0]] over [0, t_b] and a tapered grain with equal ends and one burnout
// time are the uniform burn m (1 - t/t_b): their mass and rate matrices (both schemes, both
// fields; the table through the quadrature path, the uniform grain through its scaled unit
// matrices), mass moments, mass rate, quasi-static force and mass flow agree to 1e-12.
TEST(GrainSpecialCases, UniformIsATableAndATaperedGrain) {
  const double m = 1.5, tb = 2.0;
  const auto uniform = std::make_shared<UniformGrain>(m, m / tb);
  const std::vector<std::shared_ptr<const Grain>> others{
      std::make_shared<TableGrain>(std::vector<double>{-5.0, 5.0}, std::vector<double>{0.0, tb},
                                   std::vector<std::vector<double>>{{m, m}, {0.0, 0.0}}, -5.0, 5.0),
      std::make_shared<TaperedGrain>(-5.0, 5.0, m, m, tb, tb)};
  const Body ref = body_with(uniform, 9);
  for (const auto& g : others) {
    const Body body = body_with(g, 9);
    for (double t : {0.0, 0.37, 1.0, 1.9, 2.5}) {
      for (Field f : {Field::axial, Field::lateral, Field::frame}) {
        for (MassScheme scheme : {MassScheme::consistent, MassScheme::lumped}) {
          StructuralMatrices a(ref, f, scheme, 5), b(body, f, scheme, 5);
          SparseMatrix Ma = a.assembler().zero_matrix(), Mb = Ma, Ra = Ma, Rb = Ma;
          a.fill_mass(t, Ma);
          b.fill_mass(t, Mb);
          a.fill_mass_rate(t, Ra);
          b.fill_mass_rate(t, Rb);
          const double scale = Eigen::MatrixXd(Ma).cwiseAbs().maxCoeff();
          EXPECT_LT((Eigen::MatrixXd(Ma) - Eigen::MatrixXd(Mb)).cwiseAbs().maxCoeff(), 1e-12 * scale);
          EXPECT_LT((Eigen::MatrixXd(Ra) - Eigen::MatrixXd(Rb)).cwiseAbs().maxCoeff(), 1e-12 * scale / tb);
        }
      }
      const auto ma = ref.mass_moments(t), mb = body.mass_moments(t);
      EXPECT_NEAR(ma.mass, mb.mass, 1e-12 * ma.mass);
      EXPECT_NEAR(ma.first, mb.first, 1e-12 * ma.mass * L);
      EXPECT_NEAR(ma.second, mb.second, 1e-12 * ma.second);
      EXPECT_NEAR(ref.mass_rate(t), body.mass_rate(t), 1e-12 * ma.mass / tb);
      const std::vector<double> x{-5.0, -1.1, 0.0, 2.4, 5.0};
      std::vector<double> Pa(5), Pb(5), Qa(5), Qb(5);
      EndForces ends;
      ends.forward = 7.0;
      ends.nozzle = 2.0;
      QuasiStaticAxialForce(ref, x).evaluate(t, ends, Pa);
      QuasiStaticAxialForce(body, x).evaluate(t, ends, Pb);
      QuasiStaticAxialForce(ref, x).mass_flow(t, Qa);
      QuasiStaticAxialForce(body, x).mass_flow(t, Qb);
      for (int k = 0; k < 5; ++k) {
        EXPECT_NEAR(Pa[k], Pb[k], 1e-12 * ends.forward);
        EXPECT_NEAR(Qa[k], Qb[k], 1e-12 * m * L / tb);
      }
    }
  }
}

// The lumped rate matrix of a grain that is not uniform is the derivative of the lumped mass
// (HRZ is homogeneous of degree one), not zero: a tapered grain burning out together, whose
// lumped M(t) is linear in t, against the difference of two fills (1e-9).
TEST(GrainSpecialCases, LumpedRateOfANonUniformGrainIsTheDerivative) {
  const auto grain = std::make_shared<TaperedGrain>(-5.0, 5.0, kMa, kMf, 2.0, 2.0);
  const Body body = body_with(grain, 6);
  for (Field f : {Field::axial, Field::lateral}) {
    StructuralMatrices sm(body, f, MassScheme::lumped, 5);
    SparseMatrix M0 = sm.assembler().zero_matrix(), M1 = M0, R = M0;
    sm.fill_mass(0.5, M0);
    sm.fill_mass(1.0, M1);
    sm.fill_mass_rate(0.7, R);
    const Eigen::MatrixXd fd = (Eigen::MatrixXd(M1) - Eigen::MatrixXd(M0)) / 0.5;
    EXPECT_GT(fd.cwiseAbs().maxCoeff(), 0.1);
    EXPECT_LT((fd - Eigen::MatrixXd(R)).cwiseAbs().maxCoeff(), 1e-9 * fd.cwiseAbs().maxCoeff());
  }
}

}  // namespace

// A body whose grains are all separable in time takes its mass moments from sums made at
// construction (no quadrature per call): against the closed forms of a linear taper burning out
// at once, with the case and a point mass, before, during and after the burn, and against the
// quadrature of another rule (exact for these polynomials) that does not take the shortcut.
TEST(Body, SeparableMassMomentsAgainstClosedForms) {
  constexpr double tb = 2.0;
  const auto grain = std::make_shared<TaperedGrain>(-5.0, 5.0, kMa, kMf, tb, tb);
  ASSERT_TRUE(grain->separable_in_time());
  const Section s{1.0e3, 1.0, 1.0, kCase};
  const PointMass p{0.8, 0.05, 3.5};
  const Body body(make_mesh({{L, 7, 1.7}}), {s}, {grain}, {p});
  for (double t : {0.0, 0.6, 1.3, 2.0, 2.7}) {
    const double f = std::max(0.0, 1.0 - t / tb);
    // m(x) = kCase + f (kMa + (kMf - kMa) (x + 5) / 10) on [-5, 5]; int x^j of (x + 5)/10.
    const double slope = f * (kMf - kMa) / L;
    const double m0 = kCase + f * kMa + slope * 5.0;  // the line mass as a + slope x
    const double mass = m0 * L + p.mass;
    const double first = slope * (2.0 * 125.0 / 3.0) + p.mass * p.x;
    const double second = m0 * (2.0 * 125.0 / 3.0) + p.mass * p.x * p.x + p.inertia;
    const auto mm = body.mass_moments(t);
    EXPECT_NEAR(mm.mass, mass, 1e-13 * mass) << t;
    EXPECT_NEAR(mm.first, first, 1e-13 * mass * L) << t;
    EXPECT_NEAR(mm.second, second, 1e-13 * second) << t;
    const auto quad = body.mass_moments(t, 5);
    EXPECT_NEAR(mm.first, quad.first, 1e-13 * mass * L) << t;
    EXPECT_NEAR(mm.second, quad.second, 1e-13 * second) << t;
  }
}
