// The Euler model of a case on the ranks of an MPI launch (issue 15): the same options as a
// serial run (euler_config.hpp), the model distributed by distributed_model.hpp.
#pragma once

#include <memory>

#include "core/config.hpp"
#include "core/model.hpp"
#include "parallel/communicator.hpp"

namespace dela::euler {

// Collective. Throws InputError on every rank alike (one line) for bad input, including more
// ranks than mesh nodes.
std::unique_ptr<Model> make_distributed_euler_model(const Config& c, const parallel::Communicator& world);

}  // namespace dela::euler
