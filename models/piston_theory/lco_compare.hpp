// Options of piston_theory.lco_compare (lco_compare.cpp) and the node its second recorded
// point is, shared with the plate_fe_piston model factory (register.cpp), which records that
// node's u_z and the largest |u_z| in the history for the comparison's sub-runs.
#pragma once

#include <string>
#include <vector>

#include "core/options.hpp"
#include "plate_fe/plate_structure.hpp"

namespace dela::piston {

// [piston_theory_lco_compare] (was [lco_compare]).
struct LcoCompareOptions {
  std::string structures = "linear, von-karman-global, corotational";
  int cycles = 4;
  double settle_tol = 5e-3, point_x = 0.75, point_y = 0.5;
  long threads = 1;
  std::vector<double> meshes, lambdas;

  template <class B>
  static void bind(B& b) {
    using L = LcoCompareOptions;
    b.section("piston_theory_lco_compare",
              "piston_theory.lco_compare: LCO of several structural models")
        .text("structures", &L::structures,
              "comma-separated plate_fe structures to run (linear, von-karman-global, "
              "corotational)")
        .integer("cycles", &L::cycles, "maxima per measurement window", Range::at_least(2))
        .real("settle_tol", &L::settle_tol,
              "settled when the estimated distance of the amplitudes (centre and point) to "
              "their settled values, from the last three windows, is below this (relative)",
              Range::open(0.0, 1.0))
        .real("point_x", &L::point_x,
              "second recorded point: chordwise fraction of the panel (nearest node)",
              Range::closed(0.0, 1.0))
        .real("point_y", &L::point_y, "second recorded point: spanwise fraction of the panel",
              Range::closed(0.0, 1.0))
        .integer("threads", &L::threads, "sub-cases run at the same time (0 = one per core)",
                 Range::at_least(0))
        .reals("meshes", &L::meshes,
               "optional mesh sequence n (n x n cells, overrides plate_fe.n_chord/n_span): every "
               "structure is run on each; with 3 or more, the amplitude and frequency are "
               "Richardson-extrapolated from the last three (empty: the case's own mesh)",
               Range::at_least(2.0))
        .reals("lambdas", &L::lambdas,
               "optional continuation in piston_theory.lambda: every (structure, mesh) runs "
               "these values in the order given, each from the previous value's final state "
               "(follows one LCO branch; list them up and down for both branches); summary "
               "keys of step s end in _s<s> (empty: the case's own lambda, one run each)",
               Range::positive());
  }
};

// Node nearest to the point at fractions (fx, fy) of the mesh's bounding box.
int nearest_node(const plate::PlateStructure& s, double fx, double fy);

}  // namespace dela::piston
