// EulerModel: construction, state recovery (mass solve), time steps, forces, diagnostics.
// The right-hand side kernels are in euler_rhs.cpp.
#include "euler/euler_model.hpp"
#include "euler/gas.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>

#include "core/errors.hpp"

namespace dela::euler {

const char* phase_name(int p) {
  static const char* names[] = {"geometry", "mass_solve", "pointwise", "fluxes",
                                "dissipation", "boundary", "gather"};
  return names[p];
}

EulerModel::EulerModel(EulerSetup setup) : setup_(std::move(setup)) {
  const auto& m = setup_.mesh;
  const int d = m.dim, nv = d + 2;
  if (setup_.w_inf.size() != std::size_t(nv))
    throw std::invalid_argument("freestream state needs " + std::to_string(nv) + " values");
  // Boundary groups: every group with faces needs a condition, every condition a group.
  std::vector<int> faces_of(m.groups.size(), 0);
  for (int g : m.face_group) ++faces_of[std::size_t(g)];
  for (const auto& [group, bc] : setup_.boundary) {
    const int g = m.group_index(group);
    if (g < 0) {
      std::string names;
      for (const auto& n : m.groups) names += (names.empty() ? "" : ", ") + n;
      throw std::invalid_argument("boundary group '" + group + "' is not a physical group of the mesh (mesh groups: " +
                                  (names.empty() ? "none" : names) + ")");
    }
  }
  group_bc_.resize(m.groups.size());
  for (std::size_t g = 0; g < m.groups.size(); ++g) {
    auto it = setup_.boundary.find(m.groups[g]);
    if (it == setup_.boundary.end()) {
      if (faces_of[g] == 0) continue;  // an identified periodic group needs no condition
      throw std::invalid_argument("boundary group '" + m.groups[g] + "' of the mesh has no condition (set [euler_boundary] " +
                                  m.groups[g] + " = one of wall, farfield, symmetry, supersonic_inflow, supersonic_outflow, periodic)");
    }
    try {
      group_bc_[g] = make_boundary_condition(it->second);
    } catch (const std::out_of_range&) {
      std::string names;
      for (const auto& n : boundary_condition_names()) names += (names.empty() ? "" : ", ") + n;
      throw std::invalid_argument("boundary group '" + m.groups[g] + "': unknown condition '" + it->second +
                                  "' (allowed: " + names + ")");
    }
    if (group_bc_[g]->periodic() && faces_of[g] > 0)
      throw std::invalid_argument("boundary group '" + m.groups[g] +
                                  "' is periodic but its faces are not linked by the mesh (gmsh Periodic constraints)");
    if (!group_bc_[g]->periodic() && faces_of[g] == 0)
      throw std::invalid_argument("boundary group '" + m.groups[g] + "' has no boundary faces (its faces are periodic)");
  }
  graph_ = fem::build_edge_graph(m);
  std::vector<std::string> comps = {"rho", "rhou", "rhov"};
  if (d == 3) comps.push_back("rhow");
  comps.push_back("rhoE");
  fluid_ = layout_.add("fluid", std::size_t(m.num_dofs), comps);
  layout_.add("volume", std::size_t(m.num_dofs));
  volume_ = layout_.handle("volume");
  rep_node_.assign(std::size_t(m.num_dofs), -1);
  for (std::size_t i = 0; i < m.num_nodes(); ++i)
    if (rep_node_[std::size_t(m.dof[i])] < 0) rep_node_[std::size_t(m.dof[i])] = int(i);
  x0_ = m.x;
  MotionSpec ms = setup_.motion;
  ms.dim = d;
  if (ms.box_lo.empty() || ms.box_hi.empty()) {
    ms.box_lo.assign(std::size_t(d), std::numeric_limits<double>::infinity());
    ms.box_hi.assign(std::size_t(d), -std::numeric_limits<double>::infinity());
    for (std::size_t i = 0; i < m.num_nodes(); ++i)
      for (int r = 0; r < d; ++r) {
        ms.box_lo[std::size_t(r)] = std::min(ms.box_lo[std::size_t(r)], x0_[i * std::size_t(d) + std::size_t(r)]);
        ms.box_hi[std::size_t(r)] = std::max(ms.box_hi[std::size_t(r)], x0_[i * std::size_t(d) + std::size_t(r)]);
      }
  }
  motion_ = make_mesh_motion(ms);
  fem::cell_geometry(m, x0_, cg0_);
  fem::edge_geometry(m, graph_, cg0_, eg0_);
  cg0_ = fem::CellGeometry{};  // only eg0_ is kept: the gradients are 12 doubles per tet
  fem::face_normals(m, graph_, x0_, fn0_);
  if (setup_.moment_center.size() != std::size_t(d)) setup_.moment_center.assign(std::size_t(d), 0.0);
}

bool EulerModel::has_walls() const {
  for (const auto& b : group_bc_)
    if (b && b->is_wall()) return true;
  return false;
}

ExternalMeshMotion& EulerModel::use_external_motion() {
  auto m = std::make_unique<ExternalMeshMotion>();
  ExternalMeshMotion& r = *m;
  motion_ = std::move(m);
  return r;
}

void EulerModel::positions(double t, std::span<const double> y, std::vector<double>& x,
                           std::vector<double>& v) const {
  motion_->evaluate(t, y, x0_, x, v);
}

void EulerModel::geometry_at(double t, std::span<const double> y, std::vector<double>& x,
                             std::vector<double>& v, fem::CellGeometry& cg, fem::EdgeGeometry& eg,
                             std::vector<double>& fn, bool mass) const {
  positions(t, y, x, v);
  fem::moving_geometry(setup_.mesh, graph_, x, v, cg, eg, mass);
  if (!(cg.min_measure > 0)) {
    const int* n = setup_.mesh.cell(std::size_t(std::max(0L, cg.min_cell)));
    std::string nodes;
    for (int a = 0; a <= dim(); ++a) nodes += (a ? ", " : "") + std::to_string(n[a]);
    throw RecoverableStateError("euler: cell " + std::to_string(cg.min_cell) + " (nodes " + nodes +
                                ") inverted at t = " + std::to_string(t) + " (measure " +
                                std::to_string(cg.min_measure) + ")");
  }
  fem::face_normals(setup_.mesh, graph_, x, fn);
}

void EulerModel::dof_velocity(const std::vector<double>& v, std::vector<double>& Ud) const {
  const int d = dim();
  Ud.resize(std::size_t(graph_.num_dofs * d));
#pragma omp parallel for schedule(static)
  for (int i = 0; i < graph_.num_dofs; ++i)
    for (int r = 0; r < d; ++r) Ud[std::size_t(i * d + r)] = v[std::size_t(rep_node_[std::size_t(i)] * d + r)];
}

void EulerModel::mass_solve(const fem::EdgeGeometry& eg, std::span<const double> U,
                            std::span<const double> V, std::vector<double>& W) const {
  const int nv = nvar();
  const long nd = graph_.num_dofs;
  W.resize(std::size_t(nd * nv));
#pragma omp parallel for schedule(static)
  for (long i = 0; i < nd; ++i)
    for (int k = 0; k < nv; ++k) W[std::size_t(i * nv + k)] = U[std::size_t(i * nv + k)] / V[std::size_t(i)];
  if (setup_.mass != MassKind::consistent) return;
  auto& Wn = w_.tmp;
  Wn.resize(W.size());
  for (int s = 0; s < setup_.mass_sweeps; ++s) {
#pragma omp parallel for schedule(static)
    for (long i = 0; i < nd; ++i) {
      const double diag = eg.mass_diag[std::size_t(i)] + V[std::size_t(i)] - eg.lumped[std::size_t(i)];
      double mw[8];
      for (int k = 0; k < nv; ++k) mw[k] = diag * W[std::size_t(i * nv + k)];
      for (int q = graph_.node_ptr[std::size_t(i)]; q < graph_.node_ptr[std::size_t(i) + 1]; ++q) {
        const double me = eg.edge_mass[std::size_t(graph_.node_edge[std::size_t(q)])];
        const std::size_t j = std::size_t(graph_.node_nbr[std::size_t(q)]);
        for (int k = 0; k < nv; ++k) mw[k] += me * W[j * std::size_t(nv) + std::size_t(k)];
      }
      for (int k = 0; k < nv; ++k)
        Wn[std::size_t(i * nv + k)] = W[std::size_t(i * nv + k)] + (U[std::size_t(i * nv + k)] - mw[k]) / V[std::size_t(i)];
    }
    std::swap(W, Wn);
    if (setup_.exchange) setup_.exchange(W, nv);
  }
}

void EulerModel::initial_state(std::span<double> y0) const {
  const int d = dim(), nv = nvar();
  std::vector<double> x, v, fn;
  fem::CellGeometry cg;
  fem::EdgeGeometry eg;
  geometry_at(0.0, y0, x, v, cg, eg, fn);
  const long nd = graph_.num_dofs;
  std::vector<double> W(std::size_t(nd * nv));
  for (long i = 0; i < nd; ++i) {
    double* Wi = &W[std::size_t(i * nv)];
    if (setup_.initial)
      setup_.initial(0.0, &x[std::size_t(rep_node_[std::size_t(i)] * d)], Wi);
    else
      std::copy(setup_.w_inf.begin(), setup_.w_inf.end(), Wi);
  }
  auto U = fluid_.view(y0);
  auto V = volume_.view(y0);
  for (long i = 0; i < nd; ++i) {
    V[std::size_t(i)] = eg.lumped[std::size_t(i)];
    for (int k = 0; k < nv; ++k) {
      double u = (setup_.mass == MassKind::consistent ? eg.mass_diag[std::size_t(i)] : eg.lumped[std::size_t(i)]) *
                 W[std::size_t(i * nv + k)];
      if (setup_.mass == MassKind::consistent)
        for (int q = graph_.node_ptr[std::size_t(i)]; q < graph_.node_ptr[std::size_t(i) + 1]; ++q)
          u += eg.edge_mass[std::size_t(graph_.node_edge[std::size_t(q)])] *
               W[std::size_t(graph_.node_nbr[std::size_t(q)] * nv + k)];
      U[std::size_t(i * nv + k)] = u;
    }
  }
}

void EulerModel::recover(double t, std::span<const double> y, std::vector<double>& W) const {
  if (motion_->moving()) {
    Work w;
    geometry_at(t, y, w.x, w.v, w.cg, w.eg, w.fn, setup_.mass == MassKind::consistent);
    mass_solve(w.eg, fluid_.view(y), volume_.view(y), W);
  } else {
    mass_solve(eg0_, fluid_.view(y), volume_.view(y), W);
  }
}

void EulerModel::local_time_steps(double t, std::span<const double> y, std::vector<double>& dt) const {
  Work w;
  const fem::EdgeGeometry* eg = &eg0_;
  std::vector<double> v(x0_.size(), 0.0);
  if (motion_->moving()) {
    geometry_at(t, y, w.x, v, w.cg, w.eg, w.fn, setup_.mass == MassKind::consistent);
    eg = &w.eg;
  }
  mass_solve(*eg, fluid_.view(y), volume_.view(y), w.W);
  dof_velocity(v, w.Ud);
  if (dim() == 2) {
    node_speeds<2>(w.W, w.Ud, w.q, w.c);
    edge_spectral_radius<2>(w.q, w.c, *eg, w.lam);
  } else {
    node_speeds<3>(w.W, w.Ud, w.q, w.c);
    edge_spectral_radius<3>(w.q, w.c, *eg, w.lam);
  }
  const auto V = volume_.view(y);
  const long nd = graph_.num_dofs;
  dt.resize(std::size_t(nd));
#pragma omp parallel for schedule(static)
  for (long i = 0; i < nd; ++i) {
    double s = 0.0;
    for (int q = graph_.node_ptr[std::size_t(i)]; q < graph_.node_ptr[std::size_t(i) + 1]; ++q)
      s += w.lam[std::size_t(graph_.node_edge[std::size_t(q)])];
    dt[std::size_t(i)] = V[std::size_t(i)] / s;
  }
}

double EulerModel::stable_step(double t, std::span<const double> y) const {
  std::vector<double> dt;
  local_time_steps(t, y, dt);
  return *std::min_element(dt.begin(), dt.end());
}

Forces EulerModel::forces(double t, std::span<const double> y) const {
  const auto& m = setup_.mesh;
  const int d = dim(), nv = nvar();
  std::vector<double> x, v, fn, W;
  fem::CellGeometry cg;
  fem::EdgeGeometry eg;
  if (motion_->moving()) {
    geometry_at(t, y, x, v, cg, eg, fn);
    mass_solve(eg, fluid_.view(y), volume_.view(y), W);
  } else {
    x = x0_, fn = fn0_;
    mass_solve(eg0_, fluid_.view(y), volume_.view(y), W);
  }
  const double gamma = setup_.gamma;
  auto pressure_of = [&](const double* Wa) { return pressure(d, gamma, Wa); };
  const double p_inf = pressure_of(setup_.w_inf.data());
  Forces F;
  const auto& xc = setup_.moment_center;
  for (std::size_t f = 0; f < m.num_faces(); ++f) {
    const auto& bc = group_bc_[std::size_t(m.face_group[f])];
    if (!bc || !bc->is_wall()) continue;
    if (!setup_.counted_face.empty() && !setup_.counted_face[f]) continue;
    const int* n = m.face(f);
    double pb[3], rp[3] = {0, 0, 0}, pm = 0.0;
    for (int a = 0; a < d; ++a) {
      pb[a] = pressure_of(&W[std::size_t(m.dof[std::size_t(n[a])] * nv)]) - p_inf;
      pm += pb[a] / d;
    }
    // int_f (x - xc)(p - p_inf) ds / |f| with P1 x and p: sum_ab (1 + delta_ab) / (d (d+1)).
    for (int a = 0; a < d; ++a)
      for (int b = 0; b < d; ++b) {
        const double w = (a == b ? 2.0 : 1.0) / (d * (d + 1.0));
        for (int r = 0; r < d; ++r) rp[r] += w * (x[std::size_t(n[a] * d + r)] - xc[std::size_t(r)]) * pb[b];
      }
    const double* nf = &fn[f * std::size_t(d)];
    for (int r = 0; r < d; ++r) F.force[std::size_t(r)] += pm * nf[r];
    if (d == 2) {
      F.moment[2] += rp[0] * nf[1] - rp[1] * nf[0];
    } else {
      F.moment[0] += rp[1] * nf[2] - rp[2] * nf[1];
      F.moment[1] += rp[2] * nf[0] - rp[0] * nf[2];
      F.moment[2] += rp[0] * nf[1] - rp[1] * nf[0];
    }
  }
  double q = setup_.q_ref;
  if (!(q > 0)) {
    double k = 0.0;
    for (int r = 0; r < d; ++r) k += setup_.w_inf[std::size_t(1 + r)] * setup_.w_inf[std::size_t(1 + r)];
    q = 0.5 * k / setup_.w_inf[0];
  }
  const double ca = std::cos(setup_.alpha), sa = std::sin(setup_.alpha);
  const double qs = q * setup_.ref_area;
  const int up = d == 2 ? 1 : 2;
  if (qs > 0) {
    F.cd = (ca * F.force[0] + sa * F.force[std::size_t(up)]) / qs;
    F.cl = (-sa * F.force[0] + ca * F.force[std::size_t(up)]) / qs;
    F.cm = (d == 2 ? -F.moment[2] : F.moment[1]) / (qs * setup_.ref_length);
  }
  return F;
}

std::vector<std::string> EulerModel::diagnostic_names() const {
  std::vector<std::string> n = {"mass [-]", "x_momentum [-]", "y_momentum [-]"};
  if (dim() == 3) n.push_back("z_momentum [-]");
  n.push_back("energy [-]");
  if (has_walls()) n.insert(n.end(), {"CL [-]", "CD [-]", "CM [-]"});
  return n;
}

void EulerModel::diagnostics(double t, std::span<const double> y, std::span<double> out) const {
  const int nv = nvar();
  const auto U = fluid_.view(y);
  for (int k = 0; k < nv; ++k) out[std::size_t(k)] = 0.0;
  for (std::size_t i = 0; i < std::size_t(graph_.num_dofs); ++i)
    for (int k = 0; k < nv; ++k) out[std::size_t(k)] += U[i * std::size_t(nv) + std::size_t(k)];
  if (has_walls()) {
    const Forces F = forces(t, y);
    out[std::size_t(nv)] = F.cl, out[std::size_t(nv + 1)] = F.cd, out[std::size_t(nv + 2)] = F.cm;
  }
}

void EulerModel::summarize(double t, std::span<const double> y, Summary& s) const {
  const int d = dim(), nv = nvar();
  std::vector<double> W;
  recover(t, y, W);
  const auto V = volume_.view(y);
  double rho_min = std::numeric_limits<double>::infinity();
  for (int i = 0; i < graph_.num_dofs; ++i) rho_min = std::min(rho_min, W[std::size_t(i * nv)]);
  s["rho_min"] = rho_min;
  s["num_dofs"] = graph_.num_dofs;
  // Largest deviation from the freestream (0 for a preserved uniform flow) and the change of
  // the totals sum_i M W since t = 0 relative to sum_i |M W| (0 in a closed or periodic box).
  double dev = 0.0;
  for (int i = 0; i < graph_.num_dofs; ++i)
    for (int k = 0; k < nv; ++k)
      dev = std::max(dev, std::abs(W[std::size_t(i * nv + k)] - setup_.w_inf[std::size_t(k)]) /
                              std::max(1.0, std::abs(setup_.w_inf[std::size_t(k)])));
  s["freestream_deviation"] = dev;
  // Entropy error s / s_inf - 1 (volume-weighted L2): zero for smooth isentropic flow from a
  // uniform freestream (subsonic bump), a measure of the spurious entropy of the scheme.
  {
    auto pressure_of = [&](const double* Wa) { return pressure(d, setup_.gamma, Wa); };
    const double s_inf = pressure_of(setup_.w_inf.data()) / std::pow(setup_.w_inf[0], setup_.gamma);
    double e2 = 0.0, vol = 0.0;
    for (int i = 0; i < graph_.num_dofs; ++i) {
      const double* Wi = &W[std::size_t(i * nv)];
      const double e = pressure_of(Wi) / std::pow(Wi[0], setup_.gamma) / s_inf - 1.0;
      e2 += V[std::size_t(i)] * e * e, vol += V[std::size_t(i)];
    }
    s["entropy_l2_error"] = std::sqrt(e2 / vol);
    // P1 Galerkin on smooth flow: second order in the mesh size (issue 13; measured ~1.6-2).
    s.expect_order("entropy_l2_error", "euler_mesh.h", 2.0);
  }
  std::vector<double> y0(y.size());
  initial_state(y0);
  const auto U = fluid_.view(y), U0 = fluid_.view(std::span<const double>(y0));
  // Each total's change relative to sum_i sum_k |M W| at t = 0 (a scale that no component
  // can make vanish, e.g. a zero y-momentum).
  double mag = 0.0, change = 0.0;
  for (std::size_t q = 0; q < U0.size(); ++q) mag += std::abs(U0[q]);
  for (int k = 0; k < nv; ++k) {
    double a = 0.0, b = 0.0;
    for (int i = 0; i < graph_.num_dofs; ++i) a += U[std::size_t(i * nv + k)], b += U0[std::size_t(i * nv + k)];
    change = std::max(change, std::abs(a - b) / mag);
  }
  s["totals_change_rel"] = change;
  s.declare("totals_change_rel", SummaryKind::diagnostic);  // a conservation check of the run
  if (setup_.exact) {
    std::vector<double> x, v;
    positions(t, y, x, v);
    double e2 = 0.0, vol = 0.0, emax = 0.0;
    std::vector<double> We(static_cast<std::size_t>(nv));
    for (int i = 0; i < graph_.num_dofs; ++i) {
      setup_.exact(t, &x[std::size_t(rep_node_[std::size_t(i)] * d)], We.data());
      const double e = W[std::size_t(i * nv)] - We[0];
      e2 += V[std::size_t(i)] * e * e, vol += V[std::size_t(i)], emax = std::max(emax, std::abs(e));
    }
    s["rho_l2_error"] = std::sqrt(e2 / vol);
    s["rho_max_error"] = emax;
    // P1 Galerkin with consistent fluxes: second order in L2 (tests/euler: 1.73, 1.98, 2.06).
    s.expect_order("rho_l2_error", "euler_mesh.h", 2.0);
  }
  if (has_walls()) {
    const Forces F = forces(t, y);
    s["CL"] = F.cl, s["CD"] = F.cd, s["CM"] = F.cm;
  }
}

}  // namespace dela::euler
