// Failing together (issue 15): a step that throws on one rank must throw on all of them, or the
// others wait forever in the next collective call. `all_or_none(comm, f)` runs f on every rank
// and then agrees: if f threw anywhere, every rank throws the exception of the lowest failing
// rank (that rank rethrows its own; the others a copy of the same kind and message), so a
// non-physical state on one rank is a RecoverableStateError on all (the integrator reduces the
// step everywhere, its norms being global), and bad input is one InputError everywhere.
// Kinds kept: RecoverableStateError, InputError, SolverError (with its time), invalid_argument;
// anything else becomes std::runtime_error with the same message.
#pragma once

#include <exception>

#include "parallel/communicator.hpp"

namespace dela::parallel {

// Collective. Returns normally only if no rank passed an exception.
void agree(const Communicator& comm, std::exception_ptr failure);

template <class F>
void all_or_none(const Communicator& comm, F&& f) {
  std::exception_ptr failure;
  try {
    f();
  } catch (...) {
    failure = std::current_exception();
  }
  agree(comm, failure);
}

}  // namespace dela::parallel
