// The Euler model's right-hand side: the edge-based loop equals an element-by-element
// Galerkin assembly of Eq. (10); freestream preservation (GCL) and conservation at the level of
// one rhs; frozen dissipation; thread-count independence; boundary-condition kernels.
#include <gtest/gtest.h>

#include <cstring>
#include <random>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "core/errors.hpp"
#include "euler_test_util.hpp"
#include "fem/p1_geometry.hpp"

namespace dela::euler {
namespace {

using testing::box_setup;
using testing::smooth_field;

// Galerkin residual of Eq. (1) assembled cell by cell and face by face, independently of the
// edge graph: R_i = sum_c int_c grad(phi_i) . G_h - sum_f int_f phi_i G^bc_h . n.
template <int D>
std::vector<double> element_residual(const EulerModel& model, const std::vector<double>& W,
                                     const std::vector<double>& x, const std::vector<double>& Ud) {
  constexpr int nv = D + 2, nG = nv * D;
  const auto& m = model.mesh();
  const Gas<D> gas{model.setup().gamma};
  const int nd = m.num_dofs;
  std::vector<double> G(std::size_t(nd * nG)), R(std::size_t(nd * nv), 0.0);
  for (int i = 0; i < nd; ++i)
    gas.ale_flux(&W[std::size_t(i * nv)], &Ud[std::size_t(i * D)], gas.pressure(&W[std::size_t(i * nv)]), &G[std::size_t(i * nG)]);
  fem::CellGeometry cg;
  fem::cell_geometry(m, x, cg);
  for (std::size_t c = 0; c < m.num_cells(); ++c) {
    const int* n = m.cell(c);
    double Gbar[nG] = {};
    for (int a = 0; a <= D; ++a)
      for (int q = 0; q < nG; ++q) Gbar[q] += G[std::size_t(m.dof[std::size_t(n[a])] * nG + q)] / (D + 1);
    for (int a = 0; a <= D; ++a) {
      const double* gr = &cg.grad[(c * (D + 1) + std::size_t(a)) * D];
      for (int k = 0; k < nv; ++k) {
        double s = 0.0;
        for (int r = 0; r < D; ++r) s += gr[r] * Gbar[k * D + r];
        R[std::size_t(m.dof[std::size_t(n[a])] * nv + k)] += cg.measure[c] * s;
      }
    }
  }
  std::vector<double> fn;
  fem::face_normals(m, model.graph(), x, fn);
  const BcContext bcc{D, model.setup().gamma, model.setup().w_inf.data()};
  for (std::size_t f = 0; f < m.num_faces(); ++f) {
    const auto bc = make_boundary_condition(model.setup().boundary.at(m.groups[std::size_t(m.face_group[f])]));
    const double* nf = &fn[f * D];
    double area = 0, nhat[D];
    for (int r = 0; r < D; ++r) area += nf[r] * nf[r];
    for (int r = 0; r < D; ++r) nhat[r] = nf[r] / std::sqrt(area);
    double Gb[D][nG];
    for (int b = 0; b < D; ++b) {
      const int j = m.dof[std::size_t(m.face(f)[b])];
      bc->flux(bcc, &W[std::size_t(j * nv)], &Ud[std::size_t(j * D)], nhat, Gb[b]);
    }
    for (int a = 0; a < D; ++a)
      for (int b = 0; b < D; ++b) {
        const double mab = (a == b ? 2.0 : 1.0) / (D * (D + 1.0));  // int_f phi_a phi_b / |f|
        for (int k = 0; k < nv; ++k) {
          double s = 0.0;
          for (int r = 0; r < D; ++r) s += Gb[b][k * D + r] * nf[r];
          R[std::size_t(m.dof[std::size_t(m.face(f)[a])] * nv + k)] -= mab * s;
        }
      }
  }
  return R;
}

class Rhs : public ::testing::TestWithParam<int> {};

TEST_P(Rhs, EdgeLoopEqualsElementGalerkinAssembly) {
  const int d = GetParam();
  for (const std::string motion : {"none", "deformation"}) {
    EulerSetup s = box_setup(d, {false, false, false}, 0.25, d == 2 ? 7 : 4);
    s.kappa2 = s.kappa4 = 0.0;
    s.boundary = {{"xmin", "farfield"}, {"xmax", "farfield"}, {"ymin", "wall"}, {"ymax", "wall"}};
    if (d == 3) s.boundary["zmin"] = "farfield", s.boundary["zmax"] = "symmetry";
    s.initial = smooth_field(d, s.gamma);
    s.motion.kind = motion;
    s.motion.amplitude = 0.1;
    s.motion.omega = 2.0;
    s.motion.direction.assign(std::size_t(d), 0.3);
    EulerModel model(s);
    std::vector<double> y(model.size()), f(model.size());
    model.initial_state(y);
    const double t = 0.3;
    model.rhs(t, y, f);
    std::vector<double> W, x, v;
    model.recover(t, y, W);
    model.positions(t, y, x, v);
    std::vector<double> Ud(std::size_t(model.mesh().num_dofs * d));
    for (std::size_t i = 0; i < model.mesh().num_nodes(); ++i)
      for (int r = 0; r < d; ++r) Ud[std::size_t(model.mesh().dof[i] * d + r)] = v[i * std::size_t(d) + std::size_t(r)];
    const auto R = d == 2 ? element_residual<2>(model, W, x, Ud) : element_residual<3>(model, W, x, Ud);
    const auto g = model.fluid_block().view(std::span<const double>(f));
    double scale = 0.0;
    for (double r : R) scale = std::max(scale, std::abs(r));
    for (std::size_t i = 0; i < R.size(); ++i) ASSERT_NEAR(g[i], R[i], 1e-12 * scale) << motion << " entry " << i;
  }
}

// Uniform flow on a deforming mesh: g_i = W dV_i/dt exactly (the semi-discrete GCL), with the
// dissipation on, for the lumped and the consistent mass.
TEST_P(Rhs, UniformFlowSatisfiesTheDiscreteGcl) {
  const int d = GetParam();
  for (MassKind mass : {MassKind::lumped, MassKind::consistent}) {
    EulerSetup s = box_setup(d, {false, false, false}, 0.2, d == 2 ? 8 : 4);
    for (const char* g : {"xmin", "xmax", "ymin", "ymax", "zmin", "zmax"}) s.boundary[g] = "farfield";
    if (d == 2) s.boundary.erase("zmin"), s.boundary.erase("zmax");
    s.mass = mass;
    s.motion.kind = "deformation";
    s.motion.amplitude = 0.15;
    s.motion.omega = 3.0;
    s.motion.direction.assign(std::size_t(d), 0.5);
    s.motion.direction[0] = 1.0;
    EulerModel model(s);
    std::vector<double> y(model.size()), f(model.size());
    model.initial_state(y);
    model.rhs(0.4, y, f);
    const auto b = model.fluid_block();
    const auto Vdot = model.volume_block().view(std::span<const double>(f));
    double vmax = 0.0;
    for (double v : Vdot) vmax = std::max(vmax, std::abs(v));
    ASSERT_GT(vmax, 1e-3);
    for (std::size_t i = 0; i < b.count; ++i)
      for (std::size_t k = 0; k < b.components; ++k)
        ASSERT_NEAR(f[b.index(i, k)], s.w_inf[k] * Vdot[i], 1e-13) << "dof " << i << " comp " << k;
  }
}

// Periodic box, smooth flow, moving mesh, dissipation on: sum_i g_i = 0 (no boundary).
TEST_P(Rhs, PeriodicTotalsAreConservedByOneRhs) {
  const int d = GetParam();
  EulerSetup s = box_setup(d, {true, true, true}, 0.2, d == 2 ? 8 : 4);
  s.initial = smooth_field(d, s.gamma);
  s.motion.kind = "deformation";
  s.motion.amplitude = 0.1;
  s.motion.direction.assign(std::size_t(d), 1.0);
  EulerModel model(s);
  std::vector<double> y(model.size()), f(model.size());
  model.initial_state(y);
  model.rhs(0.2, y, f);
  const auto b = model.fluid_block();
  for (std::size_t k = 0; k < b.components; ++k) {
    double sum = 0.0, mag = 0.0;
    for (std::size_t i = 0; i < b.count; ++i) sum += f[b.index(i, k)], mag += std::abs(f[b.index(i, k)]);
    EXPECT_GT(mag, 1e-3);
    EXPECT_LT(std::abs(sum), 1e-14 * mag * 10) << "component " << k;
  }
}

TEST_P(Rhs, OneAndTwoThreadsGiveIdenticalBits) {
#ifndef _OPENMP
  GTEST_FAIL() << "built without OpenMP";
#else
  const int d = GetParam();
  EulerSetup s = box_setup(d, {false, false, false}, 0.2, d == 2 ? 24 : 8);
  for (const char* g : {"xmin", "xmax", "ymin", "ymax", "zmin", "zmax"}) s.boundary[g] = "farfield";
  if (d == 2) s.boundary.erase("zmin"), s.boundary.erase("zmax");
  s.boundary["ymin"] = "wall";
  s.initial = smooth_field(d, s.gamma);
  s.mass = MassKind::consistent;
  s.motion.kind = "deformation";
  s.motion.amplitude = 0.1;
  s.motion.direction.assign(std::size_t(d), 1.0);
  for (const bool symmetric : {false, true}) {  // both dissipation forms
    s.symmetric_dissipation = symmetric;
    std::vector<std::vector<double>> out;
    for (int threads : {1, 2}) {
      s.threads = threads;
      EulerModel model(s);
      std::vector<double> y(model.size()), f(model.size());
      model.initial_state(y);
      model.rhs(0.25, y, f);
      out.push_back(f);
    }
    omp_set_num_threads(omp_get_num_procs());
    ASSERT_EQ(out[0].size(), out[1].size());
    EXPECT_EQ(std::memcmp(out[0].data(), out[1].data(), out[0].size() * sizeof(double)), 0) << symmetric;
  }
#endif
}

INSTANTIATE_TEST_SUITE_P(Dim, Rhs, ::testing::Values(2, 3));

TEST(Rhs, FrozenDissipationIsReusedInLaterStages) {
  EulerSetup s = box_setup(2, {true, true, false}, 0.2, 8);
  s.initial = smooth_field(2, s.gamma);
  s.kappa4 = 0.05;
  EulerModel model(s);
  std::vector<double> y(model.size()), y2, f1(model.size()), f2(model.size()), f3(model.size()), f0(model.size());
  model.initial_state(y);
  y2 = y;
  for (std::size_t i = 0; i < model.fluid_block().count; ++i) y2[model.fluid_block().index(i, 3)] *= 1.0 + 0.01 * std::sin(double(i));
  // f(y2) with dissipation of y equals f(y2) without dissipation + D(y).
  model.rhs_staged(0, y, f1, FreezeMode::refresh);
  model.rhs_staged(0, y2, f2, FreezeMode::reuse);
  model.rhs_staged(0, y2, f3, FreezeMode::evaluate);
  EulerSetup s0 = s;
  s0.kappa2 = s0.kappa4 = 0.0;
  EulerModel plain(s0);
  std::vector<double> g1(model.size()), g2(model.size());
  plain.rhs(0, y, g1);
  plain.rhs(0, y2, g2);
  double diff = 0.0;
  for (std::size_t i = 0; i < f1.size(); ++i) {
    ASSERT_NEAR(f2[i] - g2[i], f1[i] - g1[i], 1e-13);
    diff = std::max(diff, std::abs(f3[i] - f2[i]));
  }
  EXPECT_GT(diff, 1e-8);  // the reused dissipation differs from the fresh one
}

TEST(Rhs, NonPhysicalStateIsRecoverable) {
  EulerSetup s = box_setup(2, {true, true, false}, 0.0, 4);
  EulerModel model(s);
  std::vector<double> y(model.size()), f(model.size());
  model.initial_state(y);
  y[model.fluid_block().index(5, 3)] = 0.0;  // rho E = 0: p < 0
  EXPECT_THROW(model.rhs(0, y, f), RecoverableStateError);
}

TEST(BoundaryConditions, FarfieldOfTheFreestreamIsItsFlux) {
  const auto W = testing::freestream(3, 1.4, 0.7);
  const BcContext c{3, 1.4, W.data()};
  const double U[3] = {0.1, -0.2, 0.05}, n[3] = {0.6, 0.0, 0.8};
  double G[15], Ge[15];
  make_boundary_condition("farfield")->flux(c, W.data(), U, n, G);
  Gas<3>{1.4}.ale_flux(W.data(), U, Gas<3>{1.4}.pressure(W.data()), Ge);
  for (int q = 0; q < 15; ++q) EXPECT_NEAR(G[q], Ge[q], 1e-14);
}

TEST(BoundaryConditions, WallCarriesNoMassFluxRelativeToTheWall) {
  const auto W = testing::freestream(2, 1.4, 0.7);
  const BcContext c{2, 1.4, W.data()};
  const double U[2] = {0.3, -0.1}, n[2] = {0.0, 1.0};
  double G[8];
  make_boundary_condition("wall")->flux(c, W.data(), U, n, G);
  const double p = Gas<2>{1.4}.pressure(W.data());
  EXPECT_EQ(G[0 * 2 + 1], 0.0);                    // mass
  EXPECT_DOUBLE_EQ(G[2 * 2 + 1], p);               // y-momentum: p n
  EXPECT_DOUBLE_EQ(G[3 * 2 + 1], p * U[1]);        // energy: p U.n
  EXPECT_THROW(make_boundary_condition("slip"), std::out_of_range);
}

}  // namespace
}  // namespace dela::euler
