#include "parallel/collective.hpp"

#include <stdexcept>
#include <string>

#include "core/errors.hpp"

namespace dela::parallel {

namespace {

enum Kind : int { none = 0, recoverable, input, solver, invalid, other };

Kind classify(std::exception_ptr e, std::string& what, double& t) {
  try {
    std::rethrow_exception(e);
  } catch (const RecoverableStateError& x) {
    what = x.what();
    return recoverable;
  } catch (const InputError& x) {
    what = x.what();
    return input;
  } catch (const SolverError& x) {
    what = x.what(), t = x.t_reached();
    return solver;
  } catch (const std::invalid_argument& x) {
    what = x.what();
    return invalid;
  } catch (const std::exception& x) {
    what = x.what();
    return other;
  } catch (...) {
    what = "unknown exception";
    return other;
  }
}

}  // namespace

void agree(const Communicator& comm, std::exception_ptr failure) {
  int first = failure ? comm.rank() : comm.size();
  int lowest = comm.size();
  MPI_Allreduce(&first, &lowest, 1, MPI_INT, MPI_MIN, comm.comm());
  if (lowest == comm.size()) return;
  // The lowest failing rank tells the others what it threw: kind, time, message.
  std::string what;
  double t = 0.0;
  int kind = failure ? classify(failure, what, t) : none;
  int length = static_cast<int>(what.size());
  MPI_Bcast(&kind, 1, MPI_INT, lowest, comm.comm());
  MPI_Bcast(&t, 1, MPI_DOUBLE, lowest, comm.comm());
  MPI_Bcast(&length, 1, MPI_INT, lowest, comm.comm());
  what.resize(static_cast<std::size_t>(length));
  MPI_Bcast(what.data(), length, MPI_CHAR, lowest, comm.comm());
  if (lowest == comm.rank()) std::rethrow_exception(failure);
  switch (kind) {
    case recoverable: throw RecoverableStateError(what);
    case input: throw InputError(std::vector<std::string>{what});
    case solver: throw SolverError(what, t);
    case invalid: throw std::invalid_argument(what);
    default: throw std::runtime_error(what);
  }
}

}  // namespace dela::parallel
