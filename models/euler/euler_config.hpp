// Case options of the Euler model ([euler], [euler_mesh], [euler_boundary]) and the model built from
// them. Nondimensional: freestream rho = 1, c = 1 (p = 1 / gamma), speed = mach.
#pragma once

#include <filesystem>
#include <memory>

#include "core/config.hpp"
#include "euler/euler_model.hpp"

namespace dela::euler {

void declare_euler_options(Schema& schema);
// Throws InputError (one line, naming the key) for bad input.
std::unique_ptr<EulerModel> make_euler_model(const Config& c);
// The setup make_euler_model builds its model from (the distributed model's input too).
EulerSetup make_euler_setup(const Config& c);
// The mesh file the case uses (the generated .msh for a .geo; empty for a box mesh).
std::filesystem::path euler_mesh_file(const Config& c);
// A path of the case: relative to the case file's folder, else to the repository root
// (input/NAME.geo), else (neither exists) the case-relative one, for the error message.
std::filesystem::path resolve_case_path(const Config& c, const std::string& file);
// The folder gmsh meshes are cached in: $DELA_MESH_CACHE, else <tmp>/dela_mesh_cache.
std::filesystem::path mesh_cache_dir();

}  // namespace dela::euler
