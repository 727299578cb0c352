#include "dynamics/axial_system.h"

#include <algorithm>
#include <cmath>

namespace vmbeam::dyn {

AxialSystem::AxialSystem(const fem::Body& body, fem::MassScheme scheme, int quadrature_points,
                         const RocketLoads& loads, bool mass_rate_term,
                         std::shared_ptr<fem::LineMassSampler> line_mass)
    : FieldSystem(body, fem::Field::axial, scheme, quadrature_points, mass_rate_term, std::move(line_mass)),
      loads_(loads),
      f_ext_(Eigen::VectorXd::Zero(size())),
      aft_(0),
      fwd_(body.mesh().node_count() - 1) {
  K_ = sm_.stiffness();
  x_nodes_ = Eigen::Map<const Eigen::VectorXd>(body.mesh().x.data(), body.mesh().node_count());
  f_spin_ = Eigen::VectorXd::Zero(size());
  const fem::Mesh& mesh = body.mesh();
  for (int e = 0; e < mesh.element_count(); ++e) {
    stiffness_.push_back(body.element_section(e).EA() / mesh.element_length(e));
    n0_.push_back(mesh.elements[e].n0);
    n1_.push_back(mesh.elements[e].n1);
  }
}

void AxialSystem::update(double t) {
  update_mass(t);
  load_ = loads_.at(t);
  // The natural boundary conditions EA u_x(+L/2) = F_f, EA u_x(-L/2) = F_a enter as nodal
  // forces (DESIGN sign note: the body is in tension at both ends).
  f_ext_[fwd_] = load_.ends.forward;
  f_ext_[aft_] = -load_.ends.nozzle;
  if (rate2_ != 0.0) {
    // M x is the consistent load of the line density m x (exact for the linear bar), point
    // masses included; the relief takes its mean out, leaving m theta'^2 (x - x_cm).
    f_spin_.noalias() = mass() * x_nodes_;
    f_spin_ *= rate2_;
    f_spin_ += f_ext_;
    set_relieved_force(f_spin_);
  } else {
    set_relieved_force(f_ext_);
  }
  total_mass_ = rigid_gram()(0, 0);
}

std::pair<double, double> AxialSystem::peak_end_force(double t_end) const {
  double F = 0.0, t_peak = 0.0;
  for (int k = 0; k <= 256; ++k) {
    const double t = t_end * k / 256.0;
    const LoadState s = loads_.at(t);
    const double f = std::max(std::abs(s.ends.forward), std::abs(s.ends.nozzle));
    if (f > F) {
      F = f;
      t_peak = t;
    }
  }
  return {F, t_peak};
}

void AxialSystem::element_forces(const Eigen::VectorXd& u, std::vector<double>& P) const {
  // EA / h precomputed: one multiply per element (the strain of a linear bar is constant).
  P.resize(stiffness_.size());
  const double* k = stiffness_.data();
  for (std::size_t e = 0; e < stiffness_.size(); ++e) P[e] = k[e] * (u[n1_[e]] - u[n0_[e]]);
}

double AxialSystem::strain_energy(const Eigen::VectorXd& u, const std::vector<double>& P) const {
  // K = sum_e (EA/h)_e [1 -1; -1 1] of the linear bars, so u' K u = sum_e P_e (u_n1 - u_n0).
  double sum = 0.0;
  for (std::size_t e = 0; e < P.size(); ++e) sum += P[e] * (u[n1_[e]] - u[n0_[e]]);
  return 0.5 * sum;
}

}  // namespace vmbeam::dyn
