#include "plate_fe/local_triangle.hpp"

#include <stdexcept>

#include "fem/quadrature.hpp"

namespace dela::plate {

LocalTriangle::LocalTriangle(const std::array<double, 3>& x, const std::array<double, 3>& y,
                             const PlateSection& sec, double drilling_alpha)
    : sec_(sec) {
  const double twoA = (x[1] - x[0]) * (y[2] - y[0]) - (x[2] - x[0]) * (y[1] - y[0]);
  if (!(twoA > 0)) throw std::invalid_argument("element has zero or negative area");
  area_ = 0.5 * twoA;
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3, k = (i + 2) % 3;
    Nx_[i] = (y[j] - y[k]) / twoA;
    Ny_[i] = (x[k] - x[j]) / twoA;
    const double dx = x[j] - x[i], dy = y[j] - y[i];
    L_[i] = std::hypot(dx, dy);
    C_[i] = dx / L_[i];
    S_[i] = dy / L_[i];
  }
  kd_ = drilling_alpha * sec.G_ref * sec.h * area_;

  // CST membrane.
  Bm_.setZero();
  omega_.setZero();
  for (int i = 0; i < 3; ++i) {
    Bm_(0, 2 * i) = Nx_[i];
    Bm_(1, 2 * i + 1) = Ny_[i];
    Bm_(2, 2 * i) = Ny_[i];
    Bm_(2, 2 * i + 1) = Nx_[i];
    omega_(2 * i) = -0.5 * Ny_[i];
    omega_(2 * i + 1) = 0.5 * Nx_[i];
  }

  // DST: shear force from the second derivatives of the edge bubbles P_k = 4 N_i N_j.
  Eigen::Matrix<double, 2, 3> GT;
  for (int k = 0; k < 3; ++k) {
    const int i = k, j = (k + 1) % 3;
    const double Pxx = 8 * Nx_[i] * Nx_[j], Pyy = 8 * Ny_[i] * Ny_[j],
                 Pxy = 4 * (Nx_[i] * Ny_[j] + Ny_[i] * Nx_[j]);
    const double bx_xx = Pxx * C_[k], bx_xy = Pxy * C_[k], bx_yy = Pyy * C_[k];
    const double by_xx = Pxx * S_[k], by_xy = Pxy * S_[k], by_yy = Pyy * S_[k];
    const Eigen::Vector3d kx(bx_xx, by_xy, bx_xy + by_xx), ky(bx_xy, by_yy, bx_yy + by_xy);
    const Eigen::Vector3d Mx = sec.Db * kx, My = sec.Db * ky;
    GT(0, k) = Mx(0) + My(2);
    GT(1, k) = Mx(2) + My(1);
  }
  const Eigen::Matrix2d Dsi = sec.Ds.inverse();
  const Eigen::Matrix<double, 2, 3> Gam = Dsi * GT;  // gamma = Gam * dbeta
  Eigen::Matrix3d Ad;
  Eigen::Matrix<double, 3, 9> Aq;
  Aq.setZero();
  for (int k = 0; k < 3; ++k) {
    const int i = k, j = (k + 1) % 3;
    Eigen::RowVector3d row = Eigen::RowVector3d::Zero();
    row(k) = 2.0 / 3.0 * L_[k];
    row -= L_[k] * (C_[k] * Gam.row(0) + S_[k] * Gam.row(1));
    Ad.row(k) = row;
    Aq(k, 3 * j) -= 1.0;
    Aq(k, 3 * i) += 1.0;
    for (int n : {i, j}) {
      Aq(k, 3 * n + 1) -= 0.5 * L_[k] * C_[k];
      Aq(k, 3 * n + 2) -= 0.5 * L_[k] * S_[k];
    }
  }
  H_ = Ad.inverse() * Aq;
  Bs_ = Gam * H_;

  K0_.setZero();
  K0_.block<6, 6>(0, 0) = area_ * Bm_.transpose() * sec.Dm * Bm_;
  Eigen::Matrix<double, 9, 9> Kb = area_ * Bs_.transpose() * sec.Ds * Bs_;
  for (const auto& qp : fem::triangle_rule(2)) {
    const auto Bk = curvature_matrix(qp.a);
    Kb += qp.w * area_ * Bk.transpose() * sec.Db * Bk;
  }
  K0_.block<9, 9>(6, 6) = Kb;
  // Drilling penalty: sum_i kd (t_i - omega)^2 / 2.
  K0_.block<6, 6>(0, 0) += 3.0 * kd_ * omega_.transpose() * omega_;
  for (int i = 0; i < 3; ++i) {
    K0_(15 + i, 15 + i) += kd_;
    K0_.block<1, 6>(15 + i, 0) -= kd_ * omega_;
    K0_.block<6, 1>(0, 15 + i) -= kd_ * omega_.transpose();
  }

  const auto& rule = fem::triangle_rule(7);
  if (int(rule.size()) != kNq) throw std::logic_error("LocalTriangle: 13-point rule expected");
  Nb_.assign(2 * kNq * 9, 0.0);
  Eigen::Map<Eigen::Matrix<double, 2 * kNq, 9>> N(Nb_.data());
  for (int p = 0; p < kNq; ++p) {
    N.block<2, 9>(2 * p, 0) = beta_matrix(rule[std::size_t(p)].a);
    wA_[std::size_t(p)] = rule[std::size_t(p)].w * area_;
  }
}

Eigen::Matrix<double, 2, 9> LocalTriangle::beta_matrix(const std::array<double, 3>& a) const {
  Eigen::Matrix<double, 2, 9> N = Eigen::Matrix<double, 2, 9>::Zero();
  for (int i = 0; i < 3; ++i) {
    N(0, 3 * i + 1) = a[i];
    N(1, 3 * i + 2) = a[i];
  }
  for (int k = 0; k < 3; ++k) {
    const double P = 4 * a[k] * a[(k + 1) % 3];
    N.row(0) += P * C_[k] * H_.row(k);
    N.row(1) += P * S_[k] * H_.row(k);
  }
  return N;
}

Eigen::Matrix<double, 3, 9> LocalTriangle::curvature_matrix(const std::array<double, 3>& a) const {
  Eigen::Matrix<double, 3, 9> B = Eigen::Matrix<double, 3, 9>::Zero();
  for (int i = 0; i < 3; ++i) {
    B(0, 3 * i + 1) = Nx_[i];
    B(1, 3 * i + 2) = Ny_[i];
    B(2, 3 * i + 1) = Ny_[i];
    B(2, 3 * i + 2) = Nx_[i];
  }
  for (int k = 0; k < 3; ++k) {
    const int i = k, j = (k + 1) % 3;
    const double Px = 4 * (Nx_[i] * a[j] + a[i] * Nx_[j]);
    const double Py = 4 * (Ny_[i] * a[j] + a[i] * Ny_[j]);
    B.row(0) += Px * C_[k] * H_.row(k);
    B.row(1) += Py * S_[k] * H_.row(k);
    B.row(2) += (Py * C_[k] + Px * S_[k]) * H_.row(k);
  }
  return B;
}

double LocalTriangle::energy(const Vec18& q, bool nonlinear) const {
  double U = 0.5 * q.dot(K0_ * q);
  if (!nonlinear) return U;
  const Eigen::Map<const Eigen::Matrix<double, 2 * kNq, 9>> N(Nb_.data());
  const Eigen::Matrix<double, 2 * kNq, 1> bs = N * q.segment<9>(6);
  const Eigen::Vector3d em = Bm_ * q.segment<6>(0);
  for (int p = 0; p < kNq; ++p) {
    const double b0 = bs(2 * p), b1 = bs(2 * p + 1);
    const Eigen::Vector3d en(0.5 * b0 * b0, 0.5 * b1 * b1, b0 * b1);
    U += wA_[std::size_t(p)] * (em.dot(sec_.Dm * en) + 0.5 * en.dot(sec_.Dm * en));
  }
  return U;
}

namespace {

// The 13-point rule's area coordinates a_p and edge bubbles P_pk = 4 a_pk a_p(k+1) (the same
// for every element), padded with a 14th point of weight zero so that the point loops run
// over an even count (two doubles per SSE register). Rows are points' values of one function.
struct PointTable {
  static constexpr int n = 14;
  double a[3][n], P[3][n], w[n];
};

const PointTable& points() {
  static const PointTable t = [] {
    PointTable r{};
    const auto& rule = fem::triangle_rule(7);
    for (int p = 0; p < PointTable::n; ++p) {
      const std::array<double, 3> a =
          p < int(rule.size()) ? rule[std::size_t(p)].a : std::array<double, 3>{1.0 / 3, 1.0 / 3, 1.0 / 3};
      r.w[p] = p < int(rule.size()) ? rule[std::size_t(p)].w : 0.0;
      for (int k = 0; k < 3; ++k) {
        r.a[k][p] = a[std::size_t(k)];
        r.P[k][p] = 4 * a[std::size_t(k)] * a[std::size_t((k + 1) % 3)];
      }
    }
    return r;
  }();
  return t;
}

}  // namespace

// U_N1 + U_N2 = sum_p w_p [em.Dm en_p + en_p.Dm en_p / 2], en_p = en(b_p), b_p = N_p qb.
// With G_p = d en/d b = [b0 0; 0 b1; b1 b0] and Nf_p = Dm (em + en_p):
//   dU/d um = Bm^T Dm sum_p w_p en_p,        dU/d qb = sum_p N_p^T (w_p G_p^T Nf_p),
//   d2U/d um d qb = Bm^T Dm sum_p w_p G_p N_p,
//   d2U/d qb2 = sum_p N_p^T C_p N_p,  C_p = w_p (G_p^T Dm G_p + [Nf0 Nf2; Nf2 Nf1]).
// The rotations at the points are never formed as N_p qb from a stored stack: by beta_matrix,
//   b_p = (a_p . bx + P_p . (C o d),  a_p . by + P_p . (S o d)),  d = H qb (3 mid-edge
// increments), bx, by the nodal rotations, C o d = (C_k d_k), so with s_p = w_p G_p^T Nf_p
//   dU/d bx_i = sum_p a_pi s_p0,  dU/d by_i = sum_p a_pi s_p1,
//   dU/d qb += H^T g_d,  g_dk = C_k sum_p P_pk s_p0 + S_k sum_p P_pk s_p1
// (the rule's a_p, P_p are shared by every element: the force reads no per-point data).
void LocalTriangle::gradient_hessian(const Vec18& q, bool nonlinear, Vec18& g, Mat18* H) const {
  // g = K0 q by its nonzero blocks (membrane + drilling, bending; no membrane-bending block).
  // lazyProduct: coefficient-based fixed-size products (a 9 x 9 block is above Eigen's
  // threshold for its runtime-dispatched GEMV, which costs more than the product here).
  g.segment<6>(0).noalias() = K0_.block<6, 6>(0, 0) * q.segment<6>(0);
  g.segment<6>(0).noalias() += K0_.block<6, 3>(0, 15) * q.segment<3>(15);
  g.segment<9>(6).noalias() = K0_.block<9, 9>(6, 6).lazyProduct(q.segment<9>(6));
  g.segment<3>(15).noalias() = K0_.block<3, 6>(15, 0) * q.segment<6>(0);
  g.segment<3>(15) += kd_ * q.segment<3>(15);
  if (H) *H = K0_;
  if (!nonlinear) return;
  constexpr int n = PointTable::n;
  const PointTable& t = points();
  const Eigen::Vector3d d = H_.lazyProduct(q.segment<9>(6));
  const double dc0 = C_[0] * d(0), dc1 = C_[1] * d(1), dc2 = C_[2] * d(2);
  const double ds0 = S_[0] * d(0), ds1 = S_[1] * d(1), ds2 = S_[2] * d(2);
  const double bx0 = q(7), bx1 = q(10), bx2 = q(13), by0 = q(8), by1 = q(11), by2 = q(14);
  const Eigen::Vector3d em = Bm_ * q.segment<6>(0);
  const Eigen::Matrix3d& Dm = sec_.Dm;
  const double D00 = Dm(0, 0), D01 = Dm(0, 1), D02 = Dm(0, 2), D10 = Dm(1, 0), D11 = Dm(1, 1),
               D12 = Dm(1, 2), D20 = Dm(2, 0), D21 = Dm(2, 1), D22 = Dm(2, 2);
  alignas(16) double B0[n], B1[n], F0[n], F1[n], F2[n], s0[n], s1[n];
  double es0 = 0.0, es1 = 0.0, es2 = 0.0;
  for (int p = 0; p < n; ++p) {
    const double b0 = t.a[0][p] * bx0 + t.a[1][p] * bx1 + t.a[2][p] * bx2 + t.P[0][p] * dc0 +
                      t.P[1][p] * dc1 + t.P[2][p] * dc2;
    const double b1 = t.a[0][p] * by0 + t.a[1][p] * by1 + t.a[2][p] * by2 + t.P[0][p] * ds0 +
                      t.P[1][p] * ds1 + t.P[2][p] * ds2;
    const double w = t.w[p] * area_;
    const double n0 = 0.5 * b0 * b0, n1 = 0.5 * b1 * b1, n2 = b0 * b1;
    const double m0 = em(0) + n0, m1 = em(1) + n1, m2 = em(2) + n2;
    const double f0 = D00 * m0 + D01 * m1 + D02 * m2;  // membrane force resultant Nf
    const double f1 = D10 * m0 + D11 * m1 + D12 * m2;
    const double f2 = D20 * m0 + D21 * m1 + D22 * m2;
    es0 += w * n0;
    es1 += w * n1;
    es2 += w * n2;
    s0[p] = w * (b0 * f0 + b1 * f2);
    s1[p] = w * (b1 * f1 + b0 * f2);
    B0[p] = b0;
    B1[p] = b1;
    F0[p] = f0;
    F1[p] = f1;
    F2[p] = f2;
  }
  double ga[3][2] = {}, gp[3][2] = {};
  for (int p = 0; p < n; ++p)
    for (int k = 0; k < 3; ++k) {
      ga[k][0] += t.a[k][p] * s0[p];
      ga[k][1] += t.a[k][p] * s1[p];
      gp[k][0] += t.P[k][p] * s0[p];
      gp[k][1] += t.P[k][p] * s1[p];
    }
  g.segment<6>(0).noalias() += Bm_.transpose() * (Dm * Eigen::Vector3d(es0, es1, es2));
  Eigen::Vector3d gd;
  for (int k = 0; k < 3; ++k) {
    gd(k) = C_[std::size_t(k)] * gp[k][0] + S_[std::size_t(k)] * gp[k][1];
    g(7 + 3 * k) += ga[k][0];
    g(8 + 3 * k) += ga[k][1];
  }
  g.segment<9>(6).noalias() += H_.transpose().lazyProduct(gd);
  if (H) {
    const Eigen::Map<const Eigen::Matrix<double, 2 * kNq, 9>> N(Nb_.data());
    Eigen::Matrix<double, 2 * kNq, 3> W = Eigen::Matrix<double, 2 * kNq, 3>::Zero();  // rows of sum_p w_p G_p N_p = W^T N
    Eigen::Matrix<double, 2 * kNq, 9> CN;  // blockdiag(C_p) N
    for (int p = 0; p < kNq; ++p) {
      const double b0 = B0[p], b1 = B1[p], w = wA_[std::size_t(p)];
      W(2 * p, 0) = w * b0;
      W(2 * p + 1, 1) = w * b1;
      W(2 * p, 2) = w * b1;
      W(2 * p + 1, 2) = w * b0;
      Eigen::Matrix<double, 3, 2> G;
      G << b0, 0, 0, b1, b1, b0;
      Eigen::Matrix2d C = G.transpose() * Dm * G;
      C(0, 0) += F0[p];
      C(1, 1) += F1[p];
      C(0, 1) += F2[p];
      C(1, 0) += F2[p];
      CN.block<2, 9>(2 * p, 0).noalias() = (w * C) * N.block<2, 9>(2 * p, 0);
    }
    const Eigen::Matrix<double, 3, 9> GN = W.transpose().lazyProduct(N);
    const Eigen::Matrix<double, 6, 9> Kmb = Bm_.transpose() * (Dm * GN);
    H->block<6, 9>(0, 6) += Kmb;
    H->block<9, 6>(6, 0) += Kmb.transpose();
    H->block<9, 9>(6, 6).noalias() += N.transpose().lazyProduct(CN);
  }
}

}  // namespace dela::plate
