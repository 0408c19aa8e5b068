// The flow file of a distributed Euler run (issue 15): `[euler] vtu` chooses
//   gathered  one flow.vtu of the whole mesh, written by rank 0 from the gathered state (the
//             serial writer's file; the default);
//   pieces    flow.pvtu (rank 0) and one piece flow_<r>.vtu per rank r, written by that rank:
//             the cells it owns (a cell belongs to the owner of its lowest global dof, so every
//             cell is in exactly one piece) with their nodes, the serial point fields. Nodes on
//             a piece boundary appear in each piece that has a cell at them, with equal values.
// The pieces go straight into the run's staging folder (core/output.hpp), which rank 0 commits
// with the other files: the ranks must share a file system (one machine, or a cluster's
// shared disk). A serial run always writes flow.vtu (one piece is the whole mesh).
#pragma once

#include <span>
#include <string>

#include "core/options.hpp"
#include "core/output.hpp"

namespace dela::euler {

struct VtuOptions {
  std::string vtu = "gathered";

  template <class B>
  static void bind(B& b) {
    b.section("euler", "")
        .choice("vtu", &VtuOptions::vtu, {"gathered", "pieces"},
                "MPI runs: one flow.vtu gathered on rank 0, or flow.pvtu with a piece "
                "per rank (distributed_output.hpp); serial runs write flow.vtu");
  }
};

}  // namespace dela::euler

#ifdef DELA_MPI
#include "euler/distributed_model.hpp"

namespace dela::euler {

// Collective. `out`: rank 0's output folder (the other ranks' is disabled). Writes
// `stem`.pvtu and `stem`_<r>.vtu (r = 0 .. ranks-1) when rank 0's output is enabled.
void write_flow_pieces(const DistributedEulerModel& m, double t, std::span<const double> y,
                       const OutputDir& out, const std::string& stem);

}  // namespace dela::euler
#endif
