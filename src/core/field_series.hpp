// Field files of a transient run (Model::field_files) for ParaView:
//   <name>.vtu                 the final state, or after a failure the last good state;
//   fields/<name>_<k>.vtu      with run.fields_dt = d > 0, the state at t0 + k d (k = 0, 1, ...,
//                              five digits), taken at the history's output times (d is a
//                              multiple of run.output_dt, core/transient.cpp);
//   <name>.pvd                 the frames' collection with their times, rewritten after every
//                              frame (a stopped run's series opens as far as it got).
// A restarted run numbers its frames by their time, so its series continues the first one's
// (its .pvd lists the frames it wrote).
#pragma once

#include <map>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "core/model.hpp"
#include "core/output.hpp"

namespace dela {

class FieldSeries {
 public:
  // dt <= 0: no frames, only final().
  FieldSeries(const OutputDir& out, double t0, double dt) : out_(&out), t0_(t0), dt_(dt) {}
  // At an output time t: writes the frame of the state y if t is the next frame time.
  void observe(const Model& m, double t, std::span<const double> y);
  // <name>.vtu of every field file of m at (t, y).
  void final(const Model& m, double t, std::span<const double> y) const;
  long frames() const { return frames_; }

 private:
  void write_collections() const;
  const OutputDir* out_;
  double t0_, dt_;
  long next_ = 0, frames_ = 0;
  std::map<std::string, std::vector<std::pair<double, std::string>>> series_;  // name -> (t, file)
};

}  // namespace dela
