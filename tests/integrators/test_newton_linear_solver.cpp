// The serial KLU of the Newton iteration (integrators/newton_linear_solver.hpp) factors only the
// rows its matrix couples: on a matrix with diagonal rows (d != 1 and d = 1), a coupled block,
// and a diagonal row that the block references, its solution is the dense LU's; a zero on a
// diagonal row is a recoverable failure, as KLU's singular pivot is.
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include "core/state_layout.hpp"
#include "integrators/newton_linear_solver.hpp"

namespace dela::integ {
namespace {

// Rows 0, 1: diagonal (J_ii = -3, -1); 2-4: coupled; 5: diagonal, referenced by row 3;
// 6: diagonal with J_66 = 0 (A_66 = 1, as the coupled model's fluid rows).
class Pattern final : public Model {
 public:
  Pattern() { layout_.add("y", 7); }
  const StateLayout& layout() const override { return layout_; }
  void initial_state(std::span<double> y0) const override { std::fill(y0.begin(), y0.end(), 0.0); }
  void rhs(double, std::span<const double>, std::span<double> f) override { std::fill(f.begin(), f.end(), 0.0); }
  bool has_jacobian(RhsPart) const override { return true; }
  CsrMatrix jacobian_pattern(RhsPart) const override {
    const std::vector<std::vector<std::pair<int, double>>> rows = {
        {{0, -3.0}}, {{1, -1.0}}, {{2, -4.0}, {3, 1.0}, {4, 0.5}}, {{2, 2.0}, {3, -5.0}, {5, 1.5}},
        {{2, 0.3}, {4, -2.0}}, {{5, -0.7}}, {{6, 0.0}}};
    CsrMatrix J;
    J.rows = J.cols = 7;
    J.row_ptr.push_back(0);
    for (const auto& r : rows) {
      for (const auto& [c, v] : r) J.col_idx.push_back(c), J.values.push_back(v);
      J.row_ptr.push_back(std::int64_t(J.col_idx.size()));
    }
    return J;
  }

 private:
  StateLayout layout_;
};

struct System {
  sundials::Context ctx;
  Pattern model;
  sundials::CallbackState cb;
  N_Vector y = nullptr, x = nullptr, b = nullptr;
  NewtonLinearSystem s;
  CsrMatrix A;  // I - gamma J
  System(double gamma) {
    y = N_VNew_Serial(7, ctx), x = N_VNew_Serial(7, ctx), b = N_VNew_Serial(7, ctx);
    s = make_newton_linear_system(model, y, "klu", "model", cb, ctx);
    A = model.jacobian_pattern(RhsPart::full);
    for (std::int64_t i = 0; i < 7; ++i)
      for (std::int64_t k = A.row_ptr[i]; k < A.row_ptr[i + 1]; ++k)
        A.values[std::size_t(k)] = (A.col_idx[std::size_t(k)] == i ? 1.0 : 0.0) - gamma * A.values[std::size_t(k)];
    sundials::copy_csr(A, s.A);
  }
  ~System() {
    SUNLinSolFree(s.ls), SUNMatDestroy(s.A);
    N_VDestroy(y), N_VDestroy(x), N_VDestroy(b);
  }
  Eigen::MatrixXd dense() const {
    Eigen::MatrixXd D = Eigen::MatrixXd::Zero(7, 7);
    for (std::int64_t i = 0; i < 7; ++i)
      for (std::int64_t k = A.row_ptr[i]; k < A.row_ptr[i + 1]; ++k) D(i, A.col_idx[std::size_t(k)]) = A.values[std::size_t(k)];
    return D;
  }
};

TEST(NewtonLinearSolver, SerialKluSolvesTheCoupledRowsAndDividesTheDiagonalOnes) {
  System sys(0.1);
  ASSERT_EQ(SUNLinSolSetup(sys.s.ls, sys.s.A), 0);
  const Eigen::VectorXd rhs = (Eigen::VectorXd(7) << 1.0, -2.0, 0.5, 3.0, -1.0, 0.25, 4.0).finished();
  for (int round = 0; round < 2; ++round) {  // a second setup reuses the block
    std::copy(rhs.data(), rhs.data() + 7, N_VGetArrayPointer(sys.b));
    ASSERT_EQ(SUNLinSolSolve(sys.s.ls, sys.s.A, sys.x, sys.b, 0.0), 0);
    const Eigen::VectorXd want = sys.dense().partialPivLu().solve(rhs);
    for (int i = 0; i < 7; ++i) EXPECT_NEAR(NV_Ith_S(sys.x, i), want(i), 1e-14 * want.norm()) << i;
    EXPECT_EQ(NV_Ith_S(sys.x, 6), rhs(6));  // A_66 = 1: the value itself
    ASSERT_EQ(SUNLinSolSetup(sys.s.ls, sys.s.A), 0);
  }
}

TEST(NewtonLinearSolver, SerialKluReportsAZeroDiagonalRowAsRecoverable) {
  System bad(-1.0);  // A_11 = 1 - gamma J_11 = 1 - (-1)(-1) = 0
  EXPECT_GT(SUNLinSolSetup(bad.s.ls, bad.s.A), 0);
}

}  // namespace
}  // namespace dela::integ
