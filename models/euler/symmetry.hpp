// Strong symmetry planes (euler.steady's [euler_steady] strong_symmetry, the coupled model's
// [coupled] strong_symmetry). The weak symmetry condition (G^bc = (0, p I, p U) on the symmetry
// faces, README "Boundary conditions") leaves the momentum normal to the plane free at its
// dofs; where the plane meets a wall (a wing's root) those dofs carry both faces' fluxes, and on
// some meshes a normal velocity grows there until the state fails (validation/euler_onera_m6,
// validation/coupled_onera_m6, session 17). The strong form removes the rate of that momentum:
//   f_m,i <- f_m,i - (f_m,i . n_i) n_i   at every dof i with symmetry faces (unit normal n_i),
// so a state with zero normal momentum there keeps it. The planes must not move (the normals
// are taken once, on the reference mesh).
#pragma once

#include <span>
#include <vector>

#include "core/state_layout.hpp"
#include "euler/euler_model.hpp"

namespace dela::euler {

// Unit normal per dof of the faces whose condition is `symmetry` (dim values per dof, zero at
// the other dofs): the sum of their outward face normals (fem::face_normals), which on a plane
// all point one way. The projection n n^T does not depend on the sign.
std::vector<double> symmetry_normals(const EulerModel& m);

// f (the fluid block `b`'s values or rates) without its momentum along nhat at each dof.
void remove_normal_momentum(const BlockHandle& b, const std::vector<double>& nhat, std::span<double> f);

}  // namespace dela::euler
