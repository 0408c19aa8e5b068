// Two doubles in the lanes of one SSE2 register (GCC vector extension), for the kernels that
// handle two cells, nodes or edges at a time (p1_geometry.cpp, spring_mesh.cpp). Each lane's
// arithmetic is the scalar IEEE double arithmetic, operation for operation (the build contracts
// nothing into FMAs; the square root and the division are correctly rounded either way), so an
// entity's numbers do not depend on whether it went through the scalar code or a lane.
#pragma once

#include <cmath>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace dela::fem {

using Lanes2 = double __attribute__((vector_size(16)));

// Both lanes' square roots (one sqrtpd with SSE2).
inline Lanes2 sqrt2(Lanes2 a) {
#if defined(__SSE2__)
  return _mm_sqrt_pd(a);
#else
  return Lanes2{std::sqrt(a[0]), std::sqrt(a[1])};
#endif
}

}  // namespace dela::fem
