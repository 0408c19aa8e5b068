// Wing sections and planform relations (wing_section.hpp).
#include "coupled/wing_section.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace dela::coupled {

double WingSection::max_thickness() const {
  double t = 0;
  for (std::size_t k = 0; k < x.size(); ++k) t = std::max(t, upper[k] - lower[k]);
  return t;
}

double WingSection::area() const {
  double a = 0, x0 = 0, t0 = 0;
  for (std::size_t k = 0; k <= x.size(); ++k) {
    const double x1 = k < x.size() ? x[k] : 1.0, t1 = k < x.size() ? upper[k] - lower[k] : 0.0;
    a += 0.5 * (x1 - x0) * (t0 + t1);
    x0 = x1, t0 = t1;
  }
  return a;
}

std::vector<double> cosine_stations(int n) {
  std::vector<double> x;
  for (int k = 1; k < n; ++k) x.push_back(0.5 * (1.0 - std::cos(M_PI * k / n)));
  return x;
}

double naca4_half_thickness(double x, double t, bool closed_te) {
  const double a4 = closed_te ? 0.1036 : 0.1015;
  return 5.0 * t * (0.2969 * std::sqrt(x) - 0.1260 * x - 0.3516 * x * x + 0.2843 * x * x * x - a4 * x * x * x * x);
}

double naca4_thickness_from_digits(const std::string& d) {
  const bool digits = d.size() == 4 && std::all_of(d.begin(), d.end(), [](char ch) { return std::isdigit(ch) != 0; });
  if (!digits || d[0] != '0' || d[1] != '0')
    throw std::invalid_argument("'" + d + "' is not a NACA 4-digit thickness form (allowed: 00tt, tt = 01 .. 40)");
  const int tt = std::stoi(d.substr(2));
  if (tt < 1 || tt > 40) throw std::invalid_argument("'" + d + "': thickness tt must be 01 .. 40 (allowed: 00tt)");
  return tt / 100.0;
}

WingSection naca4_section(double t, int n) {
  WingSection s;
  s.x = cosine_stations(n);
  for (double x : s.x) {
    const double z = naca4_half_thickness(x, t, true);
    s.upper.push_back(z), s.lower.push_back(-z);
  }
  return s;
}

namespace {

// z of the polyline (xs increasing) at x, linear.
double interpolate(const std::vector<double>& xs, const std::vector<double>& zs, double x) {
  const auto it = std::upper_bound(xs.begin(), xs.end(), x);
  const std::size_t j = std::clamp<std::size_t>(std::size_t(it - xs.begin()), 1, xs.size() - 1);
  const double w = (x - xs[j - 1]) / (xs[j] - xs[j - 1]);
  return (1 - w) * zs[j - 1] + w * zs[j];
}

}  // namespace

WingSection point_file_section(const std::filesystem::path& file, int n) {
  const std::string name = file.string();
  std::ifstream in(file);
  if (!in) throw std::invalid_argument(name + ": cannot open the section point file");
  std::vector<double> X, Z;
  std::string line;
  int lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    std::istringstream ls(line);
    std::string first;
    if (!(ls >> first) || first[0] == '#') continue;
    char* end = nullptr;
    const double x = std::strtod(first.c_str(), &end);
    if (end == first.c_str()) continue;  // a header line
    double z;
    if (*end != '\0' || !(ls >> z) || !std::isfinite(x) || !std::isfinite(z))
      throw std::invalid_argument(name + ":" + std::to_string(lineno) + ": expected two numbers 'x z'");
    X.push_back(x), Z.push_back(z);
  }
  auto bad = [&](const std::string& why) -> std::invalid_argument {
    return std::invalid_argument(name + ": not a closed section: " + why +
                                 " (allowed: points from the trailing edge over one surface to the leading edge and "
                                 "back over the other, both ends at the largest x)");
  };
  if (X.size() < 8) throw bad("fewer than 8 points");
  const std::size_t le = std::size_t(std::min_element(X.begin(), X.end()) - X.begin());
  const double xmax = *std::max_element(X.begin(), X.end()), chord0 = xmax - X[le];
  if (!(chord0 > 0)) throw bad("no chord");
  if (X.front() < xmax - 1e-3 * chord0 || X.back() < xmax - 1e-3 * chord0)
    throw bad("an end is not at the trailing edge");
  if (std::abs(Z.front() - Z.back()) > 0.02 * chord0) throw bad("the base gap is more than 2 % of the chord");
  if (le == 0 || le + 1 == X.size()) throw bad("the leading edge is an end point");
  for (std::size_t k = 1; k <= le; ++k)
    if (!(X[k] < X[k - 1])) throw bad("x does not decrease towards the leading edge at point " + std::to_string(k + 1));
  for (std::size_t k = le + 1; k < X.size(); ++k)
    if (!(X[k] > X[k - 1])) throw bad("x does not increase towards the trailing edge at point " + std::to_string(k + 1));

  // Normalise: leading edge to (0, 0), base mid-point to (1, 0).
  const double xl = X[le], zl = Z[le], xt = 0.5 * (X.front() + X.back()), zt = 0.5 * (Z.front() + Z.back());
  const double cx = xt - xl, cz = zt - zl, c2 = cx * cx + cz * cz;
  std::vector<double> a_x, a_z, b_x, b_z;  // the two surfaces, increasing x
  for (std::size_t k = 0; k < X.size(); ++k) {
    const double dx = X[k] - xl, dz = Z[k] - zl;
    const double u = (dx * cx + dz * cz) / c2, w = (dz * cx - dx * cz) / c2;
    if (k <= le) a_x.insert(a_x.begin(), u), a_z.insert(a_z.begin(), w);
    if (k >= le) b_x.push_back(u), b_z.push_back(w);
  }
  for (const auto* v : {&a_x, &b_x})
    for (std::size_t k = 1; k < v->size(); ++k)
      if (!((*v)[k] > (*v)[k - 1])) throw bad("a surface folds back along the chord line");
  double mean_a = 0, mean_b = 0;
  for (double z : a_z) mean_a += z / double(a_z.size());
  for (double z : b_z) mean_b += z / double(b_z.size());
  if (mean_b > mean_a) std::swap(a_x, b_x), std::swap(a_z, b_z);
  WingSection s;
  s.x = cosine_stations(n);
  const double gu = interpolate(a_x, a_z, 1.0), gl = interpolate(b_x, b_z, 1.0);
  for (double x : s.x) {
    const double zu = interpolate(a_x, a_z, x) - x * gu, zw = interpolate(b_x, b_z, x) - x * gl;
    if (!(zu > zw)) throw bad("the surfaces cross at x/c = " + std::to_string(x));
    s.upper.push_back(zu), s.lower.push_back(zw);
  }
  return s;
}

double leading_edge_sweep_deg(double sweep_f_deg, double f, double root_chord, double tip_chord, double span) {
  const double t = std::tan(sweep_f_deg * M_PI / 180.0) + f * (root_chord - tip_chord) / span;
  return std::atan(t) * 180.0 / M_PI;
}

double tip_leading_edge_x(double sweep_le_deg, double span) { return span * std::tan(sweep_le_deg * M_PI / 180.0); }

}  // namespace dela::coupled
