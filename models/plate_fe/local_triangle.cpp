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

  Mat18 K0 = Mat18::Zero();  // assembled here, stored by its blocks
  K0.block<6, 6>(0, 0) = area_ * Bm_.transpose() * sec.Dm * Bm_;
  Eigen::Matrix<double, 9, 9> Kb = area_ * Bs_.transpose() * sec.Ds * Bs_;
  for (const auto& qp : fem::triangle_rule(2)) {
    const auto Bk = curvature_matrix(qp.a);
    Kb += qp.w * area_ * Bk.transpose() * sec.Db * Bk;
  }
  K0.block<9, 9>(6, 6) = Kb;
  // Drilling penalty: sum_i kd (t_i - omega)^2 / 2.
  K0.block<6, 6>(0, 0) += 3.0 * kd_ * omega_.transpose() * omega_;
  for (int i = 0; i < 3; ++i) {
    K0(15 + i, 15 + i) += kd_;
    K0.block<1, 6>(15 + i, 0) -= kd_ * omega_;
    K0.block<6, 1>(0, 15 + i) -= kd_ * omega_.transpose();
  }

  Km_ = K0.block<6, 6>(0, 0);
  Kb_ = K0.block<9, 9>(6, 6);
  if (fem::triangle_rule(7).size() != 13) throw std::logic_error("LocalTriangle: 13-point rule expected");
}

void LocalTriangle::fill_linear(Mat18& K) const {
  K.setZero();
  K.block<6, 6>(0, 0) = Km_;
  K.block<9, 9>(6, 6) = Kb_;
  for (int i = 0; i < 3; ++i) {
    K.block<6, 1>(0, 15 + i) = -kd_ * omega_.transpose();
    K.block<1, 6>(15 + i, 0) = -kd_ * omega_;
    K(15 + i, 15 + i) = kd_;
  }
}

Mat18 LocalTriangle::linear_stiffness() const {
  Mat18 K;
  fill_linear(K);
  return K;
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

namespace {

// The 13-point rule's area coordinates a_p and edge bubbles P_pk = 4 a_pk a_p(k+1) (the same
// for every element), padded with a 14th point of weight zero so that the point loops run
// over an even count (two doubles per SSE register). Rows are points' values of one function.
// Q holds the products the Hessian's moments need: a_i a_j (rows 0-5: 00 01 02 11 12 22),
// a_i P_k (rows 6 + 3i + k), P_k P_l (rows 15-20, the pairs in the order of rows 0-5).
// Qt is Q transposed (one row of 22 per point, the last zero), so that the moment loop runs
// along the 21 products with one point's weight broadcast (vectorizes; same order of sums).
struct PointTable {
  static constexpr int n = 14;
  double a[3][n], P[3][n], w[n], Q[21][n];
  alignas(16) double Qt[n][22];
};
constexpr int kPair[6][2] = {{0, 0}, {0, 1}, {0, 2}, {1, 1}, {1, 2}, {2, 2}};
// Row of Q (0-5, or 15-20 for P) of the unordered pair (i, j).
constexpr int pair_index(int i, int j) { return i <= j ? (i == 0 ? j : i + j + 1) : pair_index(j, i); }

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
    for (int p = 0; p < PointTable::n; ++p) {
      for (int m = 0; m < 6; ++m) {
        r.Q[m][p] = r.a[kPair[m][0]][p] * r.a[kPair[m][1]][p];
        r.Q[15 + m][p] = r.P[kPair[m][0]][p] * r.P[kPair[m][1]][p];
      }
      for (int i = 0; i < 3; ++i)
        for (int k = 0; k < 3; ++k) r.Q[6 + 3 * i + k][p] = r.a[i][p] * r.P[k][p];
      for (int m = 0; m < 21; ++m) r.Qt[p][m] = r.Q[m][p];
      r.Qt[p][21] = 0.0;
    }
    return r;
  }();
  return t;
}

}  // namespace

void LocalTriangle::point_rotations(const Vec18& q, double* B0, double* B1) const {
  const PointTable& t = points();
  const Eigen::Vector3d d = H_.lazyProduct(q.segment<9>(6));
  const double dc0 = C_[0] * d(0), dc1 = C_[1] * d(1), dc2 = C_[2] * d(2);
  const double ds0 = S_[0] * d(0), ds1 = S_[1] * d(1), ds2 = S_[2] * d(2);
  const double bx0 = q(7), bx1 = q(10), bx2 = q(13), by0 = q(8), by1 = q(11), by2 = q(14);
  for (int p = 0; p < PointTable::n; ++p) {
    B0[p] = t.a[0][p] * bx0 + t.a[1][p] * bx1 + t.a[2][p] * bx2 + t.P[0][p] * dc0 +
            t.P[1][p] * dc1 + t.P[2][p] * dc2;
    B1[p] = t.a[0][p] * by0 + t.a[1][p] * by1 + t.a[2][p] * by2 + t.P[0][p] * ds0 +
            t.P[1][p] * ds1 + t.P[2][p] * ds2;
  }
}

double LocalTriangle::energy(const Vec18& q, bool nonlinear) const {
  double U = 0.5 * q.dot(linear_stiffness() * q);
  if (!nonlinear) return U;
  constexpr int n = PointTable::n;
  const PointTable& t = points();
  double B0[n], B1[n];
  point_rotations(q, B0, B1);
  const Eigen::Vector3d em = Bm_ * q.segment<6>(0);
  for (int p = 0; p < n; ++p) {
    const double b0 = B0[p], b1 = B1[p];
    const Eigen::Vector3d en(0.5 * b0 * b0, 0.5 * b1 * b1, b0 * b1);
    U += t.w[p] * area_ * (em.dot(sec_.Dm * en) + 0.5 * en.dot(sec_.Dm * en));
  }
  return U;
}

// U_N1 + U_N2 = sum_p w_p [em.Dm en_p + en_p.Dm en_p / 2], en_p = en(b_p), b_p = N_p qb.
// With G_p = d en/d b = [b0 0; 0 b1; b1 b0] and Nf_p = Dm (em + en_p):
//   dU/d um = Bm^T Dm sum_p w_p en_p,        dU/d qb = sum_p N_p^T (w_p G_p^T Nf_p),
//   d2U/d um d qb = Bm^T Dm sum_p w_p G_p N_p,
//   d2U/d qb2 = sum_p N_p^T C_p N_p,  C_p = w_p (G_p^T Dm G_p + [Nf0 Nf2; Nf2 Nf1]).
// N_p is never formed: by beta_matrix, N_p qb = L_p z in the 9 variables
//   z = (bx_0..2, by_0..2, d_0..2),  d = H qb (the mid-edge increments),
//   L_p = [a_p 0 P_p o C; 0 a_p P_p o S]   (P_pk = 4 a_pk a_p(k+1), (P o C)_k = P_k C_k),
// so with s_p = w_p G_p^T Nf_p the gradient is
//   dU/d bx_i = sum_p a_pi s_p0,  dU/d by_i = sum_p a_pi s_p1,  dU/d qb += H^T g_d,
//   g_dk = C_k sum_p P_pk s_p0 + S_k sum_p P_pk s_p1,
// and the Hessian in z, sum_p L_p^T C_p L_p, has the blocks (c = C_p's entries)
//   (bx_i, bx_j) = sum c00 a_i a_j,  (bx, by): c01,  (by, by): c11,
//   (bx_i, d_k) = C_k sum c00 a_i P_k + S_k sum c01 a_i P_k,  (by_i, d_k): c01, c11,
//   (d_k, d_l) = sum P_k P_l (c00 C_k C_l + c01 (C_k S_l + S_k C_l) + c11 S_k S_l),
// i.e. 3 x 21 moments of c against the rule's products (PointTable::Q), then mapped to qb
// by the selection of bx, by and d = H qb. The coupling sum_p w_p G_p N_p likewise is
// [Sa(b0) 0 C o SP(b0); 0 Sa(b1) S o SP(b1); Sa(b1) Sa(b0) C o SP(b1) + S o SP(b0)] in z,
// Sa(b) = sum_p w_p b_p a_p, SP(b) = sum_p w_p b_p P_p. The rule's a_p, P_p, Q are shared by
// every element: no per-point data is stored or read per element. (C_p is symmetric for
// the symmetric Dm of an elastic section; c01 is its mean off-diagonal.)
void LocalTriangle::gradient_hessian(const Vec18& q, bool nonlinear, Vec18& g, Mat18* H) const {
  // g = K0 q by its nonzero blocks (membrane + drilling, bending; no membrane-bending block).
  // lazyProduct: coefficient-based fixed-size products (a 9 x 9 block is above Eigen's
  // threshold for its runtime-dispatched GEMV, which costs more than the product here).
  const double tsum = q(15) + q(16) + q(17);
  const double om = omega_.dot(q.segment<6>(0));
  g.segment<6>(0).noalias() = Km_.lazyProduct(q.segment<6>(0));
  g.segment<6>(0) -= (kd_ * tsum) * omega_.transpose();
  g.segment<9>(6).noalias() = Kb_.lazyProduct(q.segment<9>(6));
  for (int i = 0; i < 3; ++i) g(15 + i) = kd_ * (q(15 + i) - om);
  if (H) fill_linear(*H);
  if (!nonlinear) return;
  constexpr int n = PointTable::n;
  const PointTable& t = points();
  alignas(16) double B0[n], B1[n], s0[n], s1[n];
  point_rotations(q, B0, B1);
  const Eigen::Vector3d em = Bm_ * q.segment<6>(0);
  const Eigen::Matrix3d& Dm = sec_.Dm;
  const double D00 = Dm(0, 0), D01 = Dm(0, 1), D02 = Dm(0, 2), D10 = Dm(1, 0), D11 = Dm(1, 1),
               D12 = Dm(1, 2), D20 = Dm(2, 0), D21 = Dm(2, 1), D22 = Dm(2, 2);
  // The point loops carry no reduction (the sums follow in their own loops, in the same
  // order), so that the compiler vectorizes them over the points.
  alignas(16) double n0[n], n1[n], n2[n], f0[n], f1[n], f2[n], wp[n];
  for (int p = 0; p < n; ++p) {
    const double b0 = B0[p], b1 = B1[p];
    const double w = t.w[p] * area_;
    n0[p] = 0.5 * b0 * b0;
    n1[p] = 0.5 * b1 * b1;
    n2[p] = b0 * b1;
    const double m0 = em(0) + n0[p], m1 = em(1) + n1[p], m2 = em(2) + n2[p];
    f0[p] = D00 * m0 + D01 * m1 + D02 * m2;  // membrane force resultant Nf
    f1[p] = D10 * m0 + D11 * m1 + D12 * m2;
    f2[p] = D20 * m0 + D21 * m1 + D22 * m2;
    s0[p] = w * (b0 * f0[p] + b1 * f2[p]);
    s1[p] = w * (b1 * f1[p] + b0 * f2[p]);
    wp[p] = w;
  }
  double es0 = 0.0, es1 = 0.0, es2 = 0.0;
  for (int p = 0; p < n; ++p) {
    es0 += wp[p] * n0[p];
    es1 += wp[p] * n1[p];
    es2 += wp[p] * n2[p];
  }
  // (ga_k, gp_k) = sum_p (a_pk, P_pk) (s0_p, s1_p), two lanes at once.
  Eigen::Vector2d ga[3], gp[3];
  for (int k = 0; k < 3; ++k) {
    ga[k].setZero();
    gp[k].setZero();
    for (int p = 0; p < n; ++p) {
      const Eigen::Vector2d sp(s0[p], s1[p]);
      ga[k] += t.a[k][p] * sp;
      gp[k] += t.P[k][p] * sp;
    }
  }
  g.segment<6>(0).noalias() += Bm_.transpose() * (Dm * Eigen::Vector3d(es0, es1, es2));
  Eigen::Vector3d gd;
  for (int k = 0; k < 3; ++k) {
    gd(k) = C_[std::size_t(k)] * gp[k][0] + S_[std::size_t(k)] * gp[k][1];
    g(7 + 3 * k) += ga[k][0];
    g(8 + 3 * k) += ga[k][1];
  }
  g.segment<9>(6).noalias() += H_.transpose().lazyProduct(gd);
  if (!H) return;
  alignas(16) double c00[n], c01[n], c11[n], wb0[n], wb1[n];
  for (int p = 0; p < n; ++p) {
    const double b0 = B0[p], b1 = B1[p], w = wp[p];
    // C_p = w (G^T Dm G + [f0 f2; f2 f1]).
    const double g00 = (b0 * D00 + b1 * D20) * b0 + (b0 * D02 + b1 * D22) * b1;
    const double g01 = (b0 * D01 + b1 * D21) * b1 + (b0 * D02 + b1 * D22) * b0;
    const double g10 = (b1 * D10 + b0 * D20) * b0 + (b1 * D12 + b0 * D22) * b1;
    const double g11 = (b1 * D11 + b0 * D21) * b1 + (b1 * D12 + b0 * D22) * b0;
    c00[p] = w * (g00 + f0[p]);
    c01[p] = w * (0.5 * (g01 + g10) + f2[p]);
    c11[p] = w * (g11 + f1[p]);
    wb0[p] = w * b0;
    wb1[p] = w * b1;
  }
  // Moments M[c][r] = sum_p c_p Q[r][p] (along r, one point at a time) and the coupling
  // sums Sa, SP.
  // (Blocks of two products at a time, so that the six partial sums stay in registers.)
  alignas(16) double M[3][22];
  for (int r = 0; r < 22; r += 2) {
    Eigen::Vector2d m0 = Eigen::Vector2d::Zero(), m1 = m0, m2 = m0;
    for (int p = 0; p < n; ++p) {
      const Eigen::Vector2d q = Eigen::Map<const Eigen::Vector2d, Eigen::Aligned16>(t.Qt[p] + r);
      m0 += c00[p] * q;
      m1 += c01[p] * q;
      m2 += c11[p] * q;
    }
    Eigen::Map<Eigen::Vector2d>(M[0] + r) = m0;
    Eigen::Map<Eigen::Vector2d>(M[1] + r) = m1;
    Eigen::Map<Eigen::Vector2d>(M[2] + r) = m2;
  }
  double Sa0[3], Sa1[3], SP0[3], SP1[3];
  for (int k = 0; k < 3; ++k) {
    Eigen::Vector2d sa = Eigen::Vector2d::Zero(), sP = Eigen::Vector2d::Zero();
    for (int p = 0; p < n; ++p) {
      const Eigen::Vector2d wb(wb0[p], wb1[p]);
      sa += t.a[k][p] * wb;
      sP += t.P[k][p] * wb;
    }
    Sa0[k] = sa[0];
    Sa1[k] = sa[1];
    SP0[k] = sP[0];
    SP1[k] = sP[1];
  }
  // Hessian in z: Hss (bx, by; 6 x 6), Hsd (6 x 3), Hdd (3 x 3).
  Eigen::Matrix<double, 6, 6> Hss;
  Eigen::Matrix<double, 6, 3> Hsd;
  Eigen::Matrix3d Hdd;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const int r = pair_index(i, j);
      Hss(i, j) = M[0][r];
      Hss(i, 3 + j) = Hss(3 + j, i) = M[1][r];
      Hss(3 + i, 3 + j) = M[2][r];
      const double Ci = C_[std::size_t(i)], Si = S_[std::size_t(i)];
      const double Cj = C_[std::size_t(j)], Sj = S_[std::size_t(j)];
      const int rp = 15 + r, ra = 6 + 3 * i + j;  // (P_i P_j), (a_i P_j)
      Hdd(i, j) = Ci * Cj * M[0][rp] + (Ci * Sj + Si * Cj) * M[1][rp] + Si * Sj * M[2][rp];
      Hsd(i, j) = Cj * M[0][ra] + Sj * M[1][ra];
      Hsd(3 + i, j) = Cj * M[1][ra] + Sj * M[2][ra];
    }
  // To qb: z_s = qb(sel_s) (bx_i = qb(3i + 1), by_i = qb(3i + 2)), d = H qb.
  static constexpr int kSel[6] = {1, 4, 7, 2, 5, 8};
  const Eigen::Matrix<double, 6, 9> A = Hsd.lazyProduct(H_);
  const Eigen::Matrix<double, 3, 9> Bd = Hdd.lazyProduct(H_);
  Eigen::Matrix<double, 9, 9> Hq = H_.transpose().lazyProduct(Bd);
  for (int a = 0; a < 6; ++a) {
    Hq.row(kSel[a]) += A.row(a);
    Hq.col(kSel[a]) += A.row(a).transpose();
    for (int b = 0; b < 6; ++b) Hq(kSel[a], kSel[b]) += Hss(a, b);
  }
  H->block<9, 9>(6, 6) += Hq;
  // Coupling G z (3 x 9 in z), then to qb and through Bm^T Dm.
  Eigen::Matrix<double, 3, 9> Gq = Eigen::Matrix<double, 3, 9>::Zero();
  Eigen::Matrix3d Gd;
  for (int k = 0; k < 3; ++k) {
    const double Ck = C_[std::size_t(k)], Sk = S_[std::size_t(k)];
    Gq(0, 3 * k + 1) = Sa0[k];
    Gq(1, 3 * k + 2) = Sa1[k];
    Gq(2, 3 * k + 1) = Sa1[k];
    Gq(2, 3 * k + 2) = Sa0[k];
    Gd(0, k) = Ck * SP0[k];
    Gd(1, k) = Sk * SP1[k];
    Gd(2, k) = Ck * SP1[k] + Sk * SP0[k];
  }
  Gq.noalias() += Gd.lazyProduct(H_);
  // Bm^T X by its nonzeros (each column of Bm has two: (Nx, Ny) in rows (0, 2) or (2, 1)).
  const Eigen::Matrix<double, 3, 9> X = Dm.lazyProduct(Gq);
  Eigen::Matrix<double, 6, 9> Kmb;
  for (int i = 0; i < 3; ++i) {
    Kmb.row(2 * i) = Nx_[std::size_t(i)] * X.row(0) + Ny_[std::size_t(i)] * X.row(2);
    Kmb.row(2 * i + 1) = Ny_[std::size_t(i)] * X.row(1) + Nx_[std::size_t(i)] * X.row(2);
  }
  H->block<6, 9>(0, 6) += Kmb;
  H->block<9, 6>(6, 0) += Kmb.transpose();
}

}  // namespace dela::plate
