// The wing case builder ([coupled_wing]; issue 14 item 9): one case file describes a half wing
// (planform, section, plate thickness, fairing) and the builder makes, before the coupled model
// is built,
//   - the fluid mesh: input/coupled_wing.geo (symmetry plane at the root, half-sphere far field)
//     with the planform and the section assigned in front of it (wing_section.hpp), given to
//     [euler_mesh] file; gmsh meshes it once into the mesh cache (fem/gmsh_simplex.hpp);
//   - the structure: the plate of the same planform ([plate_fe] mesh = planform with root_chord,
//     tip_chord, span and the leading-edge sweep), clamped at the root (supports = root: all
//     unless the case gives supports), thickness h = h_over_cr c_r or h_over_t t_max c_r
//     (t_max the section's thickness ratio), else the case's plate_fe.thickness;
//   - the fairing (Seber & Bendiksen 2008, Sec. II.A: the plate "covered by balsa wood or
//     lightweight foam to form a smooth airfoil"): its mass, density x (wing volume - plate
//     volume), is spread uniformly over the plate: rho_eff = rho + m_f / (A h), A the planform
//     area. Its stiffness is neglected. Wing volume = section area x int c(y)^2 dy
//     = area_c (b / 3)(c_r^2 + c_r c_t + c_t^2).
// The wall (all wing surfaces, group `wall`) lies over the plate: the section's chord is the
// plate's, so every wall node projects into the planform (coupled.map_tolerance), and the
// surface map sorts the faces into the upper and lower side of the plate (surface_map.hpp).
#pragma once

#include <filesystem>
#include <string>

#include "core/config.hpp"
#include "core/options.hpp"

namespace dela::coupled {

struct WingOptions {
  std::string section = "none";   // none | naca4 | points
  std::string naca = "0012", section_file;
  int stations = 80;
  double root_chord = 1.0, tip_chord = 1.0, span = 1.0;
  double sweep_deg = 0.0, sweep_chord_fraction = 0.0;
  double h_over_cr = 0.0, h_over_t = 0.0;
  double fairing_density = 0.0;
  double far_field = 12.4;        // radius / c_r

  template <class B>
  static void bind(B& b) {
    using O = WingOptions;
    b.section("coupled_wing", "wing case builder: planform, section, plate and fairing -> fluid and plate meshes")
        .choice("section", &O::section, {"none", "naca4", "points"},
                "none: the case gives [euler_mesh] and the plate itself; naca4: NACA 4-digit thickness form; "
                "points: a section point file")
        .text("naca", &O::naca, "section = naca4: the designation 00tt (thickness form, tt = 01 .. 40)")
        .text("section_file", &O::section_file,
              "section = points: x z per line, trailing edge -> one surface -> leading edge -> other -> "
              "trailing edge (relative to the case file, else to the repository)")
        .integer("stations", &O::stations, "section stations per surface (cosine spaced)", Range::closed(16, 400))
        .real("root_chord", &O::root_chord, "root chord c_r [m]", Range::positive())
        .real("tip_chord", &O::tip_chord, "tip chord c_t [m]", Range::positive())
        .real("span", &O::span, "semi-span b [m] (root on the symmetry plane y = 0)", Range::positive())
        .real("sweep_deg", &O::sweep_deg, "sweep of the line at sweep_chord_fraction [deg]", Range::open(-60.0, 60.0))
        .real("sweep_chord_fraction", &O::sweep_chord_fraction,
              "chord fraction of the swept line (0: leading edge, 0.25: quarter chord)", Range::closed(0.0, 1.0))
        .real("h_over_cr", &O::h_over_cr, "plate thickness / root chord (0: plate_fe.thickness or h_over_t)",
              Range::closed(0.0, 0.2))
        .real("h_over_t", &O::h_over_t,
              "plate thickness / section thickness at the root (0: plate_fe.thickness or h_over_cr)",
              Range::closed(0.0, 1.0))
        .real("fairing_density", &O::fairing_density,
              "fairing density [kg/m^3]: its mass is spread over the plate (stiffness neglected)",
              Range::closed(0.0, 2000.0))
        .real("far_field", &O::far_field, "far-field radius / root chord", Range::closed(3.0, 200.0));
  }
};

// What the builder made (for the log, the README and tests).
struct WingBuild {
  bool built = false;
  std::filesystem::path geo;        // the generated .geo (in the mesh cache)
  double sweep_le_deg = 0, x_le_tip = 0;
  double t_over_c = 0, section_area = 0;   // of the normalised section
  double planform_area = 0, wing_volume = 0;
  double plate_thickness = 0, plate_mass = 0, fairing_mass = 0, rho_effective = 0;
  std::string describe() const;
};

void declare_wing_options(Schema& s);
// c itself if coupled_wing.section = none; else the case with [euler_mesh] file and the
// [plate_fe] planform, thickness, density and supports set by the builder. InputError (one
// line naming file, key and allowed values) for bad input, including a key the builder sets
// that the case gives too.
Config build_wing_case(const Config& c, WingBuild* info = nullptr);

}  // namespace dela::coupled
