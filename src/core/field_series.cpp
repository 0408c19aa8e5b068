#include "core/field_series.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace dela {

// A distributed model's field_files is collective (core/model.hpp): every rank takes part in
// every frame, and only the output rank (whose folder is enabled) gets files and writes them.
void FieldSeries::observe(const Model& m, double t, std::span<const double> y) {
  if (!(dt_ > 0.0)) return;
  const double x = (t - t0_) / dt_;
  const long k = std::lround(x);
  // frame times are output times (fields_dt a multiple of output_dt); checkpoint boundaries
  // and t_end in between are not frames
  if (k < next_ || std::abs(x - double(k)) > 1e-9 * std::max(1.0, x)) return;
  if (!(out_->enabled() || m.distribution())) return;
  const std::vector<FieldFile> files = m.field_files(t, y);
  next_ = k + 1;
  if (files.empty()) return;  // a model without fields (or another rank): no frames to count
  char stem[32];
  std::snprintf(stem, sizeof stem, "_%05ld.vtu", k);
  for (const FieldFile& f : files) {
    const std::string file = "fields/" + f.name + stem;
    out_->write(file, f.text);
    series_[f.name].emplace_back(t, file);
  }
  ++frames_;
  write_collections();
}

void FieldSeries::final(const Model& m, double t, std::span<const double> y) const {
  if (!(out_->enabled() || m.distribution())) return;
  for (const FieldFile& f : m.field_files(t, y)) out_->write(f.name + ".vtu", f.text);
}

void FieldSeries::write_collections() const {
  for (const auto& [name, frames] : series_) {
    std::ostringstream o;
    o << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n  <Collection>\n";
    for (const auto& [t, file] : frames) {
      char time[32];  // the shortest text that reads back as t
      *std::to_chars(time, time + sizeof time - 1, t).ptr = '\0';
      o << "    <DataSet timestep=\"" << time << "\" file=\"" << file << "\"/>\n";
    }
    o << "  </Collection>\n</VTKFile>\n";
    out_->write(name + ".pvd", o.str());
  }
}

}  // namespace dela
