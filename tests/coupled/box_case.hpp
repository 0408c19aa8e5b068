// The small coupled case of the coupled tests: a 1 m x 1 m simply supported aluminium plate
// (h = 0.05 m, lumped mass) as the floor (zmin) of a fluid box [0,1]^2 x [0,0.5] with far-field
// conditions elsewhere, M = 0.5, rho = 1.2 kg/m^3, a = 3400 m/s; initial velocity in mode 1.
// `integrator`: the [integrator] lines; `extra`: more sections or keys at the end.
#pragma once

#include <string>

namespace dela {

inline std::string box_case(const std::string& integrator, const std::string& extra = "") {
  return "[case]\nmodel = coupled\nanalysis = transient\n[run]\nt_end = 1e-3\noutput_dt = 1e-3\n"
         "[integrator]\n" + integrator + "\n"
         "[coupled]\nrho_inf = 1.2\na_inf = 3400\nupper_groups = zmin\n"
         "[euler]\nmach = 0.5\nthreads = 1\nkappa2 = 0\n"
         "[euler_mesh]\nbox_n = 4, 4, 2\nbox_lo = 0, 0, 0\nbox_hi = 1, 1, 0.5\n"
         "[euler_boundary]\nzmin = wall\nxmin = farfield\nxmax = farfield\nymin = farfield\nymax = farfield\n"
         "zmax = farfield\n"
         "[plate_fe]\nstructure = linear\nn_chord = 4\nn_span = 4\nE = 7e10\nnu = 0.3\nrho = 2700\n"
         "thickness = 0.05\nmass = lumped\nsupports = root, tip: uz, ry, uy; leading, trailing: uz, rx, ux\n"
         "probe = centre\ninitial = mode_velocity\ninitial_mode = 1\ninitial_velocity = 1.0\n" + extra;
}

}  // namespace dela
