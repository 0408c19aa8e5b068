#include "coupled/distributed_config.hpp"

#include <stdexcept>
#include <string>

#include "core/errors.hpp"
#include "coupled/coupled_config.hpp"
#include "coupled/distributed_model.hpp"
#include "parallel/collective.hpp"

namespace dela::coupled {

std::unique_ptr<Model> make_distributed_coupled_model(const Config& c, const parallel::Communicator& world) {
  const std::string ranks = "mpirun with " + std::to_string(world.size()) + " ranks: ";
  const auto o = read_options<CoupledOptions>(c);
  // The fully implicit methods need a Jacobian of the whole rhs, which the coupled model has
  // nowhere (serially SUNDIALS' dense difference quotients over the whole state: no distributed
  // form); matrix-free Newton-Krylov (gmres, difference-quotient J v on the parallel vector)
  // needs none. IMEX's Jacobian is the structure block on rank 0: klu, dense (each rank's block)
  // or gmres; only difference quotients are not distributed.
  const std::string& method = c.text("integrator.method");
  const std::string& solver = c.text("integrator.linear_solver");
  if ((method == "dirk" || method == "cvode-bdf") && solver != "gmres")
    c.fail("integrator.linear_solver",
           ranks + "method " + method + " with linear_solver = " + solver + " is not distributed for the coupled model: "
                   "it needs the Jacobian of the whole right-hand side (allowed on ranks: gmres)");
  if (method == "imex" && solver == "dense" && c.text("integrator.jacobian") != "model")
    c.fail("integrator.jacobian", ranks + "imex with difference-quotient Jacobians is not distributed (allowed on ranks: model)");
  // The setup as a serial run builds it, without its steady start: the ranks relax to the
  // steady state together (distributed_steady.cpp). The serial model is built on every rank
  // (coupled_config.hpp does not yet expose its setup on its own); rank 0 keeps it to write
  // the field files of the gathered state (flow.vtu, plate.vtu, run.fields_dt's series).
  RawConfig raw = c.raw();
  raw.set("coupled.start", "freestream", "mpirun (the steady start is marched on the ranks)");
  const Config setup_config(std::move(raw), c.schema());
  CoupledSetup cs;
  std::unique_ptr<const CoupledModel> writer;
  parallel::all_or_none(world, [&] {
    auto serial = make_coupled_model(setup_config);
    cs = serial->setup();
    if (world.rank() == 0) writer = std::move(serial);
  });
  const long nodes = cs.fluid.mesh.num_dofs;
  if (world.size() > nodes)
    throw InputError("command line", "mpirun -np",
                     std::to_string(world.size()) + " ranks for a mesh of " + std::to_string(nodes) +
                         " nodes; use at most as many ranks as nodes");
  std::unique_ptr<DistributedCoupledModel> m;
  try {
    m = std::make_unique<DistributedCoupledModel>(std::move(cs), world, std::move(writer));
  } catch (const std::invalid_argument& e) {
    c.fail("euler_mesh.file", e.what());
  }
  if (o.start == "steady") m->relax_to_steady(steady_options(o));
  return m;
}

}  // namespace dela::coupled
