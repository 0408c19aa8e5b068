// What `mpirun -np N dela run CASE.cfg` changes in a run (issue 15; MPI builds only, a serial
// process sees none of it): rank 0 alone writes the output folder, every check that can fail
// on one rank is agreed by all, and what a distributed run cannot do yet is refused up front
// with one line: a model without a distributed form, an analysis other than transient /
// euler.transient / euler.steady. Checkpoints are per rank (core/transient.hpp
// checkpoint_piece): every rank writes and restarts from its own piece, on the rank count that
// wrote them only.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "core/config.hpp"
#include "core/model.hpp"
#include "core/registry.hpp"

namespace dela {

// True in a serial process and on rank 0 of an MPI launch.
bool output_rank();
// One line per thing a distributed run refuses, the same on every rank (collective: the ranks'
// restart pieces must hold one time); empty in a serial process.
std::vector<std::string> distributed_run_problems(const Config& cfg, const AnalysisInfo& analysis,
                                                  const RunOptions& options, const Model* model);
// Runs f; in an MPI launch every rank then throws if f threw on any (parallel/collective.hpp).
void on_all_ranks(const std::function<void()>& f);
// In an MPI launch: the restart file as given (OUT/checkpoint.bin) mapped to this rank's piece;
// an InputError, the same on every rank, if the folder holds the pieces of another rank count
// or a serial checkpoint only. A serial process: `file` itself.
std::filesystem::path rank_restart_file(const std::filesystem::path& file);
// Collective: true if `b` is true on every rank (a serial process: b).
bool on_every_rank(bool b);

}  // namespace dela
