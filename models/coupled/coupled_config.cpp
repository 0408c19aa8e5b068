// The coupled model from a case (coupled_config.hpp).
#include "coupled/coupled_config.hpp"

#include <iostream>
#include <sstream>
#include <stdexcept>

#include "coupled/wing_case.hpp"
#include "euler/euler_config.hpp"
#include "plate_fe/analyses.hpp"
#include "plate_fe/plate_config.hpp"

namespace dela::coupled {

void declare_coupled_options(Schema& s) {
  euler::declare_euler_options(s);
  plate::declare_plate_options(s);
  declare_options<CoupledOptions>(s);
  declare_wing_options(s);
}

std::string fluid_mesh_description(const fem::SimplexMesh& m) {
  const fem::CellQuality q = fem::cell_quality(m);
  double c[3] = {0, 0, 0};
  const int* n = m.cell(q.worst_cell);
  for (int a = 0; a < 4; ++a)
    for (int k = 0; k < 3; ++k) c[k] += 0.25 * m.x[3 * std::size_t(n[a]) + std::size_t(k)];
  std::ostringstream o;
  o << "fluid mesh: " << m.num_nodes() << " nodes, " << m.num_cells() << " tetrahedra; cell quality (mean ratio, "
    << "regular 1): worst " << format_real(q.worst, 3) << " at (" << format_real(c[0], 4) << ", "
    << format_real(c[1], 4) << ", " << format_real(c[2], 4) << ") m, " << q.below << " below " << q.threshold;
  return o.str();
}

std::unique_ptr<CoupledModel> make_coupled_model(const Config& case_config) {
  WingBuild wing;
  const Config c = build_wing_case(case_config, &wing);
  if (wing.built) std::clog << wing.describe() << "\n";
  const auto o = read_options<CoupledOptions>(c);
  CoupledSetup cs;
  {
    const auto fluid = euler::make_euler_model(c);
    cs.fluid = fluid->setup();
  }
  if (cs.fluid.mesh.dim != 3) c.fail("euler_mesh.file", "the coupled model needs a 3-D (tetrahedral) fluid mesh");
  if (cs.fluid.motion.kind != "none")
    c.fail("euler.motion", "is '" + cs.fluid.motion.kind + "' but the coupled model moves the mesh itself (allowed: none)");
  if (cs.fluid.initial) c.fail("euler.initial", "the coupled model starts from the freestream (allowed: freestream)");
  // Dimensional fluid: lengths x length, rho x rho_inf, velocities x a_inf.
  const double L = o.length, rho = o.rho_inf, a = o.a_inf;
  for (double& x : cs.fluid.mesh.x) x *= L;
  auto& w = cs.fluid.w_inf;
  w[0] *= rho;
  for (std::size_t k = 1; k + 1 < w.size(); ++k) w[k] *= rho * a;
  w.back() *= rho * a * a;
  cs.fluid.ref_area *= L * L, cs.fluid.ref_length *= L;
  for (double& x : cs.fluid.moment_center) x *= L;
  cs.fluid.q_ref *= rho * a * a;
  cs.fluid.exact = nullptr;
  if (wing.built) std::clog << fluid_mesh_description(cs.fluid.mesh) << "\n";

  const auto dyn = plate::make_plate_dynamics(c, {});
  cs.structure = dyn->structure_ptr();
  cs.dynamics = dyn->options();
  if (!o.point.empty()) {
    const auto& sets = cs.structure->mesh().node_sets;
    const auto it = sets.find(o.point);
    if (it == sets.end() || it->second.empty())
      c.fail("coupled.point", "'" + o.point + "' is not a node set of the plate mesh (e.g. tip_trailing)");
    cs.dynamics.point_node = it->second.front();
  }
  cs.map.upper_groups = split_list(o.upper_groups);
  cs.map.lower_groups = split_list(o.lower_groups);
  cs.map.tolerance = o.map_tolerance;
  if (cs.map.upper_groups.empty() && cs.map.lower_groups.empty())
    c.fail("coupled.upper_groups", "no wall group on either side of the plate");
  const double p_inf = rho * a * a / cs.fluid.gamma;
  cs.side_pressure = {o.upper_pressure * p_inf, o.lower_pressure * p_inf};
  cs.spring.sweeps = o.spring_sweeps;
  cs.strong_symmetry = o.strong_symmetry;
  std::unique_ptr<CoupledModel> m;
  try {
    m = std::make_unique<CoupledModel>(std::move(cs));
  } catch (const std::invalid_argument& e) {
    c.fail("coupled.upper_groups", e.what());
  }
  if (wing.built) std::clog << m->surface_map().describe() << "\n";
  if (o.start == "steady") m->relax_to_steady(steady_options(o));
  return m;
}

}  // namespace dela::coupled
