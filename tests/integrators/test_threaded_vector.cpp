// The threaded state vector (integrators/threaded_vector.hpp) against SUNDIALS' serial one:
// element-wise and fused operations give the serial vector's bits, reductions agree within the
// summation error bound and give the same bits on 1 and 2 threads, clones keep the operations,
// and a short state gets the plain serial vector.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "integrators/sundials_util.hpp"
#include "integrators/threaded_vector.hpp"

namespace dela::sundials {
namespace {

constexpr sunindextype kN = 3 * kParallelMin + 123;  // several blocks, a ragged last one

class ThreadedVector : public ::testing::Test {
 protected:
  void SetUp() override {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-2.0, 2.0);
    for (int k = 0; k < 5; ++k) {
      s_[k] = N_VNew_Serial(kN, ctx_);
      t_[k] = N_VNew_Serial(kN, ctx_);
      make_threaded(t_[k]);
      for (sunindextype i = 0; i < kN; ++i) NV_Ith_S(s_[k], i) = NV_Ith_S(t_[k], i) = u(rng) + (k == 4 ? 3.0 : 0.0);
    }
  }
  void TearDown() override {
    for (int k = 0; k < 5; ++k) N_VDestroy(s_[k]), N_VDestroy(t_[k]);
  }
  static bool same_bits(N_Vector a, N_Vector b) {
    return std::memcmp(N_VGetArrayPointer(a), N_VGetArrayPointer(b), sizeof(double) * std::size_t(kN)) == 0;
  }
  Context ctx_;
  N_Vector s_[5]{}, t_[5]{};  // serial and threaded copies of the same values; [4] is positive
};

TEST_F(ThreadedVector, ElementWiseOperationsGiveTheSerialBits) {
  // Every special case of N_VLinearSum_Serial, and the general one, out of place and in place.
  const double ab[][2] = {{1, 1}, {1, -1}, {-1, 1}, {1, 0.3}, {0.3, 1}, {-1, 0.3}, {0.3, -1}, {0.7, 0.7}, {0.7, -0.7}, {0.3, -2.1}};
  for (const auto& c : ab) {
    N_VLinearSum(c[0], s_[0], c[1], s_[1], s_[2]);
    N_VLinearSum(c[0], t_[0], c[1], t_[1], t_[2]);
    EXPECT_TRUE(same_bits(s_[2], t_[2])) << c[0] << " " << c[1];
    N_VLinearSum(c[0], s_[0], c[1], s_[2], s_[2]);  // z = y
    N_VLinearSum(c[0], t_[0], c[1], t_[2], t_[2]);
    EXPECT_TRUE(same_bits(s_[2], t_[2])) << "in place " << c[0] << " " << c[1];
  }
  for (double c : {1.0, -1.0, 0.37}) {
    N_VScale(c, s_[0], s_[3]), N_VScale(c, t_[0], t_[3]);
    EXPECT_TRUE(same_bits(s_[3], t_[3])) << c;
  }
  N_VConst(0.25, s_[3]), N_VConst(0.25, t_[3]);
  EXPECT_TRUE(same_bits(s_[3], t_[3]));
  N_VProd(s_[0], s_[1], s_[3]), N_VProd(t_[0], t_[1], t_[3]);
  EXPECT_TRUE(same_bits(s_[3], t_[3]));
  N_VDiv(s_[0], s_[4], s_[3]), N_VDiv(t_[0], t_[4], t_[3]);
  EXPECT_TRUE(same_bits(s_[3], t_[3]));
  N_VAbs(s_[0], s_[3]), N_VAbs(t_[0], t_[3]);
  EXPECT_TRUE(same_bits(s_[3], t_[3]));
  N_VInv(s_[4], s_[3]), N_VInv(t_[4], t_[3]);
  EXPECT_TRUE(same_bits(s_[3], t_[3]));
  N_VAddConst(s_[0], -0.5, s_[3]), N_VAddConst(t_[0], -0.5, t_[3]);
  EXPECT_TRUE(same_bits(s_[3], t_[3]));
}

// The serial vector has its fused operations off, so N_VLinearCombination there is the generic
// chain (a scale, then linear sums into z): the threaded one-pass combination must match it.
TEST_F(ThreadedVector, FusedCombinationsGiveTheGenericChainsBits) {
  double c[4] = {0.3, 1.0, -1.0, 2.5};
  N_Vector Xs[4] = {s_[0], s_[1], s_[2], s_[4]}, Xt[4] = {t_[0], t_[1], t_[2], t_[4]};
  N_VLinearCombination(4, c, Xs, s_[3]);
  N_VLinearCombination(4, c, Xt, t_[3]);
  EXPECT_TRUE(same_bits(s_[3], t_[3]));
  Xs[0] = s_[3], Xt[0] = t_[3];  // z among the inputs (ARKODE's stage sums do this)
  c[0] = 1.0;
  N_VLinearCombination(4, c, Xs, s_[3]);
  N_VLinearCombination(4, c, Xt, t_[3]);
  EXPECT_TRUE(same_bits(s_[3], t_[3]));
  double a[2] = {0.7, -1.3};
  N_Vector Ys[2] = {s_[1], s_[2]}, Yt[2] = {t_[1], t_[2]}, Zs[2] = {s_[3], s_[2]}, Zt[2] = {t_[3], t_[2]};
  N_VScaleAddMulti(2, a, s_[0], Ys, Zs);
  N_VScaleAddMulti(2, a, t_[0], Yt, Zt);
  EXPECT_TRUE(same_bits(s_[3], t_[3]));
  EXPECT_TRUE(same_bits(s_[2], t_[2]));
}

TEST_F(ThreadedVector, ReductionsAgreeWithSerialAndNotWithTheThreadCount) {
  N_VConst(1.0, s_[3]), N_VConst(1.0, t_[3]);
  NV_Ith_S(s_[3], 5) = NV_Ith_S(t_[3], 5) = -1.0;  // one masked-out entry
  auto reductions = [&](N_Vector* v) {
    return std::vector<double>{N_VWrmsNorm(v[0], v[4]), N_VWrmsNormMask(v[0], v[4], v[3]), N_VDotProd(v[0], v[1]),
                               N_VMaxNorm(v[0]), N_VL1Norm(v[0]), N_VWSqrSumLocal(v[0], v[4]),
                               N_VWSqrSumMaskLocal(v[0], v[4], v[3])};
  };
  const std::vector<double> rs = reductions(s_);
#ifdef _OPENMP
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
#endif
  const std::vector<double> r1 = reductions(t_);
#ifdef _OPENMP
  omp_set_num_threads(2);
#endif
  const std::vector<double> r2 = reductions(t_);
#ifdef _OPENMP
  omp_set_num_threads(threads);
#endif
  // Another summation order: each recursive sum of the n terms t_i is within n eps sum |t_i| of
  // the exact one (Higham, Accuracy and Stability of Numerical Algorithms, 2nd ed., Sec. 4.2), so
  // the two differ by at most 2 n eps sum |t_i|: for the sums of positive terms that is
  // 2 n eps times the value (n eps for the square-rooted norms), for the dot product
  // 2 n eps |x|.|y|; a maximum has no order.
  const double neps = double(kN) * std::numeric_limits<double>::epsilon();
  double abs_dot = 0.0;
  for (sunindextype i = 0; i < kN; ++i) abs_dot += std::abs(NV_Ith_S(s_[0], i) * NV_Ith_S(s_[1], i));
  const std::vector<double> bound = {neps * rs[0], neps * rs[1], 2 * neps * abs_dot, 0.0,
                                     2 * neps * rs[4], 2 * neps * rs[5], 2 * neps * rs[6]};
  for (std::size_t k = 0; k < rs.size(); ++k) {
    EXPECT_NEAR(r1[k], rs[k], bound[k]) << k;
    EXPECT_EQ(std::memcmp(&r1[k], &r2[k], sizeof(double)), 0) << k << ": " << r1[k] << " vs " << r2[k];
  }
}

TEST_F(ThreadedVector, ClonesKeepTheOperationsAndShortStatesStaySerial) {
  N_Vector c = N_VClone(t_[0]);
  EXPECT_EQ(c->ops->nvlinearcombination, t_[0]->ops->nvlinearcombination);
  EXPECT_NE(c->ops->nvlinearsum, s_[0]->ops->nvlinearsum);
  N_VDestroy(c);
  N_Vector big = new_state_vector_serial(kParallelMin, ctx_), small = new_state_vector_serial(kParallelMin - 1, ctx_);
  EXPECT_EQ(big->ops->nvlinearsum, t_[0]->ops->nvlinearsum);
  EXPECT_EQ(small->ops->nvlinearsum, s_[0]->ops->nvlinearsum);
  EXPECT_EQ(small->ops->nvlinearcombination, nullptr);  // the serial vector's fused operations are off
  N_VDestroy(big), N_VDestroy(small);
}

}  // namespace
}  // namespace dela::sundials
