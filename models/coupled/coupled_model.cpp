// CoupledModel: the coupled right-hand side of coupled_model.hpp, step by step.
#include "coupled/coupled_model.hpp"
#include "coupled/coupled_steps.hpp"

#include <time.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>

#include "euler/euler_output.hpp"
#include "euler/gas.hpp"
#include "euler/symmetry.hpp"
#include "fem/vtu.hpp"
#include "plate_fe/surface.hpp"

namespace dela::coupled {

namespace {

using CMap = Eigen::Map<const Eigen::VectorXd>;

// CPU time of the process (every thread) [s], for the cost split: on a shared machine the
// time a process waits for a core is in the wall clock, not here.
double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

}  // namespace

CoupledModel::CoupledModel(CoupledSetup setup) : setup_(std::move(setup)) {
  if (!setup_.structure) throw std::invalid_argument("coupled: no structure");
  if (setup_.dynamics.load)
    throw std::invalid_argument("coupled: the structure's loads come from the fluid (no StructureLoad)");
  if (setup_.fluid.mesh.dim != 3) throw std::invalid_argument("coupled: the fluid mesh must be 3-D");
  setup_.fluid.motion = euler::MotionSpec{};
  fluid_ = std::make_unique<euler::EulerModel>(setup_.fluid);
  motion_ = &fluid_->use_external_motion();
  dyn_ = std::make_unique<plate::PlateDynamics>(setup_.structure, setup_.dynamics);
  const auto& m = fluid_->mesh();
  map_ = std::make_unique<SurfaceMap>(m, *setup_.structure, setup_.map);

  // Node classes: mapped wall nodes 0, every other boundary node 1 (fixed), interior free.
  std::vector<int> cls(m.num_nodes(), -1);
  for (std::size_t f = 0; f < m.num_faces(); ++f)
    for (int k = 0; k < 3; ++k) cls[std::size_t(m.face(f)[k])] = 1;
  std::vector<int> wall_index(m.num_nodes(), -1);
  for (std::size_t w = 0; w < map_->wall_nodes().size(); ++w) {
    const int n = map_->wall_nodes()[w].node;
    cls[std::size_t(n)] = 0, wall_index[std::size_t(n)] = int(w);
  }
  springs_ = std::make_unique<fem::SpringMesh>(m, cls, setup_.spring);
  // the symmetry planes' nodes are fixed (class 1), so their normals are the reference mesh's
  if (setup_.strong_symmetry) symmetry_normal_ = euler::symmetry_normals(*fluid_);
  for (int n : springs_->prescribed_nodes()) wall_of_prescribed_.push_back(wall_index[std::size_t(n)]);
  std::set<int> groups;
  for (const auto* list : {&setup_.map.upper_groups, &setup_.map.lower_groups})
    for (const auto& g : *list) groups.insert(m.group_index(g));
  for (std::size_t f = 0; f < m.num_faces(); ++f)
    if (groups.count(m.face_group[f])) mapped_faces_.push_back(int(f));

  fluid_range_ = layout_.add_layout("fluid", fluid_->layout());
  structure_range_ = layout_.add_layout("structure", dyn_->structure_layout());
  mesh_ = layout_.add("mesh", springs_->free_nodes().size(), {"x", "y", "z"});
  layout_.add("work", 1);
  work_ = layout_.handle("work");
  F_.setZero(Eigen::Index(setup_.structure->num_free()));
  probes_ = uz_probes(setup_);
  omega_max_ = highest_structural_frequency();
}

void CoupledModel::wall_state(std::span<const double> y, std::vector<double>& x) const {
  const auto ys = structure_range_.view(y);
  const std::size_t n = setup_.structure->num_free();
  const CMap q(ys.data(), Eigen::Index(n)), qd(ys.data() + n, Eigen::Index(n));
  const auto& m = fluid_->mesh();
  // Every entry of x is written: free nodes from the state, prescribed ones from the
  // reference (the wall's are then overwritten from the structure). No copy of all of m.x.
  x.resize(m.x.size());
  const auto xf = mesh_.view(y);
  const auto& free = springs_->free_nodes();
  for (std::size_t f = 0; f < free.size(); ++f)
    for (std::size_t k = 0; k < 3; ++k) x[3 * std::size_t(free[f]) + k] = xf[3 * f + k];
  const auto& pres = springs_->prescribed_nodes();
  for (int n : pres)
    for (std::size_t k = 0; k < 3; ++k) x[3 * std::size_t(n) + k] = m.x[3 * std::size_t(n) + k];
  vp_.assign(3 * pres.size(), 0.0);
  wall_points(*setup_.structure, *map_, wall_of_prescribed_, q, qd, [&](std::size_t p, const plate::SurfacePoint& sp) {
    for (std::size_t k = 0; k < 3; ++k) {
      x[3 * std::size_t(pres[p]) + k] = sp.x(Eigen::Index(k));
      vp_[3 * p + k] = sp.v(Eigen::Index(k));
    }
  });
}

void CoupledModel::mesh_state(std::span<const double> y, std::vector<double>& x, std::vector<double>& v) const {
  wall_state(y, x);
  springs_->velocities(x, vp_, v);
}

void CoupledModel::node_pressures(const std::vector<double>& W, std::vector<double>& p) const {
  const auto& m = fluid_->mesh();
  const euler::Gas<3> gas{fluid_->setup().gamma};
  p.resize(m.num_nodes());
  for (std::size_t n = 0; n < m.num_nodes(); ++n) p[n] = gas.pressure(&W[5 * std::size_t(m.dof[n])]);
}

void CoupledModel::fluid_pressure(double t, std::span<const double> y, std::vector<double>& p) const {
  fluid_->recover(t, fluid_range_.view(y), W_);
  node_pressures(W_, p);
}

void CoupledModel::wall_loads(double t, std::span<const double> y, Eigen::VectorXd& F) const {
  mesh_state(y, x_, v_);
  motion_->set(&x_, &v_);
  fluid_pressure(t, y, p_);
  loads_from_pressure(y, p_, F);
}

void CoupledModel::loads_from_pressure(std::span<const double> y, const std::vector<double>& p,
                                       Eigen::VectorXd& F) const {
  const auto& s = *setup_.structure;
  const auto& m = fluid_->mesh();
  const auto ys = structure_range_.view(y);
  const CMap q(ys.data(), Eigen::Index(s.num_free()));
  auto face_pressure = [&](std::size_t, std::size_t, int, const GaussFaceMap& gm) {
    const int* fn = m.face(std::size_t(gm.face));
    return gm.B[0] * p[std::size_t(fn[0])] + gm.B[1] * p[std::size_t(fn[1])] + gm.B[2] * p[std::size_t(fn[2])];
  };
  follower_loads(s, *map_, setup_.side_pressure, q, face_pressure, F);
}

void CoupledModel::rhs_staged(double t, std::span<const double> y, std::span<double> ydot, FreezeMode mode) {
  const double t0 = cost_ ? cpu_seconds() : 0.0;
  wall_state(y, x_);  // step 1: wall from the structure
  const double t1 = cost_ ? cpu_seconds() : 0.0;
  springs_->velocities(x_, vp_, v_);  // step 2: mesh velocities
  motion_->set(&x_, &v_);
  auto md = mesh_.view(ydot);
  const auto& free = springs_->free_nodes();
  for (std::size_t f = 0; f < free.size(); ++f)
    for (std::size_t k = 0; k < 3; ++k) md[3 * f + k] = v_[3 * std::size_t(free[f]) + k];
  const double t2 = cost_ ? cpu_seconds() : 0.0;
  fluid_->rhs_staged(t, fluid_range_.view(y), fluid_range_.view(ydot), mode);  // step 3
  if (!symmetry_normal_.empty()) euler::remove_normal_momentum(fluid_->fluid_block(), symmetry_normal_, fluid_range_.view(ydot));
  const double t3 = cost_ ? cpu_seconds() : 0.0;
  // Step 4 from the state the fluid's own mass solve just recovered at this (t, y): one
  // geometry pass and one mass solve per evaluation, not two.
  node_pressures(fluid_->last_recovered(), p_);
  loads_from_pressure(y, p_, F_);
  const double t4 = cost_ ? cpu_seconds() : 0.0;
  const auto ys = structure_range_.view(y);
  const std::span<const double> loads(F_.data(), std::size_t(F_.size()));
  dyn_->rhs(t, ys, loads, structure_range_.view(ydot));  // step 5
  work_.view(ydot)[0] = dyn_->load_power(t, ys, loads);  // step 6
  if (cost_) {
    const double t5 = cpu_seconds();
    cost_->wall += t1 - t0, cost_->mesh += t2 - t1, cost_->fluid += t3 - t2;
    cost_->loads += t4 - t3, cost_->structure += t5 - t4, ++cost_->evals;
  }
}

std::vector<FieldFile> CoupledModel::field_files(double t, std::span<const double> y) const {
  std::vector<double> x, v, xf;
  mesh_state(y, x, v);
  motion_->set(&x, &v);
  auto flow = euler::flow_fields(*fluid_, t, fluid_range_.view(y), xf);
  motion_->set(&x_, &v_);  // the rhs's own buffers again
  flow.push_back({"mesh_velocity", 3, v});
  const auto& s = *setup_.structure;
  const auto ys = structure_range_.view(y);
  const std::size_t n = s.num_free();
  const Eigen::VectorXd u = s.expand(CMap(ys.data(), Eigen::Index(n)));
  const Eigen::VectorXd ud = s.expand(CMap(ys.data() + n, Eigen::Index(n)));
  fem::TriMesh deformed = s.mesh();
  std::vector<fem::PointField> plate = {{"displacement", {}}, {"rotation", {}}, {"velocity", {}}};
  for (std::size_t i = 0; i < deformed.num_nodes(); ++i) {
    const Eigen::Index k = Eigen::Index(6 * i);
    plate[0].values.push_back(u.segment<3>(k));
    plate[1].values.push_back(u.segment<3>(k + 3));
    plate[2].values.push_back(ud.segment<3>(k));
    deformed.nodes[i] += u.segment<3>(k);
  }
  return {{"flow", fem::simplex_vtu_text(fluid_->mesh(), xf, flow)}, {"plate", fem::vtu_text(deformed, plate)}};
}

void CoupledModel::freestream_state(std::span<double> y0, bool with_motion) const {
  std::fill(y0.begin(), y0.end(), 0.0);
  const std::size_t n = setup_.structure->num_free();
  auto ys = structure_range_.view(y0);
  const auto& o = setup_.dynamics;
  for (std::size_t i = 0; i < n && with_motion; ++i) {
    if (o.q0.size() == Eigen::Index(n)) ys[i] = o.q0(Eigen::Index(i));
    if (o.v0.size() == Eigen::Index(n)) ys[n + i] = o.v0(Eigen::Index(i));
  }
  const auto& m = fluid_->mesh();
  auto xf = mesh_.view(y0);
  const auto& free = springs_->free_nodes();
  for (std::size_t f = 0; f < free.size(); ++f)
    for (std::size_t k = 0; k < 3; ++k) xf[3 * f + k] = m.x[3 * std::size_t(free[f]) + k];
  mesh_state(y0, x_, v_);
  motion_->set(&x_, &v_);
  fluid_->initial_state(fluid_range_.view(y0));
}

// The steady state (if computed) with the case's initial velocity added: the mesh and the
// fluid are a function of the positions, which the velocity does not change.
void CoupledModel::initial_state(std::span<double> y0) const {
  if (y_steady_.empty()) return freestream_state(y0, true);
  std::copy(y_steady_.begin(), y_steady_.end(), y0.begin());
  const std::size_t n = setup_.structure->num_free();
  const auto& v0 = setup_.dynamics.v0;
  auto ys = structure_range_.view(y0);
  if (v0.size() == Eigen::Index(n))
    for (std::size_t i = 0; i < n; ++i) ys[n + i] += v0(Eigen::Index(i));
}

double CoupledModel::fluid_wall_power(double t, std::span<const double> y) const {
  mesh_state(y, x_, v_);
  motion_->set(&x_, &v_);
  fluid_pressure(t, y, p_);
  std::vector<double> fn;
  fem::face_normals(fluid_->mesh(), fluid_->graph(), x_, fn);
  double P = 0;
  for (int f : mapped_faces_) {
    const int* nd = fluid_->mesh().face(std::size_t(f));
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        double vn = 0;  // V_j . n_f |f|
        for (int k = 0; k < 3; ++k) vn += v_[3 * std::size_t(nd[j]) + std::size_t(k)] * fn[3 * std::size_t(f) + std::size_t(k)];
        P += (i == j ? 2.0 : 1.0) / 12.0 * p_[std::size_t(nd[i])] * vn;
      }
  }
  return P;
}

double CoupledModel::kinetic_energy(std::span<const double> y) const {
  return dyn_->structure_kinetic_energy(structure_range_.view(y));
}
double CoupledModel::strain_energy(std::span<const double> y) const {
  return dyn_->structure_strain_energy(structure_range_.view(y));
}

std::vector<std::string> CoupledModel::diagnostic_names() const { return diagnostic_columns(probes_); }

void CoupledModel::diagnostics(double, std::span<const double> y, std::span<double> out) const {
  diagnostic_values(kinetic_energy(y), strain_energy(y), work_.view(y)[0], probes_, structure_range_.view(y), out);
}

void CoupledModel::summarize(double t, std::span<const double> y, Summary& s) const {
  std::vector<double> d(diagnostic_names().size());
  diagnostics(t, y, d);
  summarize_run(d, probes_, *map_, fluid_stable_step(t, y), structure_stable_step(), omega_max_, s);
  if (!steady_history_.empty()) {
    const auto& last = steady_history_.back();
    s["steady_steps"] = double(last.step);
    s["steady_pseudo_time"] = last.t;
    s["steady_fluid_residual"] = last.fluid_residual;
    s["steady_structure_residual"] = last.structure_residual;
    s.declare({"steady_steps"}, SummaryKind::counter);
    s.declare({"steady_pseudo_time", "steady_fluid_residual", "steady_structure_residual"}, SummaryKind::diagnostic);
    if (!std::isnan(steady_static_probe_uz_)) {
      s["steady_static_probe_uz"] = steady_static_probe_uz_;
      s.declare({"steady_static_probe_uz"}, SummaryKind::diagnostic);
    }
  }
}

}  // namespace dela::coupled
