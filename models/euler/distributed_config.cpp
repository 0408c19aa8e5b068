#include "euler/distributed_config.hpp"

#include <stdexcept>

#include "core/errors.hpp"
#include "euler/distributed_model.hpp"
#include "euler/euler_config.hpp"
#include "parallel/collective.hpp"

namespace dela::euler {

std::unique_ptr<Model> make_distributed_euler_model(const Config& c, const parallel::Communicator& world) {
  EulerSetup s;
  parallel::all_or_none(world, [&] { s = make_euler_setup(c); });
  const long dofs = s.mesh.num_dofs;
  if (world.size() > dofs)
    throw InputError("command line", "mpirun -np",
                     std::to_string(world.size()) + " ranks for a mesh of " + std::to_string(dofs) +
                         " nodes; use at most as many ranks as nodes");
  try {
    return std::make_unique<DistributedEulerModel>(std::move(s), world);
  } catch (const std::invalid_argument& e) {
    c.fail("euler_boundary", e.what());
  }
}

}  // namespace dela::euler
