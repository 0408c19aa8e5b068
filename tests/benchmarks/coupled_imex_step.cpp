// Cost of an IMEX step of the coupled M6 plate wing on the coarse 30k mesh (issue 14: four
// flutter cycles in 10 minutes on 2 threads), with and without the integrator's own work on
// the threads, in one invocation:
//   serial     SUNDIALS' serial vector and Newton iterated to convergence (integrator.vector
//              = serial, linearly_implicit = off): the session-12 path but for the reduced KLU;
//   threaded   the state vector's operations on the threads (integrators/threaded_vector.hpp);
//   + linear   and the linear plate's one Newton step per stage (linearly_implicit = auto).
// Each variant runs input/coupled_m6_plate_wing.cfg at the neutral thickness h/c_r = 0.025 from
// the freestream to t_end; it prints steps, Newton iterations, the integrator's wall time per
// step and the ratio to the first variant, and the four-cycle projection at a given mean step.
//   build/bin/bench_coupled_imex_step [t_end=0.001] [mean_step=3.8e-5] [section.key=value ...]
// mean_step: the mean IMEX step over the flutter (3.8e-5 s at the case's rtol 1e-5 between
// t = 0.04 and 0.06 s, validation/coupled_onera_m6/README.md); the start-up's steps are smaller,
// so the start-up window prices a step, not the run. Run it with the machine otherwise idle.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "core/case_runner.hpp"

using namespace dela;

int main(int argc, char** argv) {
  const double t_end = argc > 1 ? std::atof(argv[1]) : 1e-3;
  const double mean_step = argc > 2 ? std::atof(argv[2]) : 3.8e-5;
  std::vector<std::string> common = {"run.t_end=" + std::to_string(t_end), "coupled_wing.h_over_cr=0.025",
                                     "euler.threads=2", "run.progress_s=0"};
  for (int i = 3; i < argc; ++i) common.emplace_back(argv[i]);
  struct Variant {
    const char* name;
    std::vector<std::string> ov;
  };
  const std::vector<Variant> variants = {
      {"serial", {"integrator.vector=serial", "integrator.linearly_implicit=off"}},
      {"threaded", {"integrator.vector=threaded", "integrator.linearly_implicit=off"}},
      {"threaded + linear", {"integrator.vector=threaded", "integrator.linearly_implicit=auto"}},
  };
  const double four_cycles = 4 * 2 * M_PI / 153.0;  // s, at the flutter frequency of the fit
  RunOptions quiet;
  quiet.progress = false;
  std::printf("%-18s %7s %8s %10s %12s %8s %16s\n", "variant", "steps", "newton", "wall_s", "s/step", "ratio",
              "4 cycles [min]");
  double base = 0;
  for (const auto& v : variants) {
    std::vector<std::string> ov = common;
    ov.insert(ov.end(), v.ov.begin(), v.ov.end());
    const CaseResult r = run_case(std::string(DELA_SOURCE_DIR) + "/input/coupled_m6_plate_wing.cfg", ov, quiet);
    if (r.failed) {
      std::printf("%s: failed: %s\n", v.name, r.failure.c_str());
      return 2;
    }
    const double per_step = r.stats.wall_s / double(r.stats.steps);
    if (base == 0) base = per_step;
    std::printf("%-18s %7ld %8ld %10.2f %12.4f %8.3f %16.1f\n", v.name, r.stats.steps, r.stats.newton_iters,
                r.stats.wall_s, per_step, per_step / base, four_cycles / mean_step * per_step / 60.0);
  }
  std::printf("ratio: wall time per step relative to the first row (same invocation); 4 cycles: %.4f s of "
              "flutter at the mean step %.2e s\n",
              four_cycles, mean_step);
  return 0;
}
