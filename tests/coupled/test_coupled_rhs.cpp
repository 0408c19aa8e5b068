// The coupled right-hand side (coupled/coupled_model.hpp) on a flat plate in the wall of a box:
// the power of the follower loads against the power of the wall pressure on the moving fluid
// wall, the geometric conservation law through the whole coupled rhs (a uniform flow over a
// plate in motion stays uniform), and E_tot - W_e constant for an undamped structure.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/errors.hpp"
#include "coupled/coupled_model.hpp"
#include "euler/symmetry.hpp"
#include "fem/simplex_box.hpp"

namespace dela::coupled {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kGamma = 1.4, kRho = 1.2, kP = 1e5;

std::vector<double> freestream(double u) {
  return {kRho, kRho * u, 0.0, 0.0, kP / (kGamma - 1) + 0.5 * kRho * u * u};
}

// Simply supported 1 m x 1 m aluminium plate at z = 0, n x n cells.
std::shared_ptr<const plate::PlateStructure> plate(int n, plate::Kinematics k) {
  fem::PlanformSpec p;
  p.n_chord = p.n_span = n;
  plate::PlateSetup s;
  s.mesh = fem::planform_mesh(p);
  s.section = plate::isotropic_section(7e10, 0.3, 2700, 0.01, 5.0 / 6.0);
  s.kinematics = k;
  s.fixed.assign(s.mesh.num_nodes(), std::array<bool, 6>{});
  for (int nd : s.mesh.set("boundary")) s.fixed[std::size_t(nd)] = {true, true, true, false, false, true};
  return std::make_shared<const plate::PlateStructure>(s);
}

// Fluid box [0,1]^2 x [0,0.5] over the plate; zmin is the mapped (upper) wall.
CoupledSetup setup(int nf, int ns, plate::Kinematics k, const std::string& wall_bc, double u) {
  CoupledSetup c;
  fem::BoxSpec b;
  b.dim = 3;
  b.n = {nf, nf, std::max(2, nf / 2)};
  b.hi = {1, 1, 0.5};
  c.fluid.mesh = fem::box_mesh(b);
  c.fluid.gamma = kGamma;
  c.fluid.threads = 1;
  c.fluid.w_inf = freestream(u);
  for (const char* g : {"xmin", "xmax", "ymin", "ymax", "zmax"}) c.fluid.boundary[g] = "farfield";
  c.fluid.boundary["zmin"] = wall_bc;
  c.structure = plate(ns, k);
  c.map.upper_groups = {"zmin"};
  return c;
}

// A smooth structural field: w = a sin(pi x) sin(pi y) (+ in-plane and rotation parts).
Eigen::VectorXd shape(const plate::PlateStructure& s, double a, double b) {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(Eigen::Index(s.num_free()));
  for (std::size_t n = 0; n < s.mesh().num_nodes(); ++n) {
    const double x = s.mesh().nodes[n].x(), y = s.mesh().nodes[n].y();
    const double val[6] = {b * x * (1 - x) * y, -b * y * (1 - y), a * std::sin(kPi * x) * std::sin(kPi * y),
                           a * kPi * std::sin(kPi * x) * std::cos(kPi * y), -a * kPi * std::cos(kPi * x) * std::sin(kPi * y), 0};
    for (int k = 0; k < 6; ++k)
      if (s.free_index(int(n), k) >= 0) q(s.free_index(int(n), k)) = val[k];
  }
  return q;
}

void set_structure(const CoupledModel& m, std::vector<double>& y, const Eigen::VectorXd& q, const Eigen::VectorXd& v) {
  auto ys = m.structure_range().view(std::span<double>(y));
  const std::size_t n = std::size_t(q.size());
  for (std::size_t i = 0; i < n; ++i) ys[i] = q(Eigen::Index(i)), ys[n + i] = v(Eigen::Index(i));
}

// Relative difference of the load power F . v and the fluid wall power for a non-uniform
// pressure at rest, a deflected plate and a velocity field.
double power_mismatch(int nf, int ns) {
  auto c = setup(nf, ns, plate::Kinematics::corotational, "wall", 0.0);
  c.fluid.initial = [](double, const double* x, double* W) {
    const double p = kP * (1.0 + 0.2 * std::sin(2.0 * x[0] + 1.0) * std::cos(1.5 * x[1]));
    W[0] = kRho, W[1] = W[2] = W[3] = 0.0, W[4] = p / (kGamma - 1);
  };
  CoupledModel m(c);
  std::vector<double> y(m.layout().size());
  m.initial_state(y);
  const auto& s = m.structure().structure();
  const Eigen::VectorXd q = shape(s, 0.01, 0.002), v = shape(s, 1.0, 0.3);
  set_structure(m, y, q, v);
  Eigen::VectorXd F;
  m.wall_loads(0.0, y, F);
  const double Ps = F.dot(v), Pf = m.fluid_wall_power(0.0, y);
  EXPECT_GT(std::abs(Pf), 1e3);
  return std::abs(Ps - Pf) / std::abs(Pf);
}

TEST(CoupledRhs, LoadPowerEqualsFluidWallPowerToDiscretizationError) {
  // Equal fluid and structural wall meshes give equal powers to round-off; unequal ones (here)
  // differ by the interpolation between the two surface meshes, which falls with h.
  const double coarse = power_mismatch(4, 3), fine = power_mismatch(8, 6);
  std::printf("power mismatch: coarse %.3e, fine %.3e, ratio %.2f\n", coarse, fine, coarse / fine);
  EXPECT_GT(std::log2(coarse / fine), 1.8);  // second order in h (P1 interpolation)
  EXPECT_LT(fine, 0.05);
}

// Classical RK4 with a fixed step on the whole coupled system.
void rk4(CoupledModel& m, std::vector<double>& y, double dt, int steps) {
  const std::size_t n = y.size();
  std::vector<double> k1(n), k2(n), k3(n), k4(n), z(n);
  for (int s = 0; s < steps; ++s) {
    const double t = s * dt;
    m.rhs(t, y, k1);
    for (std::size_t i = 0; i < n; ++i) z[i] = y[i] + 0.5 * dt * k1[i];
    m.rhs(t + 0.5 * dt, z, k2);
    for (std::size_t i = 0; i < n; ++i) z[i] = y[i] + 0.5 * dt * k2[i];
    m.rhs(t + 0.5 * dt, z, k3);
    for (std::size_t i = 0; i < n; ++i) z[i] = y[i] + dt * k3[i];
    m.rhs(t + dt, z, k4);
    for (std::size_t i = 0; i < n; ++i) y[i] += dt / 6.0 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
  }
}

TEST(CoupledRhs, UniformFlowOverAMovingPlateStaysUniform) {
  // Far-field conditions everywhere (the mapped wall moves but imposes no slip), so the exact
  // solution is the uniform flow: only the GCL is tested, through the whole coupled rhs.
  auto c = setup(4, 3, plate::Kinematics::corotational, "farfield", 150.0);
  c.side_pressure = {0.0, kP};  // the lower side at the freestream pressure: no net load
  CoupledModel m(c);
  std::vector<double> y(m.layout().size());
  m.initial_state(y);
  const auto& s = m.structure().structure();
  set_structure(m, y, Eigen::VectorXd::Zero(Eigen::Index(s.num_free())), shape(s, 20.0, 5.0));
  rk4(m, y, 2e-6, 25);
  std::vector<double> x, v, W;
  m.mesh_state(y, x, v);
  double moved = 0;
  for (std::size_t i = 0; i < x.size(); ++i) moved = std::max(moved, std::abs(x[i] - m.fluid().mesh().x[i]));
  EXPECT_GT(moved, 5e-4);
  m.fluid().recover(50e-6, m.fluid_range().view(std::span<const double>(y)), W);
  const auto w = freestream(150.0);
  double err = 0;
  for (std::size_t i = 0; i < W.size(); ++i) err = std::max(err, std::abs(W[i] - w[i % 5]) / std::abs(w[4]));
  EXPECT_LT(err, 1e-12);
}

// E_tot - W_e over a short undamped run (plate released with a velocity in quiescent air):
// constant up to the RK4 error, which over this run is below round-off of E_tot (a wrong sign
// or factor of W_e would leave a drift of the order of the change of E_tot).
double energy_drift(double dt, int steps, plate::Kinematics k, double* dE) {
  auto c = setup(4, 3, k, "wall", 0.0);
  c.side_pressure = {0.0, kP};
  CoupledModel m(c);
  std::vector<double> y(m.layout().size());
  m.initial_state(y);
  const auto& s = m.structure().structure();
  set_structure(m, y, Eigen::VectorXd::Zero(Eigen::Index(s.num_free())), shape(s, 20.0, 0.0));
  std::vector<double> d0(5), d1(5);
  m.diagnostics(0.0, y, d0);
  rk4(m, y, dt, steps);
  m.diagnostics(dt * steps, y, d1);
  *dE = std::abs(d1[2] - d0[2]);
  return std::abs(d1[4] - d0[4]);
}

TEST(CoupledRhs, TotalEnergyMinusWorkIsConstantWithoutDamping) {
  for (auto k : {plate::Kinematics::linear, plate::Kinematics::corotational, plate::Kinematics::von_karman_global}) {
    double dE = 0;
    const double d = energy_drift(4e-7, 40, k, &dE);
    std::printf("%s: |dE_tot| %.4e J, |d(E_tot - W_e)| %.3e J\n", plate::kinematics_name(k).c_str(), dE, d);
    EXPECT_GT(dE, 1e-3);       // the fluid does work on the plate
    EXPECT_LT(d, 1e-9 * dE);   // E_tot - W_e constant
  }
}

TEST(CoupledRhs, AWallPushedThroughTheMeshIsARecoverableError) {
  // The plate deflected by 0.6 m into a 0.5 m high box (interior nodes still at x0): cells invert.
  CoupledModel m(setup(4, 3, plate::Kinematics::linear, "wall", 0.0));
  std::vector<double> y(m.layout().size()), ydot(m.layout().size());
  m.initial_state(y);
  const auto& s = m.structure().structure();
  m.rhs(0.0, y, ydot);  // the undeformed state is fine
  set_structure(m, y, shape(s, 0.6, 0.0), Eigen::VectorXd::Zero(Eigen::Index(s.num_free())));
  EXPECT_THROW(m.rhs(0.0, y, ydot), RecoverableStateError);
}

// strong_symmetry (euler/symmetry.hpp) on the box with ymin a symmetry plane meeting the wall at
// the plate's edge y = 0: a non-uniform flow (a velocity with a y component everywhere) over a
// deflected, moving plate. With it the momentum rate normal to the plane is zero at every
// symmetry dof (round-off of the rates' scale) and every other rate is the weak condition's to
// the bit; without it that normal rate is a few % of the momentum rates (measured 4.5 %).
TEST(CoupledRhs, StrongSymmetryRemovesOnlyTheNormalMomentumRateAtSymmetryDofs) {
  auto make = [](bool strong) {
    auto c = setup(4, 4, plate::Kinematics::corotational, "wall", 0.3);
    c.fluid.boundary["ymin"] = "symmetry";
    c.fluid.initial = [](double, const double* x, double* W) {
      const double u = 0.3 * 340.0, v = 20.0 * std::sin(3.0 * x[0] + 1.0), w = 5.0 * x[2];
      W[0] = kRho, W[1] = kRho * u, W[2] = kRho * v, W[3] = kRho * w;
      W[4] = kP / (kGamma - 1) + 0.5 * kRho * (u * u + v * v + w * w);
    };
    c.strong_symmetry = strong;
    return std::make_unique<CoupledModel>(std::move(c));
  };
  auto weak = make(false), strong = make(true);
  std::vector<double> y(weak->size());
  weak->initial_state(y);
  const auto& s = *weak->setup().structure;
  set_structure(*weak, y, shape(s, 0.01, 0.001), shape(s, 0.5, 0.05));
  std::vector<double> fw(y.size()), fs(y.size());
  weak->rhs(0.0, y, fw);
  strong->rhs(0.0, y, fs);
  const auto nhat = euler::symmetry_normals(weak->fluid());
  const auto b = weak->fluid().fluid_block();
  const std::size_t off = weak->fluid_range().offset;
  std::vector<char> momentum(y.size(), 0);
  double scale = 0, normal_weak = 0, normal_strong = 0;
  std::size_t sym = 0;
  for (std::size_t i = 0; i < b.count; ++i) {
    double nw = 0, ns = 0, nn = 0;
    for (std::size_t r = 0; r < 3; ++r) {
      const std::size_t k = off + b.index(i, 1 + r);
      momentum[k] = 1;
      scale = std::max(scale, std::abs(fw[k]));
      nw += fw[k] * nhat[3 * i + r], ns += fs[k] * nhat[3 * i + r], nn += nhat[3 * i + r] * nhat[3 * i + r];
    }
    if (nn == 0) continue;
    ++sym;
    EXPECT_NEAR(nn, 1.0, 1e-14);
    EXPECT_NEAR(nhat[3 * i + 1] * nhat[3 * i + 1], 1.0, 1e-14);  // the plane y = 0
    normal_weak = std::max(normal_weak, std::abs(nw)), normal_strong = std::max(normal_strong, std::abs(ns));
  }
  std::printf("strong symmetry: %zu dofs on the plane; normal momentum rate %.3g (weak) -> %.3g (strong), "
              "momentum rates up to %.3g\n", sym, normal_weak, normal_strong, scale);
  EXPECT_EQ(sym, 5u * 3u);  // the ymin face of the 4 x 4 x 2 box: 5 x 3 nodes
  EXPECT_GT(normal_weak, 1e-2 * scale);
  EXPECT_LT(normal_strong, 1e-13 * scale);
  std::size_t differ = 0;
  for (std::size_t k = 0; k < y.size(); ++k)
    if (fw[k] != fs[k]) {
      ++differ;
      EXPECT_TRUE(momentum[k]) << k;
    }
  EXPECT_GT(differ, 0u);
}

}  // namespace
}  // namespace dela::coupled
