// DistributedCoupledModel: the coupled rhs on MPI ranks, step by step (distributed_model.hpp).
#include "coupled/distributed_model.hpp"

#include <algorithm>
#include <cstdio>
#include <map>
#include <stdexcept>
#include <string>

#include "coupled/coupled_steps.hpp"
#include "euler/gas.hpp"
#include "euler/symmetry.hpp"
#include "parallel/collective.hpp"

namespace dela::coupled {

namespace {

using CMap = Eigen::Map<const Eigen::VectorXd>;

}  // namespace

DistributedCoupledModel::DistributedCoupledModel(CoupledSetup setup, const parallel::Communicator& comm,
                                                 std::unique_ptr<const CoupledModel> writer)
    : comm_(comm), setup_(std::move(setup)), writer_(std::move(writer)), comm_handle_(comm.comm()) {
  if (!setup_.structure) throw std::invalid_argument("coupled: no structure");
  if (setup_.dynamics.load)
    throw std::invalid_argument("coupled: the structure's loads come from the fluid (no StructureLoad)");
  const fem::SimplexMesh gm = setup_.fluid.mesh;  // global, for the set-up only
  if (gm.dim != 3) throw std::invalid_argument("coupled: the fluid mesh must be 3-D");
  setup_.fluid.motion = euler::MotionSpec{};
  map_ = std::make_unique<SurfaceMap>(gm, *setup_.structure, setup_.map);
  dyn_ = std::make_unique<plate::PlateDynamics>(setup_.structure, setup_.dynamics);
  n_free_ = setup_.structure->num_free();

  // Node classes as in the serial model: mapped wall 0, other boundary nodes 1, interior free.
  std::vector<int> cls(gm.num_nodes(), -1), wall_index(gm.num_nodes(), -1);
  for (std::size_t f = 0; f < gm.num_faces(); ++f)
    for (int k = 0; k < 3; ++k) cls[std::size_t(gm.face(f)[k])] = 1;
  for (std::size_t w = 0; w < map_->wall_nodes().size(); ++w) {
    const int n = map_->wall_nodes()[w].node;
    cls[std::size_t(n)] = 0, wall_index[std::size_t(n)] = int(w);
  }

  // Step 4's load nodes: the nodes of the fluid faces the Gauss points read, in first-use order.
  std::map<int, int> load_of_node;
  const std::size_t ne = setup_.structure->mesh().num_elements(), ng = map_->gauss_per_element();
  gauss_load_node_.assign(ne * ng * 2 * 3, -1);
  std::vector<int> load_nodes;
  for (std::size_t e = 0; e < ne; ++e)
    for (std::size_t g = 0; g < ng; ++g)
      for (int side = 0; side < 2; ++side) {
        const GaussFaceMap& gf = map_->gauss(e, g, side);
        if (gf.face < 0) continue;
        for (int k = 0; k < 3; ++k) {
          const int n = gm.face(std::size_t(gf.face))[k];
          auto [it, fresh] = load_of_node.emplace(n, int(load_nodes.size()));
          if (fresh) load_nodes.push_back(n);
          gauss_load_node_[((e * ng + g) * 2 + std::size_t(side)) * 3 + std::size_t(k)] = it->second;
        }
      }

  fluid_ = std::make_unique<euler::DistributedEulerModel>(setup_.fluid, comm);
  setup_.fluid.mesh = fem::SimplexMesh{};
  motion_ = &fluid_->local().use_external_motion();
  if (setup_.strong_symmetry) symmetry_normal_ = euler::symmetry_normals(fluid_->local());
  const auto& part = fluid_->part();
  const fem::SimplexMesh& lm = part.local;
  const int n_owned = part.plan.n_owned;

  // The spring mesh: local nodes and every global prescribed node, ascending global id.
  std::vector<int> nodes(part.node_global.begin(), part.node_global.end());
  for (std::size_t n = 0; n < gm.num_nodes(); ++n)
    if (cls[n] >= 0) nodes.push_back(int(n));
  std::sort(nodes.begin(), nodes.end());
  nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
  std::vector<int> spring_of_global(gm.num_nodes(), -1);
  for (std::size_t i = 0; i < nodes.size(); ++i) spring_of_global[std::size_t(nodes[i])] = int(i);
  spring_mesh_.dim = 3;
  std::vector<int> scls(nodes.size());
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const auto g = std::size_t(nodes[i]);
    for (std::size_t k = 0; k < 3; ++k) spring_mesh_.x.push_back(gm.x[3 * g + k]);
    scls[i] = cls[g];
  }
  for (int ln : lm.cells) spring_mesh_.cells.push_back(spring_of_global[std::size_t(part.node_global[std::size_t(ln)])]);
  spring_mesh_.dof.resize(nodes.size());
  for (std::size_t i = 0; i < nodes.size(); ++i) spring_mesh_.dof[i] = int(i);
  spring_mesh_.num_dofs = int(nodes.size());
  springs_ = std::make_unique<fem::SpringMesh>(spring_mesh_, scls, setup_.spring);
  fluid_of_spring_.assign(nodes.size(), -1);
  spring_of_fluid_.resize(lm.num_nodes());
  for (std::size_t l = 0; l < lm.num_nodes(); ++l) {
    const int s = spring_of_global[std::size_t(part.node_global[l])];
    spring_of_fluid_[l] = s, fluid_of_spring_[std::size_t(s)] = int(l);
  }
  for (int s : springs_->prescribed_nodes()) wall_of_prescribed_.push_back(wall_index[std::size_t(nodes[std::size_t(s)])]);
  for (std::size_t l = 0; l < lm.num_nodes(); ++l)
    if (lm.dof[l] < n_owned && cls[std::size_t(part.node_global[l])] < 0) {
      mesh_spring_.push_back(spring_of_fluid_[l]);
      mesh_global_.push_back(part.node_global[l]);
    }
  node_slots(gm);
  load_node_dof_.assign(load_nodes.size(), -1);
  for (std::size_t j = 0; j < load_nodes.size(); ++j) {
    const int s = spring_of_global[std::size_t(load_nodes[j])];
    const int l = s < 0 ? -1 : fluid_of_spring_[std::size_t(s)];
    if (l >= 0 && lm.dof[std::size_t(l)] < n_owned) load_node_dof_[j] = lm.dof[std::size_t(l)];
  }

  // Layout: the fluid's blocks first (the distributed Euler model works on y's head as is).
  for (const auto& b : fluid_->layout().blocks()) {
    if (b.components.empty())
      layout_.add(b.name, b.size);
    else
      layout_.add(b.name, b.count, b.components);
  }
  const bool root = comm.rank() == 0;
  const std::size_t s0 = layout_.size();
  for (const auto& b : dyn_->structure_layout().blocks())
    layout_.add("structure." + b.name, root ? b.size : 0);
  structure_range_ = {s0, layout_.size() - s0, layout_.size() - s0, 1};
  mesh_ = layout_.add("mesh", mesh_spring_.size(), {"x", "y", "z"});
  layout_.add("work", root ? 1 : 0);
  work_ = layout_.handle("work");
  F_.setZero(Eigen::Index(n_free_));
  probes_ = uz_probes(setup_);
  omega_max_ = highest_frequency(*setup_.structure);
  global_size_ = comm.sum(long(layout_.size()));
}

std::optional<StateDistribution> DistributedCoupledModel::distribution() const {
  auto d = fluid_->distribution();
  d->global_size = global_size_;  // not collective: a checkpoint asks for it on its own
  d->partition += ", " + std::to_string(mesh_.count) + " free mesh nodes, structure on rank 0";
  return d;
}

void DistributedCoupledModel::node_slots(const fem::SimplexMesh& gm) {
  const auto& part = fluid_->part();
  const auto& plan = part.plan;
  // images[d]: the mesh nodes of global dof d; image_of[n]: n's place among its dof's images
  // (ascending global node).
  std::vector<int> images(std::size_t(gm.num_dofs), 0), image_of(gm.num_nodes());
  for (std::size_t n = 0; n < gm.num_nodes(); ++n) image_of[n] = images[std::size_t(gm.dof[n])]++;
  slot_offset_.assign(std::size_t(plan.n_local()) + 1, 0);
  for (std::size_t l = 0; l < std::size_t(plan.n_local()); ++l)
    slot_offset_[l + 1] = slot_offset_[l] + 3 * images[std::size_t(plan.global[l])];
  const fem::SimplexMesh& lm = part.local;
  node_slot_.resize(lm.num_nodes());
  std::vector<int> held(std::size_t(plan.n_owned), 0);
  for (std::size_t l = 0; l < lm.num_nodes(); ++l) {
    const auto d = std::size_t(lm.dof[l]);
    node_slot_[l] = slot_offset_[d] + 3 * image_of[std::size_t(part.node_global[l])];
    if (lm.dof[l] < plan.n_owned) ++held[d];
  }
  // The owner sends every image of its dofs: each must be local. It is if it lies in a cell
  // (the part keeps every cell at an owned dof), which the global mesh says alike on every rank.
  std::vector<char> in_cell(gm.num_nodes(), 0);
  for (int n : gm.cells) in_cell[std::size_t(n)] = 1;
  for (std::size_t n = 0; n < gm.num_nodes(); ++n)
    if (!in_cell[n]) throw std::invalid_argument("coupled on MPI ranks: fluid mesh node " + std::to_string(n) + " lies in no cell");
  for (std::size_t d = 0; d < held.size(); ++d)
    if (held[d] != images[std::size_t(plan.global[d])])
      throw std::logic_error("coupled on MPI ranks: an image of owned dof " + std::to_string(plan.global[d]) + " is not local");
}

void DistributedCoupledModel::exchange_nodes(std::vector<double>& a) const {
  const auto& part = fluid_->part();
  const int n_owned = part.plan.n_owned;
  halo_.resize(std::size_t(slot_offset_.back()));
  for (std::size_t l = 0; l < part.local.num_nodes(); ++l)
    if (part.local.dof[l] < n_owned)
      for (std::size_t k = 0; k < 3; ++k)
        halo_[std::size_t(node_slot_[l]) + k] = a[3 * std::size_t(spring_of_fluid_[l]) + k];
  comm_.exchange(part.plan, halo_, slot_offset_);
  for (std::size_t l = 0; l < part.local.num_nodes(); ++l)
    if (part.local.dof[l] >= n_owned)
      for (std::size_t k = 0; k < 3; ++k)
        a[3 * std::size_t(spring_of_fluid_[l]) + k] = halo_[std::size_t(node_slot_[l]) + k];
}

long DistributedCoupledModel::halo_bytes_per_rhs() const {
  const int sweeps = setup_.spring.sweeps, velocity_exchanges = sweeps / 2 + sweeps % 2;
  const long node = parallel::Communicator::exchange_bytes(fluid_->part().plan, slot_offset_);
  const long bcast = comm_.rank() == 0 ? long(2 * n_free_ * sizeof(double)) : 0;
  return fluid_->halo_bytes_per_rhs() + (1 + velocity_exchanges) * node + bcast +
         long(load_node_dof_.size() * sizeof(double));
}

void DistributedCoupledModel::mesh_state(std::span<const double> y, bool broadcast) const {
  // 0. (q, v) on every rank; the free positions, ghosts exchanged.
  ys_.resize(2 * n_free_);
  if (broadcast) {
    if (comm_.rank() == 0) {
      const auto s = structure_range_.view(y);
      std::copy(s.begin(), s.begin() + long(2 * n_free_), ys_.begin());
    }
    MPI_Bcast(ys_.data(), int(ys_.size()), MPI_DOUBLE, 0, comm_.comm());
  }
  xs_ = spring_mesh_.x;
  const auto xf = mesh_.view(y);
  for (std::size_t f = 0; f < mesh_spring_.size(); ++f)
    for (std::size_t k = 0; k < 3; ++k) xs_[3 * std::size_t(mesh_spring_[f]) + k] = xf[3 * f + k];
  exchange_nodes(xs_);
  // 1. every wall node from the structure (replicated).
  const CMap q(ys_.data(), Eigen::Index(n_free_)), qd(ys_.data() + n_free_, Eigen::Index(n_free_));
  const auto& pres = springs_->prescribed_nodes();
  vp_.assign(3 * pres.size(), 0.0);
  wall_points(*setup_.structure, *map_, wall_of_prescribed_, q, qd, [&](std::size_t p, const plate::SurfacePoint& sp) {
    for (std::size_t k = 0; k < 3; ++k) {
      xs_[3 * std::size_t(pres[p]) + k] = sp.x(Eigen::Index(k));
      vp_[3 * p + k] = sp.v(Eigen::Index(k));
    }
  });
  // 2. the sweeps, one exchange per two (two ghost rings) and after the last.
  springs_->guess(vp_, vs_);
  const int sweeps = setup_.spring.sweeps;
  for (int s = 1; s <= sweeps; ++s) {
    springs_->sweep(xs_, vs_);
    if (s % 2 == 0 || s == sweeps) exchange_nodes(vs_);
  }
  const std::size_t nl = fluid_->part().local.num_nodes();
  x_.resize(3 * nl), v_.resize(3 * nl);
  for (std::size_t l = 0; l < nl; ++l)
    for (std::size_t k = 0; k < 3; ++k) {
      x_[3 * l + k] = xs_[3 * std::size_t(spring_of_fluid_[l]) + k];
      v_[3 * l + k] = vs_[3 * std::size_t(spring_of_fluid_[l]) + k];
    }
  motion_->set(&x_, &v_);
}

void DistributedCoupledModel::loads_on_rank0() const {
  const std::vector<double>& W = fluid_->local().last_recovered();
  const euler::Gas<3> gas{setup_.fluid.gamma};
  pw_.assign(load_node_dof_.size(), 0.0);
  for (std::size_t j = 0; j < load_node_dof_.size(); ++j)
    if (load_node_dof_[j] >= 0) pw_[j] = gas.pressure(&W[5 * std::size_t(load_node_dof_[j])]);
  pw_sum_.resize(pw_.size());
  MPI_Reduce(pw_.data(), pw_sum_.data(), int(pw_.size()), MPI_DOUBLE, MPI_SUM, 0, comm_.comm());
  if (comm_.rank() != 0) return;
  // The serial loads with the load-node vector in place of the node pressures.
  const CMap q(ys_.data(), Eigen::Index(n_free_));
  const std::size_t ng = map_->gauss_per_element();
  auto face_pressure = [&](std::size_t e, std::size_t g, int side, const GaussFaceMap& gm) {
    const int* j = &gauss_load_node_[((e * ng + g) * 2 + std::size_t(side)) * 3];
    return gm.B[0] * pw_sum_[std::size_t(j[0])] + gm.B[1] * pw_sum_[std::size_t(j[1])] +
           gm.B[2] * pw_sum_[std::size_t(j[2])];
  };
  follower_loads(*setup_.structure, *map_, setup_.side_pressure, q, face_pressure, F_);
}

void DistributedCoupledModel::rhs_staged(double t, std::span<const double> y, std::span<double> ydot, FreezeMode mode) {
  mesh_state(y, true);  // steps 0-2
  auto md = mesh_.view(ydot);
  for (std::size_t f = 0; f < mesh_spring_.size(); ++f)
    for (std::size_t k = 0; k < 3; ++k) md[3 * f + k] = vs_[3 * std::size_t(mesh_spring_[f]) + k];
  const std::size_t nf = fluid_->size();
  fluid_->rhs_staged(t, y.subspan(0, nf), ydot.subspan(0, nf), mode);  // step 3
  if (!symmetry_normal_.empty()) euler::remove_normal_momentum(fluid_->fluid_block(), symmetry_normal_, ydot.subspan(0, nf));
  loads_on_rank0();                                                     // step 4
  // Steps 5-6 on rank 0; a structure that fails there fails on every rank (the others would
  // wait in the next evaluation's broadcast).
  parallel::all_or_none(comm_, [&] {
    if (comm_.rank() != 0) return;
    const std::span<const double> ys(ys_), loads(F_.data(), std::size_t(F_.size()));
    dyn_->rhs(t, ys, loads, structure_range_.view(ydot));  // step 5
    work_.view(ydot)[0] = dyn_->load_power(t, ys, loads);  // step 6
  });
}

bool DistributedCoupledModel::has_split() const {
  return setup_.structure->setup().lumped_mass && dyn_->has_split() && dyn_->has_jacobian(RhsPart::implicit_part);
}

void DistributedCoupledModel::rhs_implicit(double t, std::span<const double> y, std::span<double> ydot) {
  std::fill(ydot.begin(), ydot.end(), 0.0);
  parallel::all_or_none(comm_, [&] {
    if (comm_.rank() == 0) dyn_->rhs(t, structure_range_.view(y), {}, structure_range_.view(ydot));
  });
}

void DistributedCoupledModel::rhs_explicit(double t, std::span<const double> y, std::span<double> ydot) {
  rhs_staged(t, y, ydot, FreezeMode::evaluate);  // fluid, mesh, F_ (rank 0), W_e
  if (comm_.rank() != 0) return;
  auto ys = structure_range_.view(ydot);
  const Eigen::VectorXd& ml = setup_.structure->lumped_mass();
  for (std::size_t i = 0; i < n_free_; ++i) {
    ys[i] = 0.0;
    ys[n_free_ + i] = F_(Eigen::Index(i)) / ml(Eigen::Index(i));
  }
}

bool DistributedCoupledModel::has_jacobian(RhsPart part) const {
  return part == RhsPart::implicit_part && has_split();
}

CsrMatrix DistributedCoupledModel::jacobian_pattern(RhsPart part) const {
  return structure_jacobian_pattern(dyn_->jacobian_pattern(part), std::int64_t(layout_.size()),
                                    std::int64_t(structure_range_.offset), std::int64_t(structure_range_.size));
}

void DistributedCoupledModel::jacobian(RhsPart part, double t, std::span<const double> y, CsrMatrix& J) {
  if (J.nnz() == 0) J = jacobian_pattern(part);
  parallel::all_or_none(comm_, [&] {
    if (comm_.rank() == 0) {
      const auto ys = structure_range_.view(y);
      ysj_.assign(ys.begin(), ys.end());
      ysj_.push_back(0.0);  // the plate model's own W_e (its row is dropped)
      dyn_->jacobian(RhsPart::implicit_part, t, ysj_, Jp_);
    }
    structure_jacobian_values(Jp_, std::int64_t(structure_range_.offset), std::int64_t(structure_range_.size), J);
  });
}

// The serial freestream_state and initial_state.
void DistributedCoupledModel::freestream_state(std::span<double> y0, bool with_motion) const {
  std::fill(y0.begin(), y0.end(), 0.0);
  const auto& o = setup_.dynamics;
  ys_.assign(2 * n_free_, 0.0);
  for (std::size_t i = 0; i < n_free_ && with_motion; ++i) {
    if (o.q0.size() == Eigen::Index(n_free_)) ys_[i] = o.q0(Eigen::Index(i));
    if (o.v0.size() == Eigen::Index(n_free_)) ys_[n_free_ + i] = o.v0(Eigen::Index(i));
  }
  if (comm_.rank() == 0) std::copy(ys_.begin(), ys_.end(), structure_range_.view(y0).begin());
  auto xf = mesh_.view(y0);
  for (std::size_t f = 0; f < mesh_spring_.size(); ++f)
    for (std::size_t k = 0; k < 3; ++k) xf[3 * f + k] = spring_mesh_.x[3 * std::size_t(mesh_spring_[f]) + k];
  mesh_state(y0, false);
  fluid_->initial_state(y0.subspan(0, fluid_->size()));
}

// The steady state (if computed) with the case's initial velocity added.
void DistributedCoupledModel::initial_state(std::span<double> y0) const {
  if (y_steady_.empty()) return freestream_state(y0, true);
  std::copy(y_steady_.begin(), y_steady_.end(), y0.begin());
  const auto& v0 = setup_.dynamics.v0;
  if (comm_.rank() != 0 || v0.size() != Eigen::Index(n_free_)) return;
  auto ys = structure_range_.view(y0);
  for (std::size_t i = 0; i < n_free_; ++i) ys[n_free_ + i] += v0(Eigen::Index(i));
}

double DistributedCoupledModel::fluid_stable_step(double t, std::span<const double> y) const {
  mesh_state(y, true);
  return fluid_->stable_step(t, y.subspan(0, fluid_->size()));
}

double DistributedCoupledModel::stable_step(double t, std::span<const double> y) const {
  return std::min(fluid_stable_step(t, y), omega_max_ > 0 ? 1.0 / omega_max_ : INFINITY);
}

std::vector<std::string> DistributedCoupledModel::diagnostic_names() const { return diagnostic_columns(probes_); }

// The serial diagnostics on rank 0, broadcast.
void DistributedCoupledModel::diagnostics(double, std::span<const double> y, std::span<double> out) const {
  std::vector<double> d(out.size(), 0.0);
  if (comm_.rank() == 0) {
    const auto ys = structure_range_.view(y);
    diagnostic_values(dyn_->structure_kinetic_energy(ys), dyn_->structure_strain_energy(ys), work_.view(y)[0],
                      probes_, ys, d);
  }
  MPI_Bcast(d.data(), int(d.size()), MPI_DOUBLE, 0, comm_.comm());
  std::copy(d.begin(), d.end(), out.begin());
}

void DistributedCoupledModel::summarize(double t, std::span<const double> y, Summary& s) const {
  std::vector<double> d(diagnostic_names().size());
  diagnostics(t, y, d);
  summarize_run(d, probes_, *map_, fluid_stable_step(t, y), omega_max_ > 0 ? 1.0 / omega_max_ : INFINITY,
                omega_max_, s);
  if (!steady_history_.empty()) {  // the serial summary's steady_* values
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

std::vector<FieldFile> DistributedCoupledModel::field_files(double t, std::span<const double> y) const {
  const std::vector<double> fluid = fluid_->gather_on_rank0(y.subspan(0, fluid_->size()));
  // The mesh block as (global node, x, y, z) per entry, gathered on rank 0.
  const auto xm = mesh_.view(y);
  std::vector<double> mine(4 * mesh_global_.size());
  for (std::size_t f = 0; f < mesh_global_.size(); ++f) {
    mine[4 * f] = double(mesh_global_[f]);
    for (std::size_t k = 0; k < 3; ++k) mine[4 * f + 1 + k] = xm[3 * f + k];
  }
  const int n = int(mine.size()), ranks = comm_.size();
  std::vector<int> counts(static_cast<std::size_t>(ranks)), offsets(static_cast<std::size_t>(ranks), 0);
  MPI_Gather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, comm_.comm());
  for (int r = 1; r < ranks; ++r) offsets[std::size_t(r)] = offsets[std::size_t(r - 1)] + counts[std::size_t(r - 1)];
  std::vector<double> all(comm_.rank() == 0 ? std::size_t(offsets.back() + counts.back()) : 0);
  MPI_Gatherv(mine.data(), n, MPI_DOUBLE, all.data(), counts.data(), offsets.data(), MPI_DOUBLE, 0, comm_.comm());
  std::vector<FieldFile> files;
  parallel::all_or_none(comm_, [&] {
    if (comm_.rank() != 0 || !writer_) return;
    const CoupledModel& w = *writer_;
    std::vector<double> ygv(w.layout().size(), 0.0);
    const std::span<double> yg(ygv);
    const auto yf = w.fluid_range().view(yg);
    if (fluid.size() != yf.size()) throw std::logic_error("coupled field files: the gathered fluid is not the serial one");
    std::copy(fluid.begin(), fluid.end(), yf.begin());
    const auto ys = structure_range_.view(y);
    std::copy(ys.begin(), ys.end(), w.structure_range().view(yg).begin());
    w.work_block().view(yg)[0] = work_.view(y)[0];
    // The serial mesh block: the spring mesh's free nodes (global ids) in its order.
    const auto& free = w.springs().free_nodes();
    std::map<int, std::size_t> entry;
    for (std::size_t f = 0; f < free.size(); ++f) entry.emplace(free[f], f);
    auto xg = w.mesh_block().view(yg);
    if (all.size() != 4 * free.size()) throw std::logic_error("coupled field files: the gathered mesh is not the serial one");
    for (std::size_t j = 0; j < all.size(); j += 4) {
      const std::size_t f = entry.at(int(all[j]));
      for (std::size_t k = 0; k < 3; ++k) xg[3 * f + k] = all[j + 1 + k];
    }
    files = w.field_files(t, yg);
  });
  return files;
}

}  // namespace dela::coupled
