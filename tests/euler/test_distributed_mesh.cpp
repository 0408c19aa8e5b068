// The parts of a partitioned fluid mesh (distributed_mesh.hpp), all built in one process: the
// serial model on each part, fed the global state on its owned and ghost dofs, gives at its
// owned dofs the global rhs (fluxes, both dissipation differences, boundary terms, the GCL
// rate of a deforming mesh), and the ranks' wall forces sum to the global ones. This is the
// claim that two ghost rings and one exchange of the state suffice for the lumped-mass model;
// the MPI tests (tests/parallel/test_mpi_euler.cpp) check the exchanges themselves.
#include <gtest/gtest.h>

#include <random>

#include "euler/distributed_mesh.hpp"
#include "euler_test_util.hpp"

namespace dela::euler {
namespace {

// A partition with many interfaces: blocks of `run` consecutive dofs dealt out to the ranks.
std::vector<int> dealt(int dofs, int ranks, int run) {
  std::vector<int> part(static_cast<std::size_t>(dofs));
  for (int i = 0; i < dofs; ++i) part[std::size_t(i)] = (i / run) % ranks;
  return part;
}

// A state away from the freestream (so that fluxes, both dissipation terms and the pressure
// switch are all non-zero), with volumes perturbed from the lumped ones.
std::vector<double> perturbed_state(const EulerModel& m) {
  std::vector<double> y(m.size());
  m.initial_state(y);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.02, 0.02);
  for (double& v : y) v *= 1.0 + u(rng);
  return y;
}

struct Case {
  EulerSetup setup;
  int ranks, run;
};

void expect_parts_give_the_global_rhs(const Case& c) {
  EulerModel global(c.setup);
  const auto y = perturbed_state(global);
  std::vector<double> f(y.size());
  global.rhs(0.3, y, f);
  double scale = 0.0;
  for (double v : f) scale = std::max(scale, std::abs(v));
  const Forces Fg = global.forces(0.3, y);

  const int nv = global.nvar();
  const auto part = dealt(global.mesh().num_dofs, c.ranks, c.run);
  const auto Ug = global.fluid_block().view(std::span<const double>(y));
  const auto Vg = global.volume_block().view(std::span<const double>(y));
  const auto fg = global.fluid_block().view(std::span<const double>(f));
  const auto vg = global.volume_block().view(std::span<const double>(f));
  double worst = 0.0, cl = 0.0, cd = 0.0, cm = 0.0;
  std::vector<int> covered(std::size_t(global.mesh().num_dofs), 0);
  for (int r = 0; r < c.ranks; ++r) {
    const DistributedMesh d = make_distributed_mesh(global.mesh(), global.graph(), part, c.ranks, r);
    EXPECT_EQ(d.plan.layers, kGhostRings);
    EulerModel local(local_setup(c.setup, d));
    std::vector<double> yl(local.size()), fl(local.size());
    auto U = local.fluid_block().view(std::span<double>(yl));
    auto V = local.volume_block().view(std::span<double>(yl));
    for (int l = 0; l < d.plan.n_local(); ++l) {
      const auto gd = std::size_t(d.plan.global[std::size_t(l)]);
      for (int k = 0; k < nv; ++k) U[std::size_t(l * nv + k)] = Ug[gd * std::size_t(nv) + std::size_t(k)];
      V[std::size_t(l)] = Vg[gd];
    }
    local.rhs(0.3, yl, fl);
    const auto fu = local.fluid_block().view(std::span<const double>(fl));
    const auto fv = local.volume_block().view(std::span<const double>(fl));
    for (int l = 0; l < d.plan.n_owned; ++l) {
      const auto gd = std::size_t(d.plan.global[std::size_t(l)]);
      ++covered[gd];
      for (int k = 0; k < nv; ++k)
        worst = std::max(worst, std::abs(fu[std::size_t(l * nv + k)] - fg[gd * std::size_t(nv) + std::size_t(k)]));
      worst = std::max(worst, std::abs(fv[std::size_t(l)] - vg[gd]));
    }
    const Forces F = local.forces(0.3, yl);
    cl += F.cl, cd += F.cd, cm += F.cm;
  }
  for (int n : covered) ASSERT_EQ(n, 1);  // every dof owned exactly once
  EXPECT_LE(worst, 1e-12 * scale) << "rhs scale " << scale;
  EXPECT_NEAR(cl, Fg.cl, 1e-12 * (1 + std::abs(Fg.cl)));
  EXPECT_NEAR(cd, Fg.cd, 1e-12 * (1 + std::abs(Fg.cd)));
  EXPECT_NEAR(cm, Fg.cm, 1e-12 * (1 + std::abs(Fg.cm)));
  EXPECT_NE(Fg.cl, 0.0);  // the walls carry a load: the force check is not 0 = 0
}

TEST(EulerDistributedMesh, PartsOfAPeriodicDeformingBoxGiveTheGlobalRhs) {
  Case c{testing::box_setup(2, {true, false, false}, 0.2, 10), 3, 7};
  c.setup.boundary = {{"ymin", "wall"}, {"ymax", "farfield"}};
  c.setup.initial = testing::smooth_field(2, c.setup.gamma);
  c.setup.motion.kind = "deformation";
  c.setup.motion.amplitude = 0.05;
  c.setup.motion.omega = 2.0;
  c.setup.motion.direction = {0.3, 1.0};
  expect_parts_give_the_global_rhs(c);
}

TEST(EulerDistributedMesh, PartsOfATetBoxGiveTheGlobalRhs) {
  Case c{testing::box_setup(3, {false, false, false}, 0.15, 5), 2, 11};
  c.setup.boundary = {{"xmin", "farfield"}, {"xmax", "farfield"}, {"ymin", "symmetry"},
                      {"ymax", "farfield"}, {"zmin", "wall"},     {"zmax", "farfield"}};
  c.setup.initial = testing::smooth_field(3, c.setup.gamma);
  expect_parts_give_the_global_rhs(c);
}

}  // namespace
}  // namespace dela::euler
