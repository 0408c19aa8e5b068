// Under mpiexec -n 2 and -n 3 (label mpi): the coupled aeroelastic model on ranks
// (coupled/distributed_model.hpp) gives the serial answer. Each rank also builds the serial
// CoupledModel of the same case and compares, by global id, its owned fluid dofs and free mesh
// nodes, and on rank 0 the structure (q, v) and W_e:
//   - the right-hand side at a deformed, moving state (the plate displaced and moving in its
//     first mode, so the wall, the Shepard guess across ranks, the spring sweeps and the loads
//     all matter) to 1e-13 relative per block;
//   - 30 steps of the fixed-step native 4-stage scheme (dissipation frozen) to 1e-12 relative
//     per block (sums of the fluid in another order: round-off, not bit for bit), with the
//     plate's motion itself far above that (the control);
//   - the stable-step hint equals the serial one;
//   - a negative density on the last rank only is a RecoverableStateError on every rank;
//   - the ONERA M6 plate wing on a coarse mesh (890 nodes): the rhs, its explicit and its
//     implicit part at t = 0 and at a displaced plate in a perturbed flow;
//   - the box periodic in the span (a periodic dof: one fluid dof, two mesh nodes moving
//     apart): the rhs to 1e-13 and 30 native-scheme steps to 1e-12, as above.
// The case: a 1 m x 1 m simply supported thick plate (von Karman, lumped mass) as the floor of
// a fluid box [0,1]^2 x [0,0.5] (9 x 9 x 5 nodes), far field elsewhere, M = 0.5.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/case_runner.hpp"
#include "core/config.hpp"
#include "core/errors.hpp"
#include "core/integrator.hpp"
#include "core/registry.hpp"
#include "coupled/coupled_config.hpp"
#include "coupled/distributed_model.hpp"
#include "parallel/communicator.hpp"

namespace dela::coupled {
namespace {

const char* kBox =
    "[case]\nmodel = coupled\nanalysis = transient\n[run]\nt_end = 1e-3\n"
    "[integrator]\nmethod = erk\n"
    "[coupled]\nrho_inf = 1.2\na_inf = 3400\nupper_groups = zmin\n"
    "[euler]\nmach = 0.5\nthreads = 1\n"
    "[euler_mesh]\nbox_n = 8, 8, 4\nbox_lo = 0, 0, 0\nbox_hi = 1, 1, 0.5\n"
    "[euler_boundary]\nzmin = wall\nxmin = farfield\nxmax = farfield\nymin = farfield\nymax = farfield\n"
    "zmax = farfield\n"
    "[plate_fe]\nstructure = von-karman-global\nn_chord = 4\nn_span = 4\nE = 7e10\nnu = 0.3\nrho = 2700\n"
    "thickness = 0.05\nmass = lumped\nsupports = root, tip: uz, ry, uy; leading, trailing: uz, rx, ux\n"
    "probe = centre\ninitial = mode_velocity\ninitial_mode = 1\ninitial_velocity = 20.0\n";

Config box_config() { return load_case(RawConfig::from_text(kBox, "box")); }

// Worst relative differences of the distributed state (or rhs) from the serial one, per block:
// fluid and mesh over their owned entries (relative to the block's max |serial|), structure and
// W_e on rank 0; maxima over the ranks.
struct Diff {
  double fluid = 0, mesh = 0, structure = 0, work = 0;
};

double block_max(std::span<const double> v) {
  double m = 0;
  for (double a : v) m = std::max(m, std::abs(a));
  return m;
}

Diff compare(const DistributedCoupledModel& d, std::span<const double> yd, const CoupledModel& s,
             std::span<const double> ys) {
  const parallel::Communicator& comm = d.fluid().comm();
  Diff r;
  const auto& plan = d.fluid().part().plan;
  const int nv = d.fluid().nvar();
  // Fluid: U and V of the owned dofs (the serial fluid layout: U per dof, then V per dof).
  const auto sf = s.fluid_range().view(ys);
  const auto Us = s.fluid().fluid_block().view(sf), Vs = s.fluid().volume_block().view(sf);
  const auto Ud = d.fluid().fluid_block().view(yd), Vd = d.fluid().volume_block().view(yd);
  const double su = block_max(Us), sv = block_max(Vs);
  for (int l = 0; l < plan.n_owned; ++l) {
    const auto g = std::size_t(plan.global[std::size_t(l)]);
    for (int k = 0; k < nv; ++k)
      r.fluid = std::max(r.fluid, std::abs(Ud[std::size_t(l * nv + k)] - Us[g * std::size_t(nv) + std::size_t(k)]) / su);
    r.fluid = std::max(r.fluid, std::abs(Vd[std::size_t(l)] - Vs[g]) / sv);
  }
  // Mesh: the free positions (or velocities) of the owned free nodes.
  const auto Ms = s.mesh_block().view(ys), Md = d.mesh_block().view(yd);
  const double sm = block_max(Ms);
  for (std::size_t f = 0; f < d.mesh_block_nodes().size(); ++f) {
    const auto i = std::size_t(s.springs().free_index(d.mesh_block_nodes()[f]));
    for (std::size_t k = 0; k < 3; ++k) r.mesh = std::max(r.mesh, std::abs(Md[3 * f + k] - Ms[3 * i + k]) / sm);
  }
  if (comm.rank() == 0) {
    const auto Ss = s.structure_range().view(ys), Sd = d.structure_range().view(yd);
    const double ss = block_max(Ss);
    for (std::size_t i = 0; i < Ss.size(); ++i) r.structure = std::max(r.structure, std::abs(Sd[i] - Ss[i]) / ss);
    const double ws = s.work_block().view(ys)[0], wd = d.work_block().view(yd)[0];
    r.work = std::abs(wd - ws) / std::max(std::abs(ws), 1e-300);
  }
  r.fluid = comm.max(r.fluid), r.mesh = comm.max(r.mesh), r.structure = comm.max(r.structure), r.work = comm.max(r.work);
  return r;
}

struct Pair {
  parallel::Communicator comm;
  std::unique_ptr<CoupledModel> serial;
  DistributedCoupledModel dist;
  std::vector<double> ys = std::vector<double>(serial->size()), yd = std::vector<double>(dist.size());
  explicit Pair(const Config& c = box_config()) : serial(make_coupled_model(c)), dist(serial->setup(), comm) {
    serial->initial_state(ys);
    dist.initial_state(yd);
  }
};

// The plate displaced by a multiple of its (initial) modal velocity: a deformed wall.
void displace(Pair& p, double tau) {
  const std::size_t n = p.serial->setup().structure->num_free();
  auto qs = p.serial->structure_range().view(std::span<double>(p.ys));
  for (std::size_t i = 0; i < n; ++i) qs[i] = tau * qs[n + i];
  if (p.comm.rank() == 0) {
    auto qd = p.dist.structure_range().view(std::span<double>(p.yd));
    for (std::size_t i = 0; i < n; ++i) qd[i] = tau * qd[n + i];
  }
}

// The ONERA M6 plate wing (input/coupled_m6_plate_wing.cfg) on a coarse mesh: a closed wall
// sorted into both plate sides, wall nodes offset from the mid-surface (the fairing), a symmetry
// plane and a far-field half sphere.
Config wing_config() {
  RawConfig raw = RawConfig::from_file(DELA_SOURCE_DIR "/input/coupled_m6_plate_wing.cfg");
  raw.set("euler_mesh.h", "4", "test");
  raw.set("coupled_wing.far_field", "8", "test");
  return load_case(raw);
}

// The fluid's conservative variables scaled by 1 + eps sin(5 g + k) (g the global dof, k the
// component) in both models: a non-uniform flow, the same in both.
void perturb_fluid(Pair& p, double eps) {
  const int nv = p.dist.fluid().nvar();
  auto Us = p.serial->fluid().fluid_block().view(p.serial->fluid_range().view(std::span<double>(p.ys)));
  for (std::size_t i = 0; i < Us.size(); ++i) Us[i] *= 1 + eps * std::sin(double(5 * (i / std::size_t(nv)) + i % std::size_t(nv)));
  auto Ud = p.dist.fluid().fluid_block().view(std::span<double>(p.yd));
  const auto& plan = p.dist.fluid().part().plan;
  for (int l = 0; l < plan.n_owned; ++l)
    for (int k = 0; k < nv; ++k)
      Ud[std::size_t(l * nv + k)] *= 1 + eps * std::sin(double(5 * plan.global[std::size_t(l)] + k));
}

TEST(MpiCoupled, WingRhsIsTheSerialOne) {
  Pair p(wing_config());
  // t = 0 (freestream, the plate moving in mode 1), then the plate displaced and the flow
  // perturbed: a pressure switch and fourth difference that vary from node to node (the case's
  // symmetric dissipation, which a part must get right on its two ghost rings).
  for (double tau : {0.0, 2e-3}) {
    displace(p, tau);
    if (tau > 0) perturb_fluid(p, 1e-3);
    std::vector<double> fs(p.ys.size()), fd(p.yd.size());
    p.serial->rhs(0.0, p.ys, fs);
    p.dist.rhs(0.0, p.yd, fd);
    const Diff d = compare(p.dist, fd, *p.serial, fs);
    p.serial->rhs_explicit(0.0, p.ys, fs);
    p.dist.rhs_explicit(0.0, p.yd, fd);
    const Diff e = compare(p.dist, fd, *p.serial, fs);
    p.serial->rhs_implicit(0.0, p.ys, fs);
    p.dist.rhs_implicit(0.0, p.yd, fd);
    const Diff i = compare(p.dist, fd, *p.serial, fs);
    if (p.comm.rank() == 0)
      std::printf("[mpi] %d ranks, wing rhs (q = %g v): fluid %.3g, mesh %.3g, structure %.3g, W_e %.3g; "
                  "explicit part: fluid %.3g, structure %.3g; implicit part: structure %.3g\n",
                  p.comm.size(), tau, d.fluid, d.mesh, d.structure, d.work, e.fluid, e.structure, i.structure);
    // The fluid: sums of the fluid's fluxes in the local edge order. Measured: the same absolute
    // difference (~3e-7 in units of dU/dt) at both states, 1.3e-12 of max |dU/dt| at t = 0
    // (3.7e5, the moving wall only) and 1e-13 of the perturbed state's 2.5e6; before the fix of
    // issue 15's wing defect (the parts ran the edge form of the dissipation) it was 0.13.
    EXPECT_LE(d.fluid, tau > 0 ? 2e-13 : 2e-12);
    EXPECT_LE(e.fluid, tau > 0 ? 2e-13 : 2e-12);
    EXPECT_LE(d.mesh, 1e-13);
    EXPECT_LE(d.structure, 1e-13);
    EXPECT_LE(d.work, 1e-13);
    EXPECT_LE(e.structure, 1e-13);
    EXPECT_LE(i.structure, 1e-13);
  }
  EXPECT_EQ(p.dist.stable_step(0.0, p.yd), p.serial->stable_step(0.0, p.ys));
}

TEST(MpiCoupled, InitialStateIsTheSerialOne) {
  Pair p;
  const Diff d = compare(p.dist, p.yd, *p.serial, p.ys);
  EXPECT_EQ(d.fluid, 0.0);
  EXPECT_EQ(d.mesh, 0.0);
  EXPECT_EQ(d.structure, 0.0);
}

TEST(MpiCoupled, RhsOfADeformedMovingStateIsTheSerialOne) {
  Pair p;
  displace(p, 2e-4);  // ~ 4 mm at 20 m/s: 8 % of the plate thickness
  std::vector<double> fs(p.ys.size()), fd(p.yd.size());
  p.serial->rhs(0.0, p.ys, fs);
  p.dist.rhs(0.0, p.yd, fd);
  const Diff d = compare(p.dist, fd, *p.serial, fs);
  const long bytes = p.dist.halo_bytes_per_rhs(), all = p.comm.sum(bytes);
  if (p.comm.rank() == 0)
    std::printf("[mpi] %d ranks, coupled rhs: fluid %.3g, mesh %.3g, structure %.3g, W_e %.3g; sent per rhs: "
                "%ld bytes on rank 0, %ld in all\n", p.comm.size(), d.fluid, d.mesh, d.structure, d.work, bytes, all);
  EXPECT_LE(d.fluid, 1e-13);
  EXPECT_LE(d.mesh, 1e-13);
  EXPECT_LE(d.structure, 1e-13);
  EXPECT_LE(d.work, 1e-13);
  EXPECT_EQ(p.dist.stable_step(0.0, p.yd), p.serial->stable_step(0.0, p.ys));
}

// 30 steps of the fixed-step native scheme in both models; prints and returns the differences,
// with the control: how far the plate moved (relative, as the differences are) and the mesh
// nodes (absolute, in m).
struct RunDiff {
  Diff d;
  double moved = 0, mesh_moved = 0;
};

RunDiff native_run(Pair& p, const char* what) {
  const double dt = 0.5 * p.serial->stable_step(0.0, p.ys), t_end = 30 * dt;
  const std::vector<double> y0 = p.ys;
  auto integrate = [&](Model& m, std::vector<double>& y) {
    const std::string text = "[case]\nmodel = verification_ode\n[run]\nt_end = " + exact_real(t_end) +
                             "\n[integrator]\nmethod = multistage\ntable = SEBER_BENDIKSEN_4STAGE\ndt = " +
                             exact_real(dt) + "\n";
    auto integ = registry().integrators().make(load_case(RawConfig::from_text(text, "test")));
    integ->init(m, 0.0, y, 0.0);
    integ->set_stop_time(t_end);
    integ->advance(t_end, y);
  };
  integrate(*p.serial, p.ys);
  integrate(p.dist, p.yd);
  RunDiff r{compare(p.dist, p.yd, *p.serial, p.ys)};
  const auto s1 = p.serial->structure_range().view(std::span<const double>(p.ys));
  const auto s0 = p.serial->structure_range().view(std::span<const double>(y0));
  for (std::size_t i = 0; i < s1.size(); ++i) r.moved = std::max(r.moved, std::abs(s1[i] - s0[i]) / block_max(s1));
  const auto m1 = p.serial->mesh_block().view(std::span<const double>(p.ys));
  const auto m0 = p.serial->mesh_block().view(std::span<const double>(y0));
  for (std::size_t i = 0; i < m1.size(); ++i) r.mesh_moved = std::max(r.mesh_moved, std::abs(m1[i] - m0[i]));
  if (p.comm.rank() == 0)
    std::printf("[mpi] %d ranks, %s, native scheme, 30 steps of %.3g s: fluid %.3g, mesh %.3g, structure %.3g, "
                "W_e %.3g (structure moved %.3g relative, mesh nodes up to %.3g m)\n",
                p.comm.size(), what, dt, r.d.fluid, r.d.mesh, r.d.structure, r.d.work, r.moved, r.mesh_moved);
  return r;
}

// Every block to 1e-12 (the fluid's sums in another order), the plate and the mesh moved.
void expect_native_run_is_serial(Pair& p, const char* what) {
  const RunDiff r = native_run(p, what);
  EXPECT_LE(r.d.fluid, 1e-12);
  EXPECT_LE(r.d.mesh, 1e-12);
  EXPECT_LE(r.d.structure, 1e-12);
  EXPECT_LE(r.d.work, 1e-12);
  EXPECT_GT(r.moved, 1e-3);
  EXPECT_GT(r.mesh_moved, 1e-6);
}

TEST(MpiCoupled, NativeSchemeRunGivesTheSerialAnswer) {
  Pair p;
  expect_native_run_is_serial(p, "box");
}

// The box periodic in y (the span), its ymin and ymax groups gone: the periodic images at
// y = 0 and y = 1 are one fluid dof but two mesh nodes, each moved by its own springs.
Config periodic_box_config() {
  std::string text = kBox;
  const std::string sides = "ymin = farfield\nymax = farfield\n", mesh = "[euler_mesh]\n";
  text.erase(text.find(sides), sides.size());
  text.insert(text.find(mesh) + mesh.size(), "box_periodic = y\n");
  const std::string mode = "initial_mode = 1";
  text.replace(text.find(mode), mode.size(), "initial_mode = 2");
  return load_case(RawConfig::from_text(text, "periodic box"));
}

// Mesh nodes on this rank that are a second (or later) image of a ghost dof the part also
// holds another image of: the values the node-level exchange exists for.
long second_images_of_ghosts(const DistributedCoupledModel& d) {
  const auto& part = d.fluid().part();
  std::vector<int> held(std::size_t(part.plan.n_local()), 0);
  long n = 0;
  for (int dof : part.local.dof)
    if (++held[std::size_t(dof)] > 1 && dof >= part.plan.n_owned) ++n;
  return n;
}

// The periodic box on ranks: the rhs at a deformed, moving state and 30 native-scheme steps
// give the serial answer. The two images of a periodic dof get different velocities (checked
// on the serial model: otherwise a dof-level exchange, one value per dof, would pass too), and
// some ranks hold both images of a ghost dof.
TEST(MpiCoupled, PeriodicBoxGivesTheSerialAnswer) {
  Pair p(periodic_box_config());
  const fem::SimplexMesh& m = p.serial->fluid().mesh();
  ASSERT_LT(std::size_t(m.num_dofs), m.num_nodes());
  EXPECT_GT(p.comm.sum(second_images_of_ghosts(p.dist)), 0L);
  displace(p, 2e-4);
  std::vector<double> fs(p.ys.size()), fd(p.yd.size());
  p.serial->rhs(0.0, p.ys, fs);
  p.dist.rhs(0.0, p.yd, fd);
  const Diff d = compare(p.dist, fd, *p.serial, fs);
  // Control: the largest velocity difference between two images of one dof (serial mesh state).
  std::vector<double> x, v;
  p.serial->mesh_state(p.ys, x, v);
  std::vector<int> first(std::size_t(m.num_dofs), -1);
  double image_split = 0, vmax = 0;
  for (std::size_t n = 0; n < m.num_nodes(); ++n) {
    int& f = first[std::size_t(m.dof[n])];
    for (std::size_t k = 0; k < 3; ++k) {
      vmax = std::max(vmax, std::abs(v[3 * n + k]));
      if (f >= 0) image_split = std::max(image_split, std::abs(v[3 * n + k] - v[3 * std::size_t(f) + k]));
    }
    if (f < 0) f = int(n);
  }
  const long bytes = p.dist.halo_bytes_per_rhs(), all = p.comm.sum(bytes);
  if (p.comm.rank() == 0)
    std::printf("[mpi] %d ranks, periodic box rhs: fluid %.3g, mesh %.3g, structure %.3g, W_e %.3g (images of a dof "
                "differ by up to %.3g of max |v|); sent per rhs: %ld bytes on rank 0, %ld in all\n",
                p.comm.size(), d.fluid, d.mesh, d.structure, d.work, image_split / vmax, bytes, all);
  EXPECT_GT(image_split, 1e-3 * vmax);
  EXPECT_LE(d.fluid, 1e-13);
  EXPECT_LE(d.mesh, 1e-13);
  EXPECT_LE(d.structure, 1e-13);
  EXPECT_LE(d.work, 1e-13);
  EXPECT_EQ(p.dist.stable_step(0.0, p.yd), p.serial->stable_step(0.0, p.ys));
  expect_native_run_is_serial(p, "periodic box");
}

// coupled.start = steady on ranks: the pseudo-time steps of relax_to_steady record the serial
// fluid and structure residuals (global norms: round-off), and both stop alike (here at
// max_steps, unconverged: a SolverError on every rank). The box with a load: 1 % over p_inf
// below the plate (coupled.lower_pressure) and the flow at 2 deg into the wall. (The box as it
// is has no steady problem: at rest in the uniform flow parallel to the wall the steady state
// is the start, its loads are 2e-11 N and its fluid residual |dU/dt| 6e-6 against |U| 7e5,
// round-off that two partitions sum differently: the 0.436 serial against 0.396 on 2 ranks
// issue 15 recorded for the first pseudo-step were two ratios of round-off.)
void steady_start_marches_as_the_serial_one(SteadyStructure mode) {
  RawConfig raw = RawConfig::from_text(kBox, "box");
  raw.set("coupled.lower_pressure", "1.01", "test");
  raw.set("euler.alpha_deg", "-2", "test");
  Pair p(load_case(raw));
  CoupledModel::SteadyOptions o{1.0, 0.5, 1e-14, 20};
  o.structure = mode;
  o.static_steps = 20;  // the plate moves within the 20 steps (the box's gentle load allows it)
  EXPECT_THROW(p.serial->relax_to_steady(o), SolverError);
  EXPECT_THROW(p.dist.relax_to_steady(o), SolverError);
  const auto& a = p.serial->steady_history();
  const auto& b = p.dist.steady_history();
  ASSERT_EQ(a.size(), b.size());
  double worst = 0, worst_t = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    worst = std::max(worst, std::abs(a[i].fluid_residual - b[i].fluid_residual) / std::max(a[i].fluid_residual, 1e-300));
    if (a[i].structure_residual > 0)
      worst = std::max(worst, std::abs(a[i].structure_residual - b[i].structure_residual) / a[i].structure_residual);
    // Both take the fluid's CFL step here (8.8e-6 s against 1/omega_max = 1.5e-5 s), a global
    // min (exact) of numbers of the mesh positions, which the ranks hold to round-off: the
    // relaxed plate barely moves in 20 steps and the step stayed bit-equal; the quasi-static
    // plate moves at once, and the step follows its positions to 1e-16
    worst_t = std::max(worst_t, std::abs(a[i].t - b[i].t) / std::max(a[i].t, 1e-300));
    if (mode == SteadyStructure::relax) {
      EXPECT_EQ(a[i].t, b[i].t);
    }
  }
  // quasi-static: the pseudo-time sums 20 steps, each a min of geometric numbers that carry the
  // positions' round-off, of the size the residuals show (<= 1.4e-14 on this box; measured
  // 0 on 2 ranks, 1.3e-16 on 3)
  EXPECT_LE(worst_t, 1e-13);
  if (p.comm.rank() == 0)
    std::printf("[mpi] %d ranks, steady start (%s), %zu pseudo-steps: worst relative residual difference %.3g, "
                "pseudo-time %.3g (fluid residual %.3g -> %.3g, structure %.3g -> %.3g)\n", p.comm.size(),
                mode == SteadyStructure::relax ? "relax" : "quasi-static", a.size(), worst, worst_t,
                a[1].fluid_residual, a.back().fluid_residual, a[1].structure_residual, a.back().structure_residual);
  EXPECT_LE(worst, 1e-12);
  EXPECT_LT(a.back().fluid_residual, 0.999);  // the march moves
  EXPECT_LT(a.back().structure_residual, 0.999);
}

// Both for the relaxed structure and for the quasi-static one (its rates from K0^-1 (F - f(q))
// on rank 0, at the fluid's step).
TEST(MpiCoupled, SteadyStartMarchesAsTheSerialOne) {
  for (const SteadyStructure mode : {SteadyStructure::relax, SteadyStructure::quasi_static}) {
    SCOPED_TRACE(mode == SteadyStructure::relax ? "relax" : "quasi_static");
    steady_start_marches_as_the_serial_one(mode);
  }
}

TEST(MpiCoupled, ANonPhysicalStateOnOneRankIsRecoverableOnEvery) {
  Pair p;
  if (p.comm.rank() == p.comm.size() - 1) p.dist.fluid().fluid_block().view(std::span<double>(p.yd))[0] = -1.0;
  std::vector<double> f(p.yd.size());
  EXPECT_THROW(p.dist.rhs(0.0, p.yd, f), RecoverableStateError);
}

}  // namespace
}  // namespace dela::coupled
