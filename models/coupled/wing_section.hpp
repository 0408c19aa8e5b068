// Wing sections and planforms of the wing case builder (wing_case.hpp): the aerodynamic shape
// around the flat plate (Seber & Bendiksen 2008, Sec. II.A: a thin flat plate of the wing's
// planform covered by a fairing that forms the aerofoil).
//
// A section is the upper and lower ordinates z_u(x), z_l(x) in chords at stations x strictly
// inside (0, 1), with the leading edge at (0, 0) and a sharp trailing edge at (1, 0): the chord
// of the section is the chord of the plate, so every wall node of the wing lies over the plate.
//
// NACA 4-digit thickness form (Abbott & von Doenhoff, Theory of Wing Sections, 1959, the
// four-digit thickness distribution of Ch. 6; ordinates of NACA 0012 in App. I), t in chords:
//   z_t(x) = 5 t (0.29690 sqrt(x) - 0.12600 x - 0.35160 x^2 + 0.28430 x^3 - a4 x^4),
// a4 = 0.10150 (the tabulated sections: a trailing edge of thickness 2 z_t(1) = 0.0021 c at
// t = 0.1) or 0.10360 (the common closed-trailing-edge variant, z_t(1) = 0; the builder uses it,
// so that the edge is sharp; it changes z_t by 5 t 0.0021 x^4 at most, 0.13 % of c at t = 0.12).
// The NACA 6-series thickness forms have no closed form (Abbott & von Doenhoff tabulate them);
// give such a section as a point file.
//
// Point file: two numbers (x z) per line; lines that do not start with a number (headers such
// as Tecplot's `variables=` / `zone`) and `#` comments are skipped. The points must go from the
// trailing edge over one surface to the leading edge (least x) and back over the other to the
// trailing edge: both ends at the largest x, x strictly monotone on each surface, a base gap
// |z_first - z_last| of at most 2 % of the chord (a blunt base is closed), the upper surface above
// the lower. The section is normalised: the chord line from the leading-edge point to the base
// mid-point becomes (0, 0)-(1, 0) (rotation and scale), each surface is interpolated linearly at
// the stations, and a blunt base is closed by subtracting x z(1) from each surface (the NACA
// closed-edge device; it moves the surface by at most half the base gap).
//
// Planform: root chord c_r, tip chord c_t, semi-span b, straight edges; the sweep Lambda_f of
// the line at chord fraction f gives the leading-edge sweep
//   tan Lambda_LE = tan Lambda_f + f (c_r - c_t) / b,
// since x_f(y) = x_LE(y) + f c(y) and c(y) = c_r + (c_t - c_r) y / b; tip leading edge at
// x = b tan Lambda_LE.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace dela::coupled {

struct WingSection {
  std::vector<double> x, upper, lower;  // stations in (0, 1), z/c of each surface
  double max_thickness() const;         // max (z_u - z_l) over the stations [chords]
  // Area of the section [chords^2]: int_0^1 (z_u - z_l) dx, trapezoidal with 0 at both ends.
  double area() const;
};

// Cosine-spaced stations x_k = (1 - cos(pi k / n)) / 2, k = 1 .. n - 1.
std::vector<double> cosine_stations(int n);

// Half-thickness z_t(x) of the NACA 4-digit form of thickness t; closed_te selects a4 = 0.1036.
double naca4_half_thickness(double x, double t, bool closed_te);
// "00tt" -> t = tt / 100; throws std::invalid_argument unless four digits with zero camber
// (the first two) and 01 <= tt <= 40.
double naca4_thickness_from_digits(const std::string& digits);
WingSection naca4_section(double t, int n);

// Throws std::invalid_argument (one line, naming the file and what is wrong) for a file that
// cannot be read or is not a closed section in the sense above.
WingSection point_file_section(const std::filesystem::path& file, int n);

// Leading-edge sweep [deg] of a planform whose line at chord fraction f has sweep sweep_f_deg.
double leading_edge_sweep_deg(double sweep_f_deg, double f, double root_chord, double tip_chord, double span);
// x of the tip leading edge.
double tip_leading_edge_x(double sweep_le_deg, double span);

}  // namespace dela::coupled
