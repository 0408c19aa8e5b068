// SurfaceMap: the two projections of surface_map.hpp (brute force over candidates, once).
#include "coupled/surface_map.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <sstream>
#include <stdexcept>

#include "plate_fe/surface.hpp"

namespace dela::coupled {

namespace {

Eigen::Vector3d closest_on_segment(const Eigen::Vector3d& q, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double t = std::clamp((q - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return a + t * ab;
}

std::string fmt_point(const Eigen::Vector3d& x) {
  std::ostringstream o;
  o.precision(6);
  o << "(" << x.x() << ", " << x.y() << ", " << x.z() << ")";
  return o.str();
}

Eigen::Vector3d node_x(const fem::SimplexMesh& m, int n) {
  return {m.x[3 * std::size_t(n)], m.x[3 * std::size_t(n) + 1], m.x[3 * std::size_t(n) + 2]};
}

}  // namespace

Projection project_on_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& n, const Eigen::Vector3d& a,
                               const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  Eigen::Matrix3d M;
  M.col(0) = b - a, M.col(1) = c - a, M.col(2) = n;
  const Eigen::Vector3d s = M.partialPivLu().solve(p - a);
  Projection r;
  r.lambda = s(2);
  r.A = {1 - s(0) - s(1), s(0), s(1)};
  if (r.A[0] >= 0 && r.A[1] >= 0 && r.A[2] >= 0) return r;
  // Outside: the nearest point of the triangle to q = p - lambda n (in the plane).
  const Eigen::Vector3d q = p - r.lambda * n;
  Eigen::Vector3d best = closest_on_segment(q, a, b);
  for (const auto& cand : {closest_on_segment(q, b, c), closest_on_segment(q, c, a)})
    if ((cand - q).norm() < (best - q).norm()) best = cand;
  r.miss = (best - q).norm();
  const Eigen::Vector3d sb = M.partialPivLu().solve(best - a);
  r.A = {std::max(0.0, 1 - sb(0) - sb(1)), std::max(0.0, sb(0)), std::max(0.0, sb(1))};
  const double sum = r.A[0] + r.A[1] + r.A[2];
  for (double& x : r.A) x /= sum;
  return r;
}

SurfaceMap::SurfaceMap(const fem::SimplexMesh& fluid, const plate::PlateStructure& s, const SurfaceMapSpec& spec) {
  if (fluid.dim != 3) throw std::invalid_argument("surface map: the fluid mesh must be 3-D");
  const auto& rule = plate::pressure_rule();
  ng_ = rule.size();
  const std::size_t ne = s.mesh().num_elements();

  // Faces of each side, and the set of wall nodes.
  std::array<std::vector<int>, 2> side_faces;
  std::set<int> wall;
  for (int side = 0; side < 2; ++side) {
    const auto& groups = side == 0 ? spec.upper_groups : spec.lower_groups;
    for (const auto& g : groups) {
      const int gi = fluid.group_index(g);
      if (gi < 0) throw std::invalid_argument("surface map: wall group '" + g + "' is not a group of the fluid mesh");
      for (std::size_t f = 0; f < fluid.num_faces(); ++f)
        if (fluid.face_group[f] == gi) {
          side_faces[std::size_t(side)].push_back(int(f));
          for (int k = 0; k < 3; ++k) wall.insert(fluid.face(f)[k]);
        }
    }
    has_side_[std::size_t(side)] = !side_faces[std::size_t(side)].empty();
  }

  // 1. Wall nodes onto the structural triangles.
  for (int nd : wall) {
    const Eigen::Vector3d x = node_x(fluid, nd);
    Projection best;
    best.miss = std::numeric_limits<double>::infinity();
    int best_e = -1;
    for (std::size_t e = 0; e < ne; ++e) {
      const auto& r = s.element_ref(e);
      const Projection p = project_on_triangle(x, r.E3, r.X[0], r.X[1], r.X[2]);
      if (p.miss < best.miss) best = p, best_e = int(e);
      if (best.miss == 0) break;
    }
    if (!(best.miss <= spec.tolerance))
      throw std::invalid_argument("surface map: wall node " + std::to_string(nd) + " at " + fmt_point(x) +
                                  " is outside the plate planform by " + std::to_string(best.miss) +
                                  " m (tolerance " + std::to_string(spec.tolerance) + " m)");
    nodes_.push_back({nd, best_e, best.A, best.lambda});
    worst_node_ = std::max(worst_node_, best.miss);
    max_offset_ = std::max(max_offset_, std::abs(best.lambda));
  }

  // 2. Gauss points onto the wall faces of each side (in-plane prefilter by face radius).
  gauss_.assign(ne * ng_ * 2, GaussFaceMap{});
  std::array<std::vector<Eigen::Vector3d>, 2> centre;
  std::array<std::vector<double>, 2> radius;
  for (int side = 0; side < 2; ++side)
    for (int f : side_faces[std::size_t(side)]) {
      const int* fn = fluid.face(std::size_t(f));
      const Eigen::Vector3d c = (node_x(fluid, fn[0]) + node_x(fluid, fn[1]) + node_x(fluid, fn[2])) / 3.0;
      double rad = 0;
      for (int k = 0; k < 3; ++k) rad = std::max(rad, (node_x(fluid, fn[k]) - c).norm());
      centre[std::size_t(side)].push_back(c), radius[std::size_t(side)].push_back(rad);
    }
  for (std::size_t e = 0; e < ne; ++e) {
    const auto& r = s.element_ref(e);
    for (std::size_t g = 0; g < ng_; ++g) {
      const Eigen::Vector3d X = rule[g].a[0] * r.X[0] + rule[g].a[1] * r.X[1] + rule[g].a[2] * r.X[2];
      for (int side = 0; side < 2; ++side) {
        const auto& faces = side_faces[std::size_t(side)];
        if (faces.empty()) continue;
        // Of the faces the line through X along E3 meets (miss <= tolerance), the outermost on
        // this side: the face point is X - lambda E3, so the upper side takes the smallest
        // lambda, the lower the largest. On an open wall (a panel) the line meets one face per
        // side; on a closed wall (a thick section, its group on both sides) it meets the upper
        // and the lower surface.
        Projection best, hit;
        best.miss = std::numeric_limits<double>::infinity();
        int best_f = -1, hit_f = -1;
        const double sgn = side == 0 ? -1.0 : 1.0;
        for (std::size_t k = 0; k < faces.size(); ++k) {
          Eigen::Vector3d d = centre[std::size_t(side)][k] - X;
          d -= d.dot(r.E3) * r.E3;
          if (d.norm() > radius[std::size_t(side)][k] + std::max(spec.tolerance, std::min(best.miss, 1e300))) continue;
          const int* fn = fluid.face(std::size_t(faces[k]));
          const Projection p = project_on_triangle(X, r.E3, node_x(fluid, fn[0]), node_x(fluid, fn[1]), node_x(fluid, fn[2]));
          if (p.miss < best.miss) best = p, best_f = faces[k];
          if (p.miss <= spec.tolerance && (hit_f < 0 || sgn * p.lambda > sgn * hit.lambda)) hit = p, hit_f = faces[k];
        }
        if (hit_f >= 0) best = hit, best_f = hit_f;
        if (!(best.miss <= spec.tolerance))
          throw std::invalid_argument("surface map: Gauss point " + std::to_string(g) + " of plate element " +
                                      std::to_string(e) + " at " + fmt_point(X) + " is outside the " +
                                      (side == 0 ? "upper" : "lower") + " wall faces by " +
                                      std::to_string(best.miss) + " m (the wall does not cover the plate)");
        gauss_[(e * ng_ + g) * 2 + std::size_t(side)] = {best_f, best.A};
        worst_gauss_ = std::max(worst_gauss_, best.miss);
      }
    }
  }
}

std::string SurfaceMap::describe() const {
  std::ostringstream o;
  o << "surface map: " << nodes_.size() << " wall nodes, worst distance " << worst_node_
    << " m, max offset " << max_offset_ << " m; Gauss points (" << ng_ << " per element) worst distance "
    << worst_gauss_ << " m; sides " << (has_side_[0] ? "upper" : "") << (has_side_[0] && has_side_[1] ? "+" : "")
    << (has_side_[1] ? "lower" : "");
  return o.str();
}

}  // namespace dela::coupled
