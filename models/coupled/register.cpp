// Registration of the coupled aeroelastic model (it runs with the ordinary `transient` analysis).
#include <memory>

#include "core/registry.hpp"
#include "coupled/coupled_config.hpp"
#ifdef DELA_MPI
#include "coupled/distributed_config.hpp"
#include "parallel/world.hpp"
#endif

namespace dela {

void register_module_coupled(Registry& r) {
  r.add_model({"coupled",
               "direct Eulerian-Lagrangian aeroelastic system (Seber & Bendiksen 2008): Euler fluid on a "
               "spring-analogy moving mesh + plate FE structure (linear, corotational, von-karman-global) + "
               "work W_e, one ODE; exact wall condition, follower loads at 13 Gauss points",
               coupled::declare_coupled_options,
               [](const Config& c) -> std::unique_ptr<Model> {
#ifdef DELA_MPI
                 if (const auto* world = parallel::launched_world())
                   return coupled::make_distributed_coupled_model(c, *world);
#endif
                 return coupled::make_coupled_model(c);
               }});
}

}  // namespace dela
