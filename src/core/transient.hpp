// The time-integration driver shared by every transient analysis: output at a fixed interval
// into a history table, checkpoints of the whole state written atomically, restart, progress
// line, clean stop on solver failure.
//
// Restart equals an uninterrupted run: the run is split into segments at checkpoint times and
// the integrator is re-initialised at every segment start (from the state and the last step
// size), whether or not the run was interrupted there. With a fixed step dt the checkpoint
// times are moved onto the step grid t0 + k dt (the first grid time at or after each multiple
// of checkpoint_dt), so checkpoints never change the step sequence; checkpoint_dt < dt is
// refused. An adaptive run restarted at a checkpoint only restarts its step-size controller.
//
// Progress: a line on stderr every progress_s wall seconds, taken from inside the right-hand
// side, so long steps and runs without output rows show it too. The same hook stops the run at
// the next evaluation after SIGINT/SIGTERM (core/interrupt.hpp).
//
// A checkpoint carries the resolved physics configuration (every option but [run],
// [integrator], [output] and the title): restarting another case is refused naming the
// options that differ.
#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/integrator.hpp"
#include "core/model.hpp"
#include "core/output.hpp"

namespace dela {

class Config;
class Schema;

struct TransientOptions {
  double t0 = 0.0;
  double t_end = 1.0;
  double output_dt = 0.0;      // 0: only the final time
  double checkpoint_dt = 0.0;  // 0: no checkpoints
  double fields_dt = 0.0;      // field frames (core/field_series.hpp); 0: the final state only
  std::filesystem::path checkpoint_file;  // where checkpoints go
  double progress_s = 2.0;     // seconds between progress lines; <= 0: silent
  std::string progress_prefix; // before each progress line (which sub-run of a sweep)
  bool check_finite = true;    // stop with SolverError on NaN/Inf
  double fixed_dt = 0.0;       // [integrator] dt if the case has one (> 0: fixed step)
  std::string physics;         // physics_fingerprint() of the case, stored in checkpoints

  // Bounds of the work a case may ask for (history rows, checkpoint writes).
  static constexpr double kMaxRows = 1e7;
  static constexpr double kMaxCheckpoints = 1e5;
  static constexpr double kMaxFieldFrames = 1e4;  // each a file of the whole mesh

  // Declares [run] options; reads them back.
  static void declare(Schema& schema);
  static TransientOptions from(const Config& cfg);
};

struct Checkpoint {
  double t = 0.0;
  double h_last = 0.0;
  std::vector<double> y;
  Table history;
  IntegratorStats stats;
  std::string physics;  // physics_fingerprint() of the case that wrote it
  std::string layout;   // StateLayout::describe() of the model that wrote it

  void save(const std::filesystem::path& path) const;  // atomic
  // load() and then the state's blocks by name against `layout`: InputError naming the first
  // block that differs (another model, mesh or mode set).
  static Checkpoint load(const std::filesystem::path& path, const StateLayout& layout);
  // The same against checkpoint_layout(model): a distributed model's partition too.
  static Checkpoint load(const std::filesystem::path& path, const Model& model);
  // Reads and checks the structure (sizes against the bytes present: a crafted header cannot
  // make it allocate or loop); InputError naming the file otherwise.
  static Checkpoint load(const std::filesystem::path& path, std::size_t expected_size);
  static Checkpoint parse(const std::string& bytes, const std::string& name,
                          std::size_t expected_size);
};

// What a checkpoint of `model` records as its layout: StateLayout::describe(), and for a
// distributed model (issue 15) the line of its partition.
std::string checkpoint_layout(const Model& model);
// The file a process writes or reads for the checkpoint `file` (OUT/checkpoint.bin): `file`
// itself, or on rank k of a distributed model's N ranks its own piece beside it,
// OUT/checkpoint.rank<k>of<N>.bin (restarts on the same rank count only).
std::filesystem::path checkpoint_piece(const std::filesystem::path& file, int rank, int ranks);
std::filesystem::path checkpoint_piece(const std::filesystem::path& file, const Model& model);

// "section.key = value" lines of every physics option of a resolved case (sorted).
std::string physics_fingerprint(const Config& cfg);
// InputError unless `c` was written by a case with the same physics and lies in [t0, t_end).
void check_restart(const Checkpoint& c, const Config& cfg, const TransientOptions& opt,
                   const std::string& file);

struct TransientResult {
  double t_reached = 0.0;
  std::vector<double> y;
  Table history;  // columns: "t [s]" (or the model's time unit), then model diagnostics
  IntegratorStats stats;
  bool failed = false;
  std::string failure;  // message if failed
  int interrupt_signal = 0;  // > 0: stopped by this signal at t_reached
};

// Called at every output time with (t, y); may collect analysis-specific data.
using OutputObserver = std::function<void(double t, std::span<const double> y)>;

// A duration for progress lines: "01:02:03", "--:--:--" if unknown.
std::string format_hms(double seconds);

TransientResult integrate(Model& model, Integrator& integrator, const TransientOptions& opt,
                          const std::optional<Checkpoint>& restart = std::nullopt,
                          const OutputObserver& observer = {});

}  // namespace dela
