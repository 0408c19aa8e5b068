// The wing case builder (coupled/wing_case.hpp) on a small tapered, swept NACA 0012 half wing
// (c_r = 1 m, c_t = 0.6 m, b = 1.5 m, quarter-chord sweep 25 deg; coarse fluid mesh h = 4 in a
// far field of 4 c_r, plate 4 x 6 x 2):
//  - the planform passed to the plate (leading-edge sweep from the quarter-chord sweep) and the
//    plate thickness and fairing density it derives;
//  - the built meshes map with zero refusals: every wall node projects inside the planform
//    (worst distance at round-off), its offset is the section's half-thickness at its chord
//    station (the fairing), and every Gauss point finds an upper face above and a lower face
//    below the plate on the one closed wall group;
//  - bad input exits with one line naming the key: a chord <= 0, a sweep out of range, a point
//    file that is not a closed section, a key the builder sets given by the case too.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "core/case_runner.hpp"
#include "core/config.hpp"
#include "core/errors.hpp"
#include "coupled/coupled_config.hpp"
#include "coupled/wing_case.hpp"
#include "coupled/wing_section.hpp"

namespace dela {
namespace {

const double kCr = 1.0, kCt = 0.6, kB = 1.5, kSweep4 = 25.0;

std::string wing_case(const std::string& extra = "") {
  return "[case]\nmodel = coupled\nanalysis = transient\n[run]\nt_end = 1e-4\n"
         "[coupled]\nrho_inf = 1.2\na_inf = 340\nupper_groups = wall\nlower_groups = wall\npoint = tip_trailing\n"
         "[coupled_wing]\nsection = naca4\nnaca = 0012\nstations = 40\nroot_chord = 1\ntip_chord = 0.6\nspan = 1.5\n"
         "sweep_deg = 25\nsweep_chord_fraction = 0.25\nh_over_cr = 0.02\nfairing_density = 100\nfar_field = 4\n"
         "[euler]\nmach = 0.8\nthreads = 1\n"
         "[euler_mesh]\nh = 4\n"
         "[euler_boundary]\nwall = wall\nsymmetry = symmetry\nfarfield = farfield\n"
         "[plate_fe]\nstructure = linear\nn_chord = 4\nn_span = 6\nE = 7e10\nnu = 0.3\nrho = 2700\nprobe = tip_leading\n" +
         extra;
}

Config with(const std::vector<std::string>& overrides) {
  RawConfig raw = RawConfig::from_text(wing_case(), "wing.cfg");
  raw.apply_overrides(overrides);
  return load_case(raw);
}

TEST(WingCase, PlanformThicknessAndFairingGoToThePlate) {
  coupled::WingBuild w;
  const Config c = coupled::build_wing_case(with({}), &w);
  ASSERT_TRUE(w.built);
  const double lam = std::atan(std::tan(kSweep4 * M_PI / 180) + 0.25 * (kCr - kCt) / kB) * 180 / M_PI;
  EXPECT_NEAR(w.sweep_le_deg, lam, 1e-12);
  EXPECT_NEAR(c.real("plate_fe.sweep_deg"), lam, 1e-12);
  EXPECT_NEAR(w.x_le_tip, kB * std::tan(lam * M_PI / 180), 1e-12);
  EXPECT_EQ(c.real("plate_fe.root_chord"), kCr);
  EXPECT_EQ(c.real("plate_fe.tip_chord"), kCt);
  EXPECT_EQ(c.real("plate_fe.span"), kB);
  EXPECT_EQ(c.text("plate_fe.mesh"), "planform");
  EXPECT_EQ(c.text("plate_fe.supports"), "root: all");
  EXPECT_NEAR(c.real("plate_fe.thickness"), 0.02 * kCr, 1e-15);
  // Fairing: 100 kg/m^3 x (wing volume - plate volume) over the plate volume.
  const double area_c = 10 * 0.12 * (0.2969 * 2.0 / 3 - 0.126 / 2 - 0.3516 / 3 + 0.2843 / 4 - 0.1036 / 5);
  const double V = area_c * kB / 3 * (kCr * kCr + kCr * kCt + kCt * kCt), A = 0.5 * (kCr + kCt) * kB;
  const double rho = 2700 + 100 * (V - 0.02 * A) / (0.02 * A);
  EXPECT_NEAR(c.real("plate_fe.rho"), rho, 2e-3 * (rho - 2700));  // the section area to 40 stations
  EXPECT_NEAR(w.fairing_mass, 100 * (V - 0.02 * A), 2e-3 * w.fairing_mass);
  EXPECT_TRUE(std::filesystem::exists(w.geo));
}

TEST(WingCase, BuiltMeshesMapWithZeroRefusalsAndTheFairingOffsets) {
  const auto m = coupled::make_coupled_model(with({}));
  const auto& map = m->surface_map();
  const auto& fluid = m->fluid().mesh();
  EXPECT_LT(map.worst_node_distance(), 1e-12);
  EXPECT_LT(map.worst_gauss_distance(), 1e-12);
  ASSERT_GT(map.wall_nodes().size(), 100u);
  // coupled.point = tip_trailing beside plate_fe.probe = tip_leading: two u_z columns.
  const auto names = m->diagnostic_names();
  ASSERT_GE(names.size(), 2u);
  EXPECT_EQ(names[names.size() - 2], "probe_uz [m]");
  EXPECT_EQ(names.back(), "point_uz [m]");
  const double x_le_tip = kB * (std::tan(kSweep4 * M_PI / 180) + 0.25 * (kCr - kCt) / kB);
  double worst = 0;
  for (const auto& w : map.wall_nodes()) {
    const double x = fluid.x[3 * std::size_t(w.node)], y = fluid.x[3 * std::size_t(w.node) + 1];
    const double eta = y / kB, c = kCr + (kCt - kCr) * eta, xi = (x - x_le_tip * eta) / c;
    ASSERT_GE(xi, -1e-12);
    ASSERT_LE(xi, 1 + 1e-12);
    // Offset = the half-thickness at the node's chord station (on the tip face: inside it).
    const double zt = coupled::naca4_half_thickness(std::clamp(xi, 0.0, 1.0), 0.12, true) * c;
    if (y < kB - 1e-9) worst = std::max(worst, std::abs(std::abs(w.z) - zt) / c);
    else EXPECT_LE(std::abs(w.z), zt * (1 + 1e-3) + 1e-9);
  }
  // The .geo's splines through 39 stations against the thickness form: the nose is the worst.
  EXPECT_LT(worst, 2e-3);
  // Every Gauss point: an upper face above the plate, a lower one below.
  const std::size_t ne = m->structure().structure().mesh().num_elements();
  for (std::size_t e = 0; e < ne; ++e)
    for (std::size_t g = 0; g < map.gauss_per_element(); ++g)
      for (int side = 0; side < 2; ++side) {
        const auto& gm = map.gauss(e, g, side);
        ASSERT_GE(gm.face, 0);
        double z = 0;
        for (int k = 0; k < 3; ++k) z += fluid.x[3 * std::size_t(fluid.face(std::size_t(gm.face))[k]) + 2] / 3;
        EXPECT_GT(side == 0 ? z : -z, 0.0) << "element " << e << " point " << g << " side " << side;
      }
}

void refused(const std::vector<std::string>& overrides, const std::string& key, const std::string& fragment) {
  try {
    coupled::build_wing_case(with(overrides));
    ADD_FAILURE() << overrides.front() << " was accepted";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(key), std::string::npos) << m;
    EXPECT_NE(m.find(fragment), std::string::npos) << m;
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
  }
}

TEST(WingCase, BadInputNamesTheKey) {
  refused({"coupled_wing.tip_chord=0"}, "coupled_wing.tip_chord", "");
  refused({"coupled_wing.root_chord=-1"}, "coupled_wing.root_chord", "");
  refused({"coupled_wing.h_over_cr=-0.01"}, "coupled_wing.h_over_cr", "");
  refused({"coupled_wing.sweep_deg=65"}, "coupled_wing.sweep_deg", "");
  refused({"coupled_wing.sweep_deg=55", "coupled_wing.sweep_chord_fraction=1", "coupled_wing.tip_chord=0.1"},
          "coupled_wing.sweep_deg", "allowed: -60 < leading-edge sweep < 60 deg");
  refused({"coupled_wing.naca=2412"}, "coupled_wing.naca", "allowed: 00tt");
  const auto open = std::filesystem::temp_directory_path() / "dela_wing_case_open.dat";
  std::ofstream(open) << "1 0\n0.75 0.04\n0.5 0.05\n0.25 0.045\n0.1 0.03\n0 0\n0.1 -0.03\n0.5 -0.05\n0.9 -0.01\n";
  refused({"coupled_wing.section=points", "coupled_wing.section_file=" + open.string()}, "coupled_wing.section_file",
          "not a closed section");
  refused({"coupled_wing.section=points"}, "coupled_wing.section_file", "required");
  refused({"euler_mesh.file=input/onera_m6.geo"}, "euler_mesh.file", "set by the wing builder");
  refused({"plate_fe.span=2"}, "plate_fe.span", "set by the wing builder");
  refused({"plate_fe.thickness=0.01"}, "coupled_wing.h_over_cr", "allowed: one of them");
  refused({"coupled_wing.h_over_t=0.1"}, "coupled_wing.h_over_t", "allowed: one of them");
}

}  // namespace
}  // namespace dela
