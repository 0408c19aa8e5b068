// SUNDIALS' serial vector with its hot operations on the OpenMP threads.
//
// On a large state (the coupled M6 wing: 2.3e5 values) ARKODE's own vector operations (stage
// combinations, Newton updates, error weights and norms) ran on one thread while the other
// waited: a third of an IMEX step's wall time (validation/coupled_onera_m6/README.md). This
// vector is N_VNew_Serial's, with the element-wise operations, the fused combinations and the
// reductions replaced by loops shared among the threads:
//   element-wise (z_i = a x_i + b y_i, ...): the same values as the serial vector, bit for bit;
//   fused (z = sum_k c_k X_k, Z_j = a_j x + Y_j, ...): one pass instead of the chain of linear
//     sums that the serial vector (fused operations off) runs, each entry summed in k order as
//     that chain does, so with its bits;
//   reductions (sum_i (x_i w_i)^2, x.y, sum |x_i|): partial sums over fixed blocks of
//     kBlock entries, each summed in index order, then the partials in block order. The result
//     depends on kBlock, never on the thread count (it differs from the serial vector's single
//     sum by round-off, within the recursive-summation bound test_threaded_vector checks).
// The operations not replaced in make_threaded stay serial. Clones (N_VClone) keep the
// operations, so every work vector the integrator makes is threaded too. A state shorter than
// kParallelMin entries gets the plain serial vector (threads would cost more than they save),
// so the small models' results do not change at all; the choice depends on the length only.
#pragma once

#include <nvector/nvector_serial.h>

namespace dela::sundials {

inline constexpr sunindextype kBlock = 4096;
inline constexpr sunindextype kParallelMin = 16384;

// A serial vector of length n, with the threaded operations if n >= kParallelMin.
N_Vector new_state_vector_serial(sunindextype n, SUNContext ctx);
// Replaces the operations of serial vector v with the threaded ones (in place), whatever its
// length.
void make_threaded(N_Vector v);

}  // namespace dela::sundials
