// Wing sections and planform relations of the wing case builder (coupled/wing_section.hpp):
//  - the NACA 4-digit thickness form against the ordinates of NACA 0012 tabulated by Abbott &
//    von Doenhoff (Theory of Wing Sections, 1959, App. I: y/c in percent to three decimals), and
//    the closed-edge variant against its closed form;
//  - the section area against the exact integral of the thickness form;
//  - the leading-edge sweep from the sweep of another chord line, and the tip leading edge of
//    the ONERA M6 (b tan 30 deg = 0.6907 m; 690.6 mm in the STEP file, input/onera_m6.geo);
//  - a point file: normalised to the chord, and refused (one line naming the file) when it is
//    not a closed section.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "coupled/wing_section.hpp"

namespace dela::coupled {
namespace {

TEST(WingSection, Naca0012MatchesTheTabulatedOrdinates) {
  // x/c and y/c [%] of NACA 0012 (Abbott & von Doenhoff, App. I).
  const double table[][2] = {{1.25, 1.894}, {2.5, 2.615}, {5, 3.555},  {7.5, 4.200}, {10, 4.683},
                             {15, 5.345},   {20, 5.737},  {25, 5.941}, {30, 6.002},  {40, 5.803},
                             {50, 5.294},   {60, 4.563},  {70, 3.664}, {80, 2.623},  {90, 1.448},
                             {95, 0.807},   {100, 0.126}};
  for (const auto& r : table) {
    const double x = r[0] / 100;
    // The table rounds to 0.0005 % of the chord.
    EXPECT_NEAR(100 * naca4_half_thickness(x, 0.12, false), r[1], 6e-4) << "x/c = " << x;
    // Closed edge: a4 = 0.1036 instead of 0.1015, i.e. 5 t 0.0021 x^4 thinner.
    EXPECT_NEAR(naca4_half_thickness(x, 0.12, true), naca4_half_thickness(x, 0.12, false) - 5 * 0.12 * 0.0021 * std::pow(x, 4),
                1e-15);
  }
  EXPECT_NEAR(naca4_half_thickness(1.0, 0.12, true), 0.0, 1e-15);
  EXPECT_DOUBLE_EQ(naca4_thickness_from_digits("0012"), 0.12);
  for (const char* bad : {"2412", "0000", "0041", "012", "00x2"}) EXPECT_THROW(naca4_thickness_from_digits(bad), std::invalid_argument) << bad;
}

TEST(WingSection, Naca4SectionThicknessAndArea) {
  const WingSection s = naca4_section(0.10, 200);
  ASSERT_EQ(s.x.size(), 199u);
  for (std::size_t k = 0; k < s.x.size(); ++k) EXPECT_DOUBLE_EQ(s.upper[k], -s.lower[k]);
  EXPECT_NEAR(s.max_thickness(), 0.10, 1e-4);  // the form's maximum is t (at x = 0.30), stations 0.8 % apart
  // int_0^1 2 z_t dx = 10 t (0.2969 (2/3) - 0.126/2 - 0.3516/3 + 0.2843/4 - 0.1036/5).
  const double exact = 10 * 0.10 * (0.2969 * 2.0 / 3 - 0.126 / 2 - 0.3516 / 3 + 0.2843 / 4 - 0.1036 / 5);
  EXPECT_NEAR(s.area(), exact, 2e-5 * exact * 10);  // trapezoidal with the sqrt(x) nose: error 1e-4 relative
}

TEST(WingSection, SweepAtAChordFractionGivesTheLeadingEdgeSweep) {
  const double cr = 0.8059, ct = 0.45292, b = 1.1963;
  EXPECT_NEAR(tip_leading_edge_x(30.0, b), 0.69068, 1e-5);
  // The quarter-chord line of the M6: x_{c/4}(b) - x_{c/4}(0) = b tan 30 + (ct - cr)/4.
  const double lam4 = std::atan((b * std::tan(M_PI / 6) + 0.25 * (ct - cr)) / b) * 180 / M_PI;
  EXPECT_NEAR(leading_edge_sweep_deg(lam4, 0.25, cr, ct, b), 30.0, 1e-12);
  EXPECT_NEAR(leading_edge_sweep_deg(30.0, 0.0, cr, ct, b), 30.0, 1e-12);
  // Untapered: every chord line has the same sweep.
  EXPECT_NEAR(leading_edge_sweep_deg(20.0, 0.7, 1.0, 1.0, 3.0), 20.0, 1e-12);
  // Trailing-edge sweep 0 of a tapered wing: tan LE = (cr - ct) / b.
  EXPECT_NEAR(std::tan(leading_edge_sweep_deg(0.0, 1.0, 2.0, 1.0, 4.0) * M_PI / 180), 0.25, 1e-14);
}

std::filesystem::path write(const std::string& name, const std::string& text) {
  const auto p = std::filesystem::temp_directory_path() / ("dela_wing_section_" + name);
  std::ofstream(p) << text;
  return p;
}

TEST(WingSection, PointFileIsNormalisedToTheChord) {
  // A NACA 0010 (closed edge) at twice the size, shifted, with a Tecplot header, TE -> upper -> LE
  // -> lower -> TE; a blunt base of 0.4 % c on top.
  std::string t = "variables=\"X\",\"Z\"\nzone T=\"test\"\n";
  const auto xs = cosine_stations(120);
  auto line = [&](double x, double z) { t += std::to_string(3 + 2 * x) + " " + std::to_string(1 + 2 * z) + "\n"; };
  line(1.0, 0.002);
  for (auto it = xs.rbegin(); it != xs.rend(); ++it) line(*it, naca4_half_thickness(*it, 0.1, true) + 0.002 * *it);
  line(0.0, 0.0);
  for (double x : xs) line(x, -naca4_half_thickness(x, 0.1, true) - 0.002 * x);
  line(1.0, -0.002);
  const WingSection s = point_file_section(write("naca.dat", t), 40);
  ASSERT_EQ(s.x.size(), 39u);
  for (std::size_t k = 0; k < s.x.size(); ++k) {
    const double z = naca4_half_thickness(s.x[k], 0.1, true);
    EXPECT_NEAR(s.upper[k], z, 2e-5) << s.x[k];  // linear interpolation between 120 stations, 6-digit file
    EXPECT_NEAR(s.lower[k], -z, 2e-5) << s.x[k];
  }
}

TEST(WingSection, PointFileThatIsNotAClosedSectionIsRefused) {
  const std::string te = "1 0\n0.75 0.04\n0.5 0.05\n0.25 0.045\n0.1 0.03\n0 0\n";
  const std::string lower = "0.1 -0.03\n0.25 -0.045\n0.5 -0.05\n0.75 -0.04\n";
  auto refused = [&](const std::string& name, const std::string& text, const std::string& fragment) {
    const auto p = write(name, text);
    try {
      point_file_section(p, 20);
      ADD_FAILURE() << name << " was accepted";
    } catch (const std::invalid_argument& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find(p.string()), std::string::npos) << m;
      EXPECT_NE(m.find(fragment), std::string::npos) << m;
      EXPECT_EQ(m.find('\n'), std::string::npos) << m;
    }
  };
  EXPECT_NO_THROW(point_file_section(write("ok.dat", te + lower + "1 0\n"), 20));
  refused("open.dat", te + lower, "an end is not at the trailing edge");
  refused("gap.dat", te + lower + "1 -0.05\n", "base gap");
  refused("fold.dat", te + "0.1 -0.03\n0.5 -0.05\n0.25 -0.045\n0.75 -0.04\n1 0\n", "does not increase");
  refused("cross.dat", "1 0\n0.75 0.04\n0.5 -0.06\n0.25 0.045\n0.1 0.03\n0 0\n" + lower + "1 0\n", "cross");
  refused("short.dat", "1 0\n0 0\n1 0\n", "fewer than 8 points");
  refused("text.dat", te + "0.5 abc\n" + lower + "1 0\n", "expected two numbers");
  refused("missing.dat", "", "fewer than 8 points");
  EXPECT_THROW(point_file_section("/nonexistent/section.dat", 20), std::invalid_argument);
}

}  // namespace
}  // namespace dela::coupled
