// The gas's Coriolis term 2 m_F v y_xt and follower end loads in the lateral field, against
// closed forms derived in docs/flow_terms.md (section numbers below are that document's).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <complex>
#include <cstdio>
#include <cmath>
#include <memory>
#include <vector>

#include "dynamics/integrators/generalized_alpha.h"
#include "dynamics/lateral_system.h"
#include "dynamics/rocket_loads.h"
#include "fem/gyroscopic_matrix.h"
#include "fluid/pressure_history.h"
#include "numerics/gauss_legendre.h"

using namespace vmbeam;

namespace {

// The paper's body and nozzle (Sec. 5.3), k_N of (4.17).
constexpr double L = 100.0, E = 30e6, A_C = 7.53, A_F = 36.4, A_T = 18.2, k_N = 0.236;
constexpr double I = 92.79, m0 = 0.011, burn_rate = 0.004;
constexpr int nq = 5;

fem::Body paper_body(int elements, double m = m0, double rate = burn_rate) {
  return fem::Body(fem::make_mesh({{L, elements, 1.0}}), {{E, A_C, I, 0.0}},
                   {std::make_shared<fem::UniformGrain>(m, rate)}, {});
}

fluid::FlowModel paper_flow(bool gas_coriolis, double p = 2000.0) {
  fluid::FlowModel flow;
  flow.pressure = std::make_shared<fluid::ConstantPressure>(p);
  flow.nozzle = {A_F, A_T};
  flow.thrust_model = fluid::NozzleCoefficient{k_N};
  flow.distributed.coriolis = gas_coriolis;
  return flow;
}

Eigen::MatrixXd dense(const fem::SparseMatrix& A) { return Eigen::MatrixXd(A); }

// M, C, K frozen at one time, declared non-symmetric (LU backends): the energy identities of
// average-acceleration Newmark hold exactly only for constant matrices.
class FrozenSystem final : public dyn::SecondOrderSystem {
 public:
  FrozenSystem(fem::SparseMatrix M, fem::SparseMatrix C, fem::SparseMatrix K)
      : M_(std::move(M)), C_(std::move(C)), K_(std::move(K)), f_(Eigen::VectorXd::Zero(M_.rows())) {}
  Eigen::Index size() const override { return M_.rows(); }
  void update(double) override {}
  const dyn::SparseMatrix& mass() const override { return M_; }
  const dyn::SparseMatrix& damping() const override { return C_; }
  const dyn::SparseMatrix& stiffness() const override { return K_; }
  const Eigen::VectorXd& force() const override { return f_; }
  bool symmetric() const override { return false; }
  double highest_frequency() const override { return 1e9; }

 private:
  fem::SparseMatrix M_, C_, K_;
  Eigen::VectorXd f_;
};

// The lateral system of the paper deck with the Coriolis term, updated at t = 0.
struct CoriolisCase {
  fem::Body body;
  dyn::RocketLoads loads;
  dyn::LateralSystem lateral;
  explicit CoriolisCase(int elements, bool on = true, dyn::LateralForceModel model = {false, false, false},
                        double p = 2000.0)
      : body(paper_body(elements)),
        loads(body, paper_flow(on, p)),
        lateral(body, fem::MassScheme::consistent, nq, loads, model, false) {
    lateral.update(0.0);
  }
};

// The consistent mass of a unit line density on the same mesh.
fem::SparseMatrix unit_mass(int elements) {
  const fem::Body unit = paper_body(elements, 1.0, 0.0);
  fem::StructuralMatrices sm(unit, fem::Field::lateral, fem::MassScheme::consistent, nq);
  fem::SparseMatrix M = sm.assembler().zero_matrix();
  sm.fill_mass(0.0, M);
  return M;
}

}  // namespace

// Sec. 2: int_0^h c(x) N_i N_j' dx for c linear from c0 to c1, integrated by hand (exact
// polynomials; rows are the test functions, columns the slopes). The 4-point rule is exact
// for this degree-6 integrand; 3 points are not (the check that the tolerance bites).
TEST(SlopeRateMatrix, ElementMatchesHandIntegrationForLinearCoefficient) {
  const double h = 2.5, c0 = -0.8, c1 = -0.3;
  Eigen::Matrix4d exact;
  exact << -(22 * c0 + 13 * c1) / 70, h * (23 * c0 - 2 * c1) / 210, (22 * c0 + 13 * c1) / 70, -h * (31 * c0 + 11 * c1) / 420,
      -h * (4 * c0 + 3 * c1) / 70, h * h * (c0 - c1) / 210, h * (4 * c0 + 3 * c1) / 70, -h * h * (5 * c0 + 2 * c1) / 420,
      -(13 * c0 + 22 * c1) / 70, -h * (11 * c0 + 31 * c1) / 420, (13 * c0 + 22 * c1) / 70, -h * (2 * c0 - 23 * c1) / 210,
      h * (3 * c0 + 4 * c1) / 70, h * h * (2 * c0 + 5 * c1) / 420, -h * (3 * c0 + 4 * c1) / 70, h * h * (c0 - c1) / 210;
  for (int n : {4, 5, 7}) {
    const numerics::GaussRule& rule = numerics::gauss_legendre(n);
    std::vector<double> c(n);
    for (int q = 0; q < n; ++q) c[q] = c0 + (c1 - c0) * 0.5 * (1.0 + rule.points[q]);
    const Eigen::Matrix4d got = fem::beam_slope_rate(rule, c.data(), h);
    EXPECT_LT((got - exact).cwiseAbs().maxCoeff(), 1e-15 * exact.cwiseAbs().maxCoeff() * 10) << n << " points";
  }
}

// The assembled matrix on the paper mesh with c = 2 m_F v = -2 Mdot(x), linear for the uniform
// burn (4.1): each element block is the hand integral above with the end values of c.
TEST(SlopeRateMatrix, AssembledLateralCoriolisIsTheHandMatrixElementByElement) {
  const int n = 8;
  const CoriolisCase s(n);
  const Eigen::MatrixXd C = dense(s.lateral.damping());
  const double Mdot_N = burn_rate * L, h = L / n;
  Eigen::MatrixXd expected = Eigen::MatrixXd::Zero(C.rows(), C.cols());
  for (int e = 0; e < n; ++e) {
    const double xa = -0.5 * L + e * h, xb = xa + h;
    const double c0 = -2.0 * Mdot_N * (0.5 * L - xa) / L, c1 = -2.0 * Mdot_N * (0.5 * L - xb) / L;
    Eigen::Matrix4d k;
    k << -(22 * c0 + 13 * c1) / 70, h * (23 * c0 - 2 * c1) / 210, (22 * c0 + 13 * c1) / 70, -h * (31 * c0 + 11 * c1) / 420,
        -h * (4 * c0 + 3 * c1) / 70, h * h * (c0 - c1) / 210, h * (4 * c0 + 3 * c1) / 70, -h * h * (5 * c0 + 2 * c1) / 420,
        -(13 * c0 + 22 * c1) / 70, -h * (11 * c0 + 31 * c1) / 420, (13 * c0 + 22 * c1) / 70, -h * (2 * c0 - 23 * c1) / 210,
        h * (3 * c0 + 4 * c1) / 70, h * h * (2 * c0 + 5 * c1) / 420, -h * (3 * c0 + 4 * c1) / 70, h * h * (c0 - c1) / 210;
    expected.block<4, 4>(2 * e, 2 * e) += k;
  }
  EXPECT_LT((C - expected).cwiseAbs().maxCoeff(), 1e-13 * expected.cwiseAbs().maxCoeff());
  EXPECT_FALSE(s.lateral.symmetric());
  EXPECT_TRUE(s.lateral.has_damping());
}

// Sec. 3: C + C^T = 2 [G N N^T] - 2 int G' N N^T dx with G = m_F v = -Mdot(x): the nozzle-end
// term 2 Mdot_N e_y0 e_y0^T (the closed end carries no flow) and the burning gas's
// -2 r M_1 (r = Mdot_N / L, M_1 the unit-density mass). And on the rigid motions, the
// paper's jet damping (3.4): the force int 2 Mdot theta' dx = Mdot_N L theta' and the moment
// about the centre -int 2 Mdot x theta' dx = Mdot_N L^2 / 6 theta'.
TEST(LateralCoriolis, SymmetricPartIsTheJetDampingWithItsNozzleTerm) {
  const int n = 20;
  const CoriolisCase s(n);
  const Eigen::MatrixXd C = dense(s.lateral.damping());
  const double Mdot_N = burn_rate * L, r = burn_rate;
  Eigen::MatrixXd sym = -r * dense(unit_mass(n));
  sym(0, 0) += Mdot_N;
  EXPECT_LT((0.5 * (C + C.transpose()) - sym).cwiseAbs().maxCoeff(), 1e-13 * Mdot_N);
  const fem::RigidBasis& rb = s.lateral.rigid();
  const Eigen::VectorXd e = rb.vectors.col(0), rot = rb.vectors.col(1);
  EXPECT_NEAR(e.dot(C * rot), -Mdot_N * L, 1e-12 * Mdot_N * L);
  EXPECT_NEAR(rot.dot(C * rot), Mdot_N * L * L / 6.0, 1e-12 * Mdot_N * L * L);
  EXPECT_NEAR(rot.dot(C * e), 0.0, 1e-12 * Mdot_N * L);
  EXPECT_NEAR(e.dot(C * e), 0.0, 1e-12 * Mdot_N);
}

// Sec. 4: average-acceleration Newmark on M a + C_skew v + K u = 0 conserves
// E = (v'Mv + u'Ku)/2 exactly (the step's energy change is -(dt/4) w' C w, w = v_n + v_n+1,
// zero for a skew C): constant to round-off over 2000 steps, through the banded LU backend.
TEST(LateralCoriolis, SkewPartConservesEnergyUnderAverageAcceleration) {
  const int n = 20;
  const CoriolisCase s(n);
  const fem::SparseMatrix C = s.lateral.damping();
  const fem::SparseMatrix Ct = C.transpose();
  fem::SparseMatrix skew = C;  // same pattern, values (C - C^T)/2
  const Eigen::MatrixXd Cd = dense(C);
  for (int j = 0; j < skew.outerSize(); ++j)
    for (fem::SparseMatrix::InnerIterator it(skew, j); it; ++it) it.valueRef() = 0.5 * (Cd(it.row(), it.col()) - Cd(it.col(), it.row()));
  ASSERT_GT(Eigen::MatrixXd(skew).cwiseAbs().maxCoeff(), 0.1 * burn_rate * L);  // the term is there
  FrozenSystem sys(s.lateral.mass(), skew, s.lateral.stiffness());
  dyn::GeneralizedAlpha integ(sys, dyn::AlphaCoefficients::newmark());
  Eigen::VectorXd u0 = Eigen::VectorXd::Zero(sys.size()), v0 = Eigen::VectorXd::Zero(sys.size());
  for (int i = 0; i < sys.size(); i += 2) {
    const double x = -0.5 * L + (i / 2) * L / n;
    u0[i] = 0.01 * std::cos(3.0 * x / L);
    v0[i] = 5.0 * std::sin(7.0 * x / L);
  }
  integ.initialize(0.0, u0, v0);
  auto energy = [&] {
    return 0.5 * (integ.v().dot(sys.mass() * integ.v()) + integ.u().dot(sys.stiffness() * integ.u()));
  };
  const double E0 = energy();
  double t = 0.0, worst = 0.0;
  for (int k = 0; k < 2000; ++k) {
    integ.step(t, 2e-5);
    worst = std::max(worst, std::abs(energy() - E0));
  }
  EXPECT_LT(worst, 1e-11 * E0);
  EXPECT_EQ(integ.solver_stats().backend, dyn::SolverBackend::banded_lu);
}

// Sec. 4: with the whole C the step removes -(dt/4) w' C_sym w, and the derivation gives
// w' C_sym w = Mdot_N w_y(-L/2)^2 - r int w^2 dx: the jet carries lateral momentum out at the
// nozzle, the burning gas enters at the bore's lateral velocity. Checked step by step against
// that formula, evaluated from the nozzle node and the unit-density mass alone.
TEST(LateralCoriolis, JetDampingRemovesEnergyAtTheDerivedRate) {
  const int n = 20;
  const CoriolisCase s(n);
  const Eigen::MatrixXd M1 = dense(unit_mass(n));
  const double Mdot_N = burn_rate * L, r = burn_rate, dt = 2e-5;
  FrozenSystem sys(s.lateral.mass(), s.lateral.damping(), s.lateral.stiffness());
  dyn::GeneralizedAlpha integ(sys, dyn::AlphaCoefficients::newmark());
  Eigen::VectorXd u0 = Eigen::VectorXd::Zero(sys.size()), v0 = Eigen::VectorXd::Zero(sys.size());
  for (int i = 0; i < sys.size(); i += 2) {
    const double x = -0.5 * L + (i / 2) * L / n;
    u0[i] = 0.01 * std::cos(3.0 * x / L);
    v0[i] = 5.0 * std::sin(7.0 * x / L) + 2.0;
  }
  integ.initialize(0.0, u0, v0);
  auto energy = [&] {
    return 0.5 * (integ.v().dot(sys.mass() * integ.v()) + integ.u().dot(sys.stiffness() * integ.u()));
  };
  const double E0 = energy();
  double t = 0.0, E_prev = E0, worst = 0.0, removed = 0.0;
  Eigen::VectorXd v_prev = integ.v();
  for (int k = 0; k < 500; ++k) {
    integ.step(t, dt);
    const Eigen::VectorXd w = v_prev + integ.v();
    const double expected = -0.25 * dt * (Mdot_N * w[0] * w[0] - r * w.dot(M1 * w));
    const double E = energy();
    worst = std::max(worst, std::abs((E - E_prev) - expected));
    removed += expected;
    E_prev = E;
    v_prev = integ.v();
  }
  std::printf("E0 = %.6e, removed %.6e over 500 steps, worst step mismatch %.3e\n", E0, removed, worst);
  EXPECT_LT(removed, 0.0);  // the nozzle term dominates: energy leaves
  // Per step the formula holds to the round-off of E itself; over the run the removed energy
  // is matched to 1e-6 of itself.
  EXPECT_LT(worst, 1e-12 * E0);
  EXPECT_NEAR(E_prev - E0, removed, 1e-6 * std::abs(removed));
}

// Sec. 4, a known result: to first order in the flow, every bending mode phi_k of the uniform
// free-free body decays at sigma_k = phi_k' C_sym phi_k / 2 (phi_k' M phi_k = 1) =
// (Mdot_N / 2)(phi_k(-L/2)^2 - (1/L) int phi_k^2 dx) = (Mdot_N / 2)(4 - 1)/(m L) = 3 Mdot_N / (2 M)
// (free-free beam modes have phi(end)^2 = 4 / (m L)), independent of k; the skew part shifts
// the frequency only at second order. Checked on the dense state-space eigen-solve of the
// discretization (K = K_EI: no chamber pressure, the coefficient needs only Mdot), converging
// with the mesh at the order of the Hermite end values.
TEST(LateralCoriolis, BendingModesDecayAtThreeHalvesOfTheMassFlowOverTheMass) {
  const double sigma = 1.5 * burn_rate * L / (m0 * L);
  std::vector<double> worst_by_mesh;
  for (int n : {10, 20, 40}) {
    const CoriolisCase s(n, true, {false, false, false}, 0.0);
    const Eigen::MatrixXd M = dense(s.lateral.mass()), C = dense(s.lateral.damping()), K = dense(s.lateral.stiffness());
    const Eigen::Index N = M.rows();
    // In the undamped modal coordinates (the full basis, no truncation) and the state
    // (Omega eta, eta'), the state matrix [[0, Omega], [-Omega, -V' C V]] has the norm
    // omega_max rather than omega_max^2, so the dense solve resolves sigma to round-off.
    const Eigen::LLT<Eigen::MatrixXd> llt(M);
    Eigen::MatrixXd Kt = llt.matrixL().solve(K);
    Kt = llt.matrixL().solve(Kt.transpose()).transpose();
    Eigen::MatrixXd Ct = llt.matrixL().solve(C);
    Ct = llt.matrixL().solve(Ct.transpose()).transpose();
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> modes(0.5 * (Kt + Kt.transpose()));
    const Eigen::MatrixXd& V = modes.eigenvectors();
    const Eigen::VectorXd omega = modes.eigenvalues().cwiseMax(0.0).cwiseSqrt();
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(2 * N, 2 * N);
    A.topRightCorner(N, N) = omega.asDiagonal();
    A.bottomLeftCorner(N, N) = -Eigen::MatrixXd(omega.asDiagonal());
    A.bottomRightCorner(N, N) = -V.transpose() * Ct * V;
    const Eigen::EigenSolver<Eigen::MatrixXd> es(A, false);
    std::vector<std::complex<double>> lam(es.eigenvalues().begin(), es.eigenvalues().end());
    std::sort(lam.begin(), lam.end(), [](auto a, auto b) { return std::abs(a.imag()) < std::abs(b.imag()); });
    // The four lowest: the rigid block (real: zeros and the rotation rate's -2 Mdot / M,
    // checked exactly on r^T C r above); then the first three bending pairs, +-i omega_k - sigma.
    double worst = 0.0;
    for (int k = 0; k < 3; ++k) {
      const auto l = lam[4 + 2 * k];
      ASSERT_GT(std::abs(l.imag()), 100.0);
      worst = std::max(worst, std::abs(-l.real() - sigma) / sigma);
    }
    worst_by_mesh.push_back(worst);
    std::printf("%d elements: worst |sigma_k / sigma - 1| = %.3e\n", n, worst);
  }
  // Measured 4.8e-3, 3.3e-4, 2.1e-5: the Hermite end values converge at order 4; the
  // second-order terms of the flow ((sigma / omega)^2 ~ 1e-6) lie below the finest mesh's error.
  EXPECT_LT(worst_by_mesh.back(), 1e-4);
  for (int k = 0; k + 1 < 3; ++k) EXPECT_GT(std::log2(worst_by_mesh[k] / worst_by_mesh[k + 1]), 3.5) << k;
}

// Off by default: the same deck without the term has C = 0 and stays symmetric (Cholesky).
TEST(LateralCoriolis, OffLeavesTheSymmetricSystemUnchanged) {
  const CoriolisCase s(10, false);
  EXPECT_TRUE(s.lateral.symmetric());
  EXPECT_FALSE(s.lateral.has_damping());
  EXPECT_EQ(dense(s.lateral.damping()).cwiseAbs().maxCoeff(), 0.0);
}

// Sec. 5-6: follower end loads add K_F = -[P N N'^T] at the ends: -F_f at (y, theta) of the
// forward node and +F_a at the nozzle node. On the rigid rotation about the centre of mass
// r^T (K_G + K_F) r = int P dx - [P x] = 0 for the quasi-static P (it is L (F_a + F_f) / 2
// axis-fixed), and (K_G + K_F) r = -(T / M) M e: the rotation maps onto the translation (the
// turned thrust accelerates the body sideways), a defective double zero.
TEST(FollowerEndLoads, AddTheEndLoadStiffnessAndMakeTheRotationAZeroMode) {
  const int n = 20;
  const double F_f = 2000.0 * A_F, F_a = k_N * 2000.0 * A_F * (1.0 - A_T / A_F), T = F_f - F_a, Mtot = m0 * L;
  const CoriolisCase fixed(n, false, {false, false, false});
  const CoriolisCase follower(n, false, {false, false, true});
  EXPECT_TRUE(fixed.lateral.symmetric());
  EXPECT_FALSE(follower.lateral.symmetric());
  const Eigen::MatrixXd KF = dense(follower.lateral.stiffness()) - dense(fixed.lateral.stiffness());
  const Eigen::Index N = KF.rows();
  Eigen::MatrixXd expected = Eigen::MatrixXd::Zero(N, N);
  expected(N - 2, N - 1) = -F_f;
  expected(0, 1) = F_a;
  EXPECT_LT((KF - expected).cwiseAbs().maxCoeff(), 1e-9 * F_f);
  const Eigen::VectorXd e = fixed.lateral.rigid().vectors.col(0), rot = fixed.lateral.rigid().vectors.col(1);
  const Eigen::MatrixXd Kfix = dense(fixed.lateral.stiffness()), Kfol = dense(follower.lateral.stiffness());
  EXPECT_NEAR(rot.dot(Kfix * rot), L * (F_a + F_f) / 2.0, 1e-10 * L * F_f);
  EXPECT_NEAR(rot.dot(Kfol * rot), 0.0, 1e-10 * L * F_f);
  const Eigen::VectorXd Me = follower.lateral.mass() * e;
  EXPECT_LT((Kfol * rot + (T / Mtot) * Me).cwiseAbs().maxCoeff(), 1e-9 * F_f);
}
