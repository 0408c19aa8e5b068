// The row kinds of validation/<case>/reference.csv beyond "one summary key of one run" (issue 14:
// the paper's statements on the ONERA M6 plate wing compare two runs, read a history, or are the
// root of a neutral-point search). The `quantity` column says which kind:
//
//   KEY                      summary.json value KEY of the row's run (the original kind)
//   max_abs:COL:T            max |x(t_i)| over the samples t_i <= T of history column COL
//                            (the column whose name starts with COL); the history must reach T
//   rise:COL:T               max x(t_i) over t_i <= T minus x(0): the growth of e.g. E_tot
//   pencil_sigma:COL:T0      sigma of the dominant mode of COL after T0 (fit_growth_pencil,
//                            order 8: tool_neutral_point.cpp)
//   ratio:Q                  Q(run A) / Q(run B), Q one of the kinds above; the overrides column
//                            holds `A | B` (each `;`-separated as usual)
//   neutral_point            the root of `dela neutral-point` (tool_neutral_point.cpp); the
//                            overrides hold the search as neutral.* keys, the rest go to the case:
//                            neutral.parameter=SECTION.KEY; neutral.bracket=LO:HI;
//                            neutral.history=COL; and optionally neutral.settle, neutral.cycles,
//                            neutral.fit (extrema|pencil), neutral.order, neutral.rel_tol,
//                            neutral.max_iter
//
// A history kind reads the history of a run that stopped with a solver failure too, if the
// history reaches T (a flutter run may end in an inverted cell after the window it is judged on).
#pragma once

#include <string>
#include <vector>

#include "core/registry.hpp"
#include "tools.hpp"

namespace dela::tools::rows {

enum class Kind { summary, max_abs, rise, pencil_sigma };

struct Quantity {
  Kind kind = Kind::summary;
  std::string key;  // summary key, or history column prefix
  double t = 0;     // T (max_abs, rise) or T0 (pencil_sigma)
};

struct RowSpec {
  bool ratio = false, neutral = false;
  Quantity q;
  std::vector<std::string> a, b;  // overrides of run A (the row's run) and, for a ratio, run B
  NeutralPointSpec search;        // neutral: case_file and output_dir are filled by the caller
};

// Parses a row's quantity and overrides; throws InputError naming `where` on a bad form.
RowSpec parse(const std::string& quantity, const std::string& overrides, const std::string& where);

// Joins overrides back into reference.csv's `;` form (the key of a run).
std::string join(const std::vector<std::string>& overrides);

// The value of q on one run; NaN with `why` set if it cannot be had (a missing key or column, a
// history that stops before T, a run error).
double value(const Quantity& q, const CaseResult& r, const std::string& run_error, std::string& why);

}  // namespace dela::tools::rows
