// Case options of the coupled aeroelastic model ([coupled]) and the model built from a case:
// the fluid from the Euler model's own sections ([euler], [euler_mesh], [euler_boundary]:
// nondimensional, freestream rho = 1, c = 1, mesh in its own units), made dimensional here by
// rho_inf, a_inf and the mesh unit `length`; the structure from [plate_fe] (the plate model's
// own builder: structure kind, mesh, material, supports, initial mode velocity, damping); with
// [coupled_wing] section != none the wing case builder (wing_case.hpp) makes both meshes first.
#pragma once

#include <memory>
#include <string>

#include "core/config.hpp"
#include "core/options.hpp"
#include "coupled/coupled_model.hpp"

namespace dela::coupled {

struct CoupledOptions {
  double rho_inf = 1.225;         // [kg/m^3]
  double a_inf = 340.0;           // [m/s]
  double length = 1.0;            // [m] per fluid mesh unit
  std::string upper_groups = "wall", lower_groups;
  double upper_pressure = 1.0, lower_pressure = 1.0;  // sides without fluid, / p_inf
  double map_tolerance = 1e-6;    // [m]
  int spring_sweeps = 3;
  bool strong_symmetry = false;
  std::string start = "freestream";  // freestream | steady
  std::string point;              // plate node set of a second u_z history column
  double steady_zeta = 1.0, steady_cfl = 0.5, steady_tolerance = 1e-6;
  int steady_max_steps = 200000;
  bool steady_local_steps = false;
  std::string steady_structure = "relax";  // relax | rigid | static
  double steady_static_steps = 200.0;

  template <class B>
  static void bind(B& b) {
    using O = CoupledOptions;
    b.section("coupled", "Euler fluid + plate FE + spring mesh as one ODE (Seber & Bendiksen 2008)")
        .real("rho_inf", &O::rho_inf, "freestream density [kg/m^3] (the fluid's rho = 1)", Range::positive())
        .real("a_inf", &O::a_inf, "freestream sound speed [m/s] (the fluid's c = 1)", Range::positive())
        .real("length", &O::length, "length of one fluid mesh unit [m]", Range::positive())
        .text("upper_groups", &O::upper_groups,
              "fluid wall groups on the side the plate normal points to (comma-separated)")
        .text("lower_groups", &O::lower_groups, "fluid wall groups on the other side (comma-separated)")
        .real("upper_pressure", &O::upper_pressure, "pressure of the upper side if it has no fluid [p_inf]",
              Range::non_negative())
        .real("lower_pressure", &O::lower_pressure, "pressure of the lower side if it has no fluid [p_inf]",
              Range::non_negative())
        .real("map_tolerance", &O::map_tolerance,
              "largest in-plane distance of a wall node from the plate planform [m]", Range::positive())
        .integer("spring_sweeps", &O::spring_sweeps, "Jacobi sweeps of the spring mesh per evaluation",
                 Range::closed(0, 50))
        .flag("strong_symmetry", &O::strong_symmetry,
              "remove the rate of the momentum normal to the symmetry planes at their dofs (euler/symmetry.hpp); "
              "off: the weak symmetry flux alone")
        .text("point", &O::point,
              "plate node set whose first node's u_z is a second history column, point_uz (e.g. tip_trailing; "
              "empty: none)")
        .choice("start", &O::start, {"freestream", "steady"},
                "state before the initial structural velocity: the freestream with the plate flat, or the "
                "steady aeroelastic state (fluid steady, structure in static equilibrium under its loads)")
        .real("steady_zeta", &O::steady_zeta,
              "start = steady: damping ratio of the first structural mode while relaxing", Range::positive())
        .real("steady_cfl", &O::steady_cfl,
              "start = steady: step / min(fluid CFL-1 step, 1/omega_max) (the fluid's step alone for "
              "steady_structure = rigid or static)",
              Range::closed(1e-3, 1.0))
        .real("steady_tolerance", &O::steady_tolerance,
              "start = steady: relative fluid and structure residuals to reach", Range::closed(1e-14, 1e-1))
        .integer("steady_max_steps", &O::steady_max_steps, "start = steady: most pseudo-time steps",
                 Range::closed(1, 100000000))
        .flag("steady_local_steps", &O::steady_local_steps,
              "start = steady: each fluid node's rate scaled by its CFL-1 step over the smallest (local "
              "pseudo-time steps, as the Euler steady solver; the fixed points are the same)")
        .choice("steady_structure", &O::steady_structure, {"relax", "rigid", "static"},
                "start = steady: the structure relaxed to its static equilibrium with the fluid by its own "
                "dynamics and steady_zeta (relax); held flat while the fluid relaxes (rigid: a wing that carries "
                "no steady load, e.g. symmetric at alpha = 0; its static residual and the probe's static "
                "deflection under the loads are reported, not required); or without inertia, overdamped through "
                "K0^-1 (F - f(q)) (static: no pseudo-time flutter, the fluid's step)")
        .real("steady_static_steps", &O::steady_static_steps,
              "start = steady, steady_structure = static: the structure's relaxation time in pseudo-steps",
              Range::closed(4.0, 1e6));
  }
};

// The steady start's options of a case (coupled.steady_*), for the serial and the distributed
// model.
inline CoupledModel::SteadyOptions steady_options(const CoupledOptions& o) {
  CoupledModel::SteadyOptions s;
  s.zeta = o.steady_zeta, s.cfl = o.steady_cfl, s.tolerance = o.steady_tolerance, s.max_steps = o.steady_max_steps;
  s.local_steps = o.steady_local_steps;
  s.structure = o.steady_structure == "rigid"    ? SteadyStructure::rigid
                : o.steady_structure == "static" ? SteadyStructure::quasi_static
                                                 : SteadyStructure::relax;
  s.static_steps = o.steady_static_steps;
  return s;
}

void declare_coupled_options(Schema& s);
// One line on a 3-D fluid mesh for the run's log: nodes, tetrahedra and the cell quality (the
// worst mean ratio, where it is, how many cells fall below 0.1).
std::string fluid_mesh_description(const fem::SimplexMesh& m);
// Throws InputError naming the key for bad input (a surface map that fails names
// coupled.upper_groups / lower_groups / map_tolerance).
std::unique_ptr<CoupledModel> make_coupled_model(const Config& c);

}  // namespace dela::coupled
