#include "euler/symmetry.hpp"

#include <cmath>

#include "fem/p1_geometry.hpp"

namespace dela::euler {

std::vector<double> symmetry_normals(const EulerModel& m) {
  const auto& mesh = m.mesh();
  const int d = m.dim();
  std::vector<double> nf;
  fem::face_normals(mesh, m.graph(), mesh.x, nf);
  std::vector<double> n(std::size_t(m.graph().num_dofs * d), 0.0);
  for (std::size_t f = 0; f < mesh.num_faces(); ++f) {
    const auto it = m.setup().boundary.find(mesh.groups[std::size_t(mesh.face_group[f])]);
    if (it == m.setup().boundary.end() || it->second != "symmetry") continue;
    const int* fn = mesh.face(f);
    for (int k = 0; k < d; ++k)
      for (int r = 0; r < d; ++r) n[std::size_t(mesh.dof[std::size_t(fn[k])] * d + r)] += nf[f * std::size_t(d) + std::size_t(r)];
  }
  for (std::size_t i = 0; i < std::size_t(m.graph().num_dofs); ++i) {
    double s = 0.0;
    for (int r = 0; r < d; ++r) s += n[i * std::size_t(d) + std::size_t(r)] * n[i * std::size_t(d) + std::size_t(r)];
    for (int r = 0; r < d && s > 0; ++r) n[i * std::size_t(d) + std::size_t(r)] /= std::sqrt(s);
  }
  return n;
}

void remove_normal_momentum(const BlockHandle& b, const std::vector<double>& nhat, std::span<double> f) {
  const std::size_t d = b.components - 2;
  for (std::size_t i = 0; i < b.count; ++i) {
    const double* n = &nhat[i * d];
    double fn = 0.0;
    for (std::size_t r = 0; r < d; ++r) fn += f[b.index(i, 1 + r)] * n[r];
    for (std::size_t r = 0; r < d; ++r) f[b.index(i, 1 + r)] -= fn * n[r];
  }
}

}  // namespace dela::euler
