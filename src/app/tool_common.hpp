// What the research tools share: relative norms, override lists, the loaded case of a study,
// the order of an integrator table, and the progress lines of a study on stderr.
#pragma once

#include <chrono>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/config.hpp"
#include "core/registry.hpp"

namespace dela::tools {

std::string fmt(double v, int prec = 6);
// ||a - ref|| / ||ref|| (2-norm; the absolute norm if ref is zero).
double rel_l2(const std::vector<double>& a, const std::vector<double>& ref);
std::vector<std::string> concat(std::vector<std::string> a, const std::vector<std::string>& b);
// "METHOD:TABLE", "TABLE" (method inferred: DIRK tables -> dirk, else erk) or "cvode-bdf" /
// "cvode-adams" -> the integrator overrides selecting it.
std::vector<std::string> table_overrides(const std::string& spec);
// The same for "SPEC@key=value@..." followed by "integrator.key=value" for each option
// (e.g. "multistage:SEBER_BENDIKSEN_4STAGE@freeze_after_stage=0"); InputError on --tables.
std::vector<std::string> spec_overrides(const std::string& spec);
// Order of the table a run used, from Integrator::describe() ("... ARKODE_SDIRK_5_3_4 ..."):
// the longest registered table name it contains; nullopt if none.
std::optional<int> table_order(const std::string& integrator_description);

// The validated case of a study with the study's overrides (InputError before any run).
Config load_study_case(const std::filesystem::path& case_file, const std::vector<std::string>& overrides);

// A step at which explicit methods are about stable at t0: the model's stable-step hint or,
// failing that, 3/rho(J) with the spectral radius of the model's Jacobian at t0 (power
// iteration on J^2, so that pairs +-i omega converge; ~3 is where the stability regions of
// explicit RK methods of order 4-8 end on the imaginary and negative real axes), at (t0, y0).
// h = 0: none.
struct StepHint {
  double h = 0;
  bool from_model = false;  // the model's own hint (a CFL unit), not the Jacobian estimate
  std::string how;
};
StepHint stable_step_hint(Model& model, double t0, std::span<const double> y0);

// Progress of a study on stderr: "[dela] compare-integrators 3/9: ARKODE_... rtol=1e-06".
class StudyLog {
 public:
  StudyLog(std::string tool, std::size_t runs) : tool_(std::move(tool)), runs_(runs) {}
  void start(std::size_t i, const std::string& what) const;
  void done(std::size_t i, const std::string& what) const;
  void note(const std::string& line) const;
  double elapsed_s() const;

 private:
  std::string tool_;
  std::size_t runs_;
  std::chrono::steady_clock::time_point t0_ = std::chrono::steady_clock::now();
};

}  // namespace dela::tools
