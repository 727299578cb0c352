// The output row's energies and rigid coordinates (FieldSystem::strain_energy,
// elastic_kinetic_energy) against the elastic parts formed explicitly with dense matrices.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "dynamics/axial_system.h"
#include "dynamics/lateral_system.h"
#include "fem/tapered_grain.h"
#include "fem/grain.h"
#include "tests/support/paper_flow.h"

using namespace vmbeam;

namespace {

constexpr double kL = 100.0;

// The paper's case section with a case mass and a grain tapering 0.015 -> 0.009 lb s^2/in^2
// aft to forward whose ends burn out at 0.05 and 0.08 s: the mass is not separable in time
// (a burnout front), so M(t) is refilled from the Gauss points, not scaled.
fem::Body taper_body(int elements) {
  fem::Section s{30e6, 7.53, 10.48, 0.002};
  return fem::Body(fem::make_mesh({{kL, elements, 1.0}}), {s},
                   {std::make_shared<fem::TaperedGrain>(-0.5 * kL, 0.5 * kL, 0.015, 0.009, 0.05, 0.08)}, {});
}

// The paper's uniform body (Sec. 5.3): M(t) = a(t) M_1, the scaled path.
fem::Body uniform_body(int elements) {
  fem::Section s{30e6, 7.53, 92.79, 0.0};
  return fem::Body(fem::make_mesh({{kL, elements, 1.0}}), {s},
                   {std::make_shared<fem::UniformGrain>(0.011, 0.004)}, {});
}

struct Reference {
  Eigen::VectorXd c, elastic;
  double kinetic = 0.0, strain = 0.0;
};

// The elastic part w - R c with c = (R' M R)^{-1} R' M w from dense matrices, and the two
// energies 1/2 w_e' M w_e and 1/2 w_e' K w_e.
Reference reference(const dyn::FieldSystem& s, const Eigen::VectorXd& w) {
  const Eigen::MatrixXd M(s.mass()), K(s.stiffness());
  const Eigen::MatrixXd& R = s.rigid().vectors;
  Reference r;
  r.c = (R.transpose() * M * R).ldlt().solve(R.transpose() * M * w);
  r.elastic = w - R * r.c;
  r.kinetic = 0.5 * r.elastic.dot(M * r.elastic);
  r.strain = 0.5 * r.elastic.dot(K * r.elastic);
  return r;
}

// A smooth elastic-looking field plus `rigid` times the rigid motions.
Eigen::VectorXd field(const dyn::FieldSystem& s, double rigid) {
  const Eigen::Index n = s.size();
  Eigen::VectorXd w(n);
  for (Eigen::Index i = 0; i < n; ++i) w[i] = 1e-3 * std::sin(0.37 * i + 0.2) + 4e-4 * std::cos(1.3 * i);
  const Eigen::MatrixXd& R = s.rigid().vectors;
  for (Eigen::Index k = 0; k < R.cols(); ++k) w += rigid * (k + 1.0) * 1e-3 * R.col(k) / R.col(k).cwiseAbs().maxCoeff();
  return w;
}

// Both fields of `body` at t with the lateral K_G of a non-uniform axial force: the rigid
// rotation is then not in K's null space, so the strain energy needs the elastic part.
void check_body(const fem::Body& body, double t, dyn::LateralForceModel model) {
  const dyn::RocketLoads loads(body, test::paper_flow());
  dyn::AxialSystem axial(body, fem::MassScheme::consistent, 5, loads, false);
  dyn::LateralSystem lateral(body, fem::MassScheme::consistent, 5, loads, model, false);
  Eigen::VectorXd u_axial(axial.size());
  for (Eigen::Index i = 0; i < u_axial.size(); ++i) {
    const double x = body.mesh().x[i];
    u_axial[i] = 2e-3 * x + 1e-5 * x * x;  // P = EA u_x varies along the body
  }
  lateral.couple(axial, u_axial);
  axial.update(t);
  lateral.update(t);
  ASSERT_EQ(lateral.symmetric(), !model.follower_end_loads);
  for (const dyn::FieldSystem* s : {static_cast<const dyn::FieldSystem*>(&axial), static_cast<const dyn::FieldSystem*>(&lateral)}) {
    // rigid = 0: mostly elastic (the identity path); 1e3: the rigid part carries about 1e6
    // times the elastic energy (the explicit path).
    for (double rigid : {0.0, 0.5, 1e3}) {
      const Eigen::VectorXd w = field(*s, rigid);
      const Reference r = reference(*s, w);
      Eigen::VectorXd c(s->rigid().vectors.cols()), elastic(s->size());
      const double kinetic = s->elastic_kinetic_energy(w, c);
      // The dense reference itself loses digits to the rigid part: its w_e carries an error
      // of about eps |R c|, so the tolerance grows with the ratio |R c| / |w_e| (1 to 1e3).
      const double ratio = std::max(1.0, (w - r.elastic).norm() / r.elastic.norm());
      EXPECT_NEAR(kinetic, r.kinetic, 1e-13 * ratio * r.kinetic) << s->size() << " rigid " << rigid;
      EXPECT_NEAR((c - r.c).norm(), 0.0, 1e-13 * r.c.norm() + 1e-300) << s->size() << " rigid " << rigid;
      s->remove_rigid(w, elastic, c);
      EXPECT_NEAR((elastic - r.elastic).norm(), 0.0, 1e-13 * ratio * r.elastic.norm()) << s->size();
      EXPECT_NEAR(s->strain_energy(elastic), r.strain, 1e-13 * ratio * std::abs(r.strain)) << s->size() << " rigid " << rigid;
    }
  }
  // The axial strain energy from the element forces of the field itself (rigid part and all)
  // against the dense form of its elastic part.
  for (double rigid : {0.0, 1e3}) {
    const Eigen::VectorXd w = field(axial, rigid);
    const Reference r = reference(axial, w);
    std::vector<double> P;
    axial.element_forces(w, P);
    const double ratio = std::max(1.0, (w - r.elastic).norm() / r.elastic.norm());
    EXPECT_NEAR(axial.strain_energy(w, P), r.strain, 1e-13 * ratio * r.strain) << "rigid " << rigid;
  }
  // A field exactly at rest: zero energies and rigid coordinates.
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(lateral.size());
  Eigen::VectorXd c0 = Eigen::VectorXd::Ones(lateral.rigid().vectors.cols());
  EXPECT_EQ(lateral.elastic_kinetic_energy(zero, c0), 0.0);
  EXPECT_EQ(c0.norm(), 0.0);
  EXPECT_EQ(lateral.strain_energy(zero), 0.0);
  // Without its rigid part removed the lateral field's form differs: K_G(P) stiffens the
  // rigid rotation (DESIGN: the pseudo-mode), so the energy must be the elastic part's.
  const Eigen::VectorXd w = field(lateral, 1e3);
  const Reference r = reference(lateral, w);
  EXPECT_GT(std::abs(lateral.strain_energy(w) - r.strain), 1e-3 * r.strain);
}

}  // namespace

TEST(OutputRow, EnergiesOfANonSeparableGrainAgainstDenseElasticParts) {
  check_body(taper_body(37), 0.03, {});
}

TEST(OutputRow, EnergiesOfTheScaledUniformMassAgainstDenseElasticParts) {
  check_body(uniform_body(40), 0.1, {});
}

// Follower end loads make K non-symmetric: the strain energy takes the full form.
TEST(OutputRow, EnergiesWithANonSymmetricStiffness) {
  dyn::LateralForceModel model;
  model.follower_end_loads = true;
  check_body(taper_body(24), 0.02, model);
}
