#include "fem/assembler.h"

#include <algorithm>
#include <stdexcept>

namespace vmbeam::fem {

Assembler::Assembler(const Mesh& mesh, Field field)
    : field_(field), n_(mesh.node_count() * dofs_per_node(field)) {
  const int dpn = dofs_per_node(field);
  const int nd = element_dofs();
  dofs_.resize(static_cast<std::size_t>(mesh.element_count()) * nd);
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(static_cast<std::size_t>(mesh.element_count()) * nd * nd);
  for (int e = 0; e < mesh.element_count(); ++e) {
    const int nodes[2] = {mesh.elements[e].n0, mesh.elements[e].n1};
    for (int k = 0; k < 2; ++k)
      for (int c = 0; c < dpn; ++c) dofs_[e * nd + k * dpn + c] = nodes[k] * dpn + c;
    for (int b = 0; b < nd; ++b)
      for (int a = 0; a < nd; ++a) triplets.emplace_back(dof(e, a), dof(e, b), 0.0);
  }
  pattern_.resize(n_, n_);
  pattern_.setFromTriplets(triplets.begin(), triplets.end());
  pattern_.makeCompressed();

  positions_.resize(static_cast<std::size_t>(mesh.element_count()) * nd * nd);
  const int* outer = pattern_.outerIndexPtr();
  const int* inner = pattern_.innerIndexPtr();
  for (int e = 0; e < mesh.element_count(); ++e) {
    for (int b = 0; b < nd; ++b) {
      const int col = dof(e, b);
      for (int a = 0; a < nd; ++a) {
        const int row = dof(e, a);
        const int* first = inner + outer[col];
        const int* last = inner + outer[col + 1];
        const int* it = std::lower_bound(first, last, row);
        if (it == last || *it != row) throw std::logic_error("assembler: entry not in pattern");
        positions_[(static_cast<std::size_t>(e) * nd + b) * nd + a] =
            static_cast<int>(it - inner);
      }
    }
  }
  contiguous_ = true;
  starts_.resize(static_cast<std::size_t>(mesh.element_count()) * nd);
  for (std::size_t eb = 0; eb < starts_.size(); ++eb) {
    const int* pos = &positions_[eb * nd];
    starts_[eb] = pos[0];
    for (int a = 1; a < nd; ++a) contiguous_ = contiguous_ && pos[a] == pos[0] + a;
  }
  if (!contiguous_) starts_.clear();
}

void Assembler::clear(SparseMatrix& A) {
  std::fill(A.valuePtr(), A.valuePtr() + A.nonZeros(), 0.0);
}

}  // namespace vmbeam::fem
