// Cost of an IMEX step of the coupled M6 plate wing on the coarse 30k mesh (issue 14: four
// flutter cycles in 10 minutes on 2 threads), with and without the integrator's own work on
// the threads, in one invocation:
//   serial     SUNDIALS' serial vector and Newton iterated to convergence (integrator.vector
//              = serial, linearly_implicit = off): the session-12 path but for the reduced KLU;
//   threaded   the state vector's operations on the threads (integrators/threaded_vector.hpp);
//   + linear   and the linear plate's one Newton step per stage (linearly_implicit = auto);
//   + cap      the case's own settings: rtol 1e-3 with the step capped at 10 x the fluid's CFL
//              hint (integrator.cfl, hint taken every 10 steps; below the limit of the root
//              leading edge's mode, 10.45, dela spectrum).
// The first three at rtol 1e-5 without the cap (the session-13 rows). Each variant runs
// input/coupled_m6_plate_wing.cfg at the neutral thickness h/c_r = 0.025 from the freestream to
// t_end; it prints steps, Newton iterations, the integrator's wall time per step and the ratio
// to the first variant, and the four-cycle projection at its mean step over the flutter.
//   build/bin/bench_coupled_imex_step [t_end=0.001] [section.key=value ...]
// Mean steps over the flutter (validation/coupled_onera_m6/README.md): 3.8e-5 s at rtol 1e-5
// (t = 0.04-0.06 s, session 13), 4.67e-5 s with the case's cap (the whole four cycles, 3515
// steps, session 15).
// The start-up's steps are smaller, so the start-up window prices a step, not the run. Run it
// with the machine otherwise idle.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "core/case_runner.hpp"

using namespace dela;

int main(int argc, char** argv) {
  const double t_end = argc > 1 ? std::atof(argv[1]) : 1e-3;
  std::vector<std::string> common = {"run.t_end=" + std::to_string(t_end), "coupled_wing.h_over_cr=0.025",
                                     "euler.threads=2", "run.progress_s=0"};
  for (int i = 2; i < argc; ++i) common.emplace_back(argv[i]);
  struct Variant {
    const char* name;
    std::vector<std::string> ov;
    double mean_step;  // s, over the flutter
  };
  const std::vector<std::string> tight = {"integrator.rtol=1e-5", "integrator.cfl=0"};
  auto with = [](std::vector<std::string> a, const std::vector<std::string>& b) {
    a.insert(a.end(), b.begin(), b.end());
    return a;
  };
  const std::vector<Variant> variants = {
      {"serial", with(tight, {"integrator.vector=serial", "integrator.linearly_implicit=off"}), 3.8e-5},
      {"threaded", with(tight, {"integrator.vector=threaded", "integrator.linearly_implicit=off"}), 3.8e-5},
      {"threaded + linear", with(tight, {"integrator.vector=threaded", "integrator.linearly_implicit=auto"}), 3.8e-5},
      {"+ cap (the case)", {"integrator.vector=threaded", "integrator.linearly_implicit=auto"}, 4.67e-5},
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
                r.stats.wall_s, per_step, per_step / base, four_cycles / v.mean_step * per_step / 60.0);
  }
  std::printf("ratio: wall time per step relative to the first row (same invocation); 4 cycles: %.4f s of "
              "flutter at each variant's mean step over the flutter (3.8e-5 s at rtol 1e-5, 4.67e-5 s "
              "with the cap)\n",
              four_cycles);
  return 0;
}
