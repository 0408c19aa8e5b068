#include "core/transient.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <iterator>
#include <map>
#include <optional>
#include <sstream>

#include "core/config.hpp"
#include "core/errors.hpp"
#include "core/interrupt.hpp"
#include "core/options.hpp"

namespace dela {

namespace {

// [run] bound once (core/options.hpp); the defaults are TransientOptions' initializers.
struct RunSection {
  double t0 = TransientOptions{}.t0;
  double t_end = TransientOptions{}.t_end;
  double output_dt = TransientOptions{}.output_dt;
  double checkpoint_dt = TransientOptions{}.checkpoint_dt;
  double fields_dt = TransientOptions{}.fields_dt;
  double progress_s = TransientOptions{}.progress_s;
  template <class B>
  static void bind(B& b) {
    using R = RunSection;
    b.section("run", "time span, output rows, checkpoints and progress of a transient run")
        .real("t0", &R::t0, "initial time (model time unit)")
        .real("t_end", &R::t_end, "final time (model time unit); must exceed t0")
        .real("output_dt", &R::output_dt,
              "interval between rows of history.csv (0: first and last only)",
              Range::non_negative())
        .real("checkpoint_dt", &R::checkpoint_dt,
              "interval between checkpoints of the whole state (0: none); restart with "
              "`dela run CASE --restart OUT/checkpoint.bin`",
              Range::non_negative())
        .real("fields_dt", &R::fields_dt,
              "interval between field frames (fields/<name>_<k>.vtu and <name>.pvd for ParaView) of a "
              "model that writes fields (the coupled model); a multiple of output_dt; 0: only "
              "<name>.vtu of the final state",
              Range::non_negative())
        .real("progress_s", &R::progress_s,
              "wall seconds between progress lines on stderr (0: silent)", Range::non_negative());
  }
};

// The fixed step of the case's [integrator] (declared by the integrators' own binding, read
// here only: never passed to declare_options).
struct IntegratorStep {
  double dt = 0.0;
  template <class B>
  static void bind(B& b) {
    b.section("integrator", "").real("dt", &IntegratorStep::dt, "");
  }
};

}  // namespace

void TransientOptions::declare(Schema& schema) { declare_options<RunSection>(schema); }

TransientOptions TransientOptions::from(const Config& cfg) {
  const RunSection r = read_options<RunSection>(cfg);
  TransientOptions o;
  o.t0 = r.t0;
  o.t_end = r.t_end;
  o.output_dt = r.output_dt;
  o.checkpoint_dt = r.checkpoint_dt;
  o.fields_dt = r.fields_dt;
  o.progress_s = r.progress_s;
  if (cfg.schema().find("integrator.dt")) o.fixed_dt = read_options<IntegratorStep>(cfg).dt;
  if (!(o.t_end > o.t0))
    cfg.fail("run.t_end", "must be greater than run.t0 = " + cfg.raw().get("run.t0").value_or("0"));
  o.physics = physics_fingerprint(cfg);
  const double span = o.t_end - o.t0;
  const auto num = [](double v) { return format_real(v, 6); };
  // Every bound below is checked in double, before anything is allocated or written.
  if (o.fixed_dt > span)
    cfg.fail("integrator.dt", "the fixed step " + num(o.fixed_dt) + " exceeds the time span " +
                                  "t_end - t0 = " + num(span) + "; give dt <= " + num(span));
  if (o.output_dt > 0.0 && span / o.output_dt > kMaxRows)
    cfg.fail("run.output_dt", "asks for " + num(span / o.output_dt) + " history rows (at most " +
                                  num(kMaxRows) + "); give output_dt >= " + num(span / kMaxRows) +
                                  " or 0 for first and last only");
  if (o.checkpoint_dt > 0.0) {
    if (o.fixed_dt > 0.0 && o.checkpoint_dt < o.fixed_dt)
      cfg.fail("run.checkpoint_dt", "interval " + num(o.checkpoint_dt) +
                                        " is below the fixed step integrator.dt = " +
                                        num(o.fixed_dt) + "; give checkpoint_dt >= dt or 0");
    if (span / o.checkpoint_dt > kMaxCheckpoints)
      cfg.fail("run.checkpoint_dt", "asks for " + num(span / o.checkpoint_dt) +
                                        " checkpoint writes (at most " + num(kMaxCheckpoints) +
                                        "); give checkpoint_dt >= " + num(span / kMaxCheckpoints));
  }
  if (o.fields_dt > 0.0) {
    // Frames are taken at the history's output times.
    if (!(o.output_dt > 0.0))
      cfg.fail("run.fields_dt", "needs run.output_dt > 0 (frames are taken at the output times); give "
                                "output_dt, or fields_dt = 0 for the final state only");
    const double k = o.fields_dt / o.output_dt;
    if (k < 1.0 - 1e-9 || std::abs(k - std::round(k)) > 1e-9 * k)
      cfg.fail("run.fields_dt", "interval " + num(o.fields_dt) + " is not a multiple of run.output_dt = " +
                                    num(o.output_dt) + " (frames are taken at the output times); give " +
                                    num(std::max(1.0, std::round(k)) * o.output_dt) + " or 0");
    if (span / o.fields_dt > kMaxFieldFrames)
      cfg.fail("run.fields_dt", "asks for " + num(span / o.fields_dt) + " field frames (at most " +
                                    num(kMaxFieldFrames) + "); give fields_dt >= " + num(span / kMaxFieldFrames));
  }
  return o;
}

namespace {

// A validated value in a canonical form (1e3 and 1000 are the same physics).
std::string canonical(const Config& cfg, const OptionSpec& o) {
  switch (o.kind) {
    case OptionKind::real: return format_real(cfg.real(o.key), 17);
    case OptionKind::integer: return std::to_string(cfg.integer(o.key));
    case OptionKind::flag: return cfg.flag(o.key) ? "true" : "false";
    case OptionKind::reals: {
      std::string r;
      for (double d : cfg.reals(o.key)) r += (r.empty() ? "" : ",") + format_real(d, 17);
      return r;
    }
    case OptionKind::text:
    case OptionKind::choice: return cfg.text(o.key);
  }
  return "";
}

// The option's default in the same canonical form, or "" if it has none that parses; a key a
// newer dela added is, at its default, the physics of the dela that wrote the checkpoint.
std::optional<std::string> canonical_default(const OptionSpec& o) {
  if (!o.has_default) return std::nullopt;
  try {
    switch (o.kind) {
      case OptionKind::real: return format_real(std::stod(o.default_value), 17);
      case OptionKind::integer: return std::to_string(std::stol(o.default_value));
      case OptionKind::reals: {
        std::string r, item;
        std::istringstream is(o.default_value);
        while (std::getline(is, item, ','))
          if (item.find_first_not_of(" \t") != std::string::npos)
            r += (r.empty() ? "" : ",") + format_real(std::stod(item), 17);
        return r;
      }
      case OptionKind::flag:
      case OptionKind::text:
      case OptionKind::choice: return o.default_value;
    }
  } catch (const std::exception&) {
  }
  return std::nullopt;
}

// Worker-thread counts never change a result (every threaded kernel is bit-identical for any
// count), so they are not physics: a run may resume with another count.
bool is_thread_count(const std::string& key) {
  return key.size() >= 8 && key.compare(key.size() - 8, 8, ".threads") == 0;
}

}  // namespace

std::string physics_fingerprint(const Config& cfg) {
  std::string s;
  for (const auto& o : cfg.schema().options()) {
    const std::string section = o.key.substr(0, o.key.find('.'));
    if (section == "run" || section == "integrator" || section == "output" ||
        o.key == "case.title" || is_thread_count(o.key))
      continue;
    s += o.key + " = " + canonical(cfg, o) + "\n";
  }
  return s;
}

namespace {

std::map<std::string, std::string> fingerprint_map(const std::string& text) {
  std::map<std::string, std::string> m;
  std::istringstream is(text);
  std::string line;
  while (std::getline(is, line)) {
    const auto eq = line.find(" = ");
    if (eq != std::string::npos) m[line.substr(0, eq)] = line.substr(eq + 3);
  }
  return m;
}

void check_time(const Checkpoint& c, const TransientOptions& opt, const std::string& file) {
  const double tol = 1e-12 * std::max(1.0, std::abs(opt.t_end));
  if (!(c.t < opt.t_end - tol))
    throw InputError(file, "run.t_end",
                     "checkpoint time " + format_real(c.t, 12) + " is not before t_end = " +
                         format_real(opt.t_end, 12) + "; give a later run.t_end");
  if (!(c.t >= opt.t0 - tol))
    throw InputError(file, "run.t0",
                     "checkpoint time " + format_real(c.t, 12) + " is before t0 = " +
                         format_real(opt.t0, 12));
}

}  // namespace

void check_restart(const Checkpoint& c, const Config& cfg, const TransientOptions& opt,
                   const std::string& file) {
  const std::string mine = physics_fingerprint(cfg);
  // Compared as key -> value maps: the line order follows the schema's declaration order,
  // which differs between analyses of the same case (a continuation start written by a sweep
  // for its sub-case, core/sweep.hpp).
  if (c.physics == mine) return check_time(c, opt, file);
  auto a = fingerprint_map(c.physics);
  const auto b = fingerprint_map(mine);
  // A checkpoint of an older dela: options added since are absent there and equal to it at
  // their default; thread counts (fingerprinted by older builds) are not physics.
  std::erase_if(a, [](const auto& kv) { return is_thread_count(kv.first); });
  for (const auto& o : cfg.schema().options())
    if (!a.count(o.key) && b.count(o.key) && canonical_default(o) == b.at(o.key))
      a[o.key] = b.at(o.key);
  if (a != b) {
    std::string diff;
    int n = 0;
    for (const auto& [k, v] : b) {
      const auto it = a.find(k);
      const std::string was = it == a.end() ? "(absent)" : it->second;
      if (was == v) continue;
      if (n++ < 4) diff += (diff.empty() ? "" : ", ") + k + " = " + was + " in the checkpoint, " + v + " here";
    }
    for (const auto& [k, v] : a)
      if (!b.count(k) && n++ < 4) diff += (diff.empty() ? "" : ", ") + k + " = " + v + " in the checkpoint only";
    if (n > 4) diff += " (and " + std::to_string(n - 4) + " more)";
    throw InputError(file, "--restart",
                     "checkpoint was written by another case: " + diff +
                         "; restart only the case that wrote it");
  }
  check_time(c, opt, file);
}

// --- Checkpoint: binary, versioned, written atomically ------------------------------------

namespace {

// Version 4: the integrator statistics field by field, with stability_limited_steps; version 3
// (the statistics as the struct's bytes, without it) is still read.
constexpr char kMagic[8] = {'D', 'E', 'L', 'A', 'C', 'K', 'P', '4'};
constexpr char kMagicV3[8] = {'D', 'E', 'L', 'A', 'C', 'K', 'P', '3'};
constexpr char kMagicV2[8] = {'D', 'E', 'L', 'A', 'C', 'K', 'P', '2'};
constexpr char kMagicV1[8] = {'D', 'E', 'L', 'A', 'C', 'K', 'P', '1'};

template <class T>
void put(std::string& buf, const T& v) {
  buf.append(reinterpret_cast<const char*>(&v), sizeof(T));
}
void put_string(std::string& buf, const std::string& s) {
  put<std::uint64_t>(buf, s.size());
  buf += s;
}

// Reads from the bytes of a checkpoint; every count is checked against what is left, so a
// crafted header cannot make the loader allocate or loop.
class Reader {
 public:
  Reader(const std::string& bytes, std::string name) : b_(bytes), name_(std::move(name)) {}
  [[noreturn]] void corrupt(const std::string& what) const {
    throw InputError(name_, "--restart", "truncated or corrupt checkpoint file (" + what + ")");
  }
  std::size_t left() const { return b_.size() - pos_; }
  template <class T>
  T get(const char* what) {
    if (left() < sizeof(T)) corrupt(what);
    T v{};
    std::memcpy(&v, b_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return v;
  }
  // A count of items of `item_bytes` each that must fit in the rest of the file.
  std::uint64_t count(std::size_t item_bytes, const char* what) {
    const auto n = get<std::uint64_t>(what);
    if (item_bytes > 0 && n > left() / item_bytes) corrupt(std::string(what) + " beyond the end");
    return n;
  }
  void doubles(std::vector<double>& v, std::uint64_t n, const char* what) {
    if (n > left() / sizeof(double)) corrupt(what);
    v.resize(n);
    if (n) std::memcpy(v.data(), b_.data() + pos_, n * sizeof(double));
    pos_ += n * sizeof(double);
  }
  std::string string(const char* what) {
    const auto n = count(1, what);
    std::string s = b_.substr(pos_, n);
    pos_ += n;
    return s;
  }

 private:
  const std::string& b_;
  std::string name_;
  std::size_t pos_ = 0;
};

}  // namespace

void Checkpoint::save(const std::filesystem::path& path) const {
  std::string buf(kMagic, sizeof kMagic);
  put(buf, t);
  put(buf, h_last);
  put<std::uint64_t>(buf, y.size());
  buf.append(reinterpret_cast<const char*>(y.data()), y.size() * sizeof(double));
  put<std::uint64_t>(buf, history.columns.size());
  for (const auto& c : history.columns) put_string(buf, c);
  put<std::uint64_t>(buf, history.rows.size());
  for (const auto& r : history.rows)
    buf.append(reinterpret_cast<const char*>(r.data()), r.size() * sizeof(double));
  for (std::size_t k = 0; k < std::size(kStatCounters); ++k) {
    if (k == kStatCountersV3) put(buf, stats.wall_s);
    put<std::int64_t>(buf, stats.*kStatCounters[k]);
  }
  put_string(buf, physics);
  put_string(buf, layout);
  write_file_atomic(path, buf);
}

Checkpoint Checkpoint::load(const std::filesystem::path& path, std::size_t expected_size) {
  const std::string p = path.string();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw InputError(p, "--restart", "cannot open checkpoint file (no such file)");
  std::ifstream is(path, std::ios::binary);
  if (!is) throw InputError(p, "--restart", "cannot open checkpoint file");
  std::ostringstream os;
  os << is.rdbuf();
  return parse(os.str(), p, expected_size);
}

Checkpoint Checkpoint::parse(const std::string& bytes, const std::string& p,
                             std::size_t expected_size) {
  if (bytes.size() >= 8 && (std::memcmp(bytes.data(), kMagicV1, 8) == 0 ||
                            std::memcmp(bytes.data(), kMagicV2, 8) == 0))
    throw InputError(p, "--restart",
                     "checkpoint of an older dela (no state layout); rerun the case");
  const bool v3 = bytes.size() >= 8 && std::memcmp(bytes.data(), kMagicV3, 8) == 0;
  if (!v3 && (bytes.size() < 8 || std::memcmp(bytes.data(), kMagic, 8) != 0))
    throw InputError(p, "--restart", "not a dela checkpoint file");
  Reader in(bytes, p);
  (void)in.get<std::uint64_t>("magic");
  Checkpoint c;
  c.t = in.get<double>("time");
  c.h_last = in.get<double>("step");
  if (!std::isfinite(c.t) || !std::isfinite(c.h_last)) in.corrupt("non-finite time or step");
  const auto n = in.count(sizeof(double), "state size");
  if (n != expected_size)
    throw InputError(p, "--restart",
                     "checkpoint holds " + std::to_string(n) + " state values, the case has " +
                         std::to_string(expected_size) + " (different model or mesh?)");
  in.doubles(c.y, n, "state");
  const auto ncol = in.count(sizeof(std::uint64_t), "column count");
  for (std::uint64_t j = 0; j < ncol; ++j) c.history.columns.push_back(in.string("column name"));
  const auto nrow = in.count(std::max<std::uint64_t>(ncol, 1) * sizeof(double), "row count");
  if (ncol == 0 && nrow > 0) in.corrupt("rows without columns");
  c.history.rows.reserve(nrow);
  for (std::uint64_t i = 0; i < nrow; ++i) {
    std::vector<double> row;
    in.doubles(row, ncol, "history row");
    c.history.rows.push_back(std::move(row));
  }
  const std::size_t counters = v3 ? kStatCountersV3 : std::size(kStatCounters);
  for (std::size_t k = 0; k < counters; ++k) {
    if (k == kStatCountersV3) c.stats.wall_s = in.get<double>("statistics");
    c.stats.*kStatCounters[k] = long(in.get<std::int64_t>("statistics"));
  }
  if (v3) c.stats.wall_s = in.get<double>("statistics");
  c.physics = in.string("physics");
  c.layout = in.string("layout");
  if (in.left() != 0) in.corrupt("trailing bytes");
  return c;
}

std::string checkpoint_layout(const Model& model) {
  std::string d = model.layout().describe();
  if (const auto dist = model.distribution()) d += dist->partition + "\n";
  return d;
}

std::filesystem::path checkpoint_piece(const std::filesystem::path& file, int rank, int ranks) {
  if (ranks <= 1) return file;
  const std::string piece = ".rank" + std::to_string(rank) + "of" + std::to_string(ranks);
  return file.parent_path() / (file.stem().string() + piece + file.extension().string());
}

std::filesystem::path checkpoint_piece(const std::filesystem::path& file, const Model& model) {
  const auto d = model.distribution();
  return d ? checkpoint_piece(file, d->rank, d->ranks) : file;
}

namespace {

// load() and then the recorded layout against `mine` (describe() lines, then a partition).
Checkpoint load_checked(const std::filesystem::path& path, std::size_t size, const std::string& mine) {
  Checkpoint c = Checkpoint::load(path, size);
  if (c.layout == mine) return c;
  auto lines = [](const std::string& d) {
    std::vector<std::string> v;
    std::istringstream is(d);
    for (std::string l; std::getline(is, l);) v.push_back(l);
    return v;
  };
  const auto a = lines(c.layout), b = lines(mine);
  std::size_t i = 0;
  while (i < a.size() && i < b.size() && a[i] == b[i]) ++i;
  auto show = [](const std::vector<std::string>& v, std::size_t k) {
    return k < v.size() ? "'" + v[k] + "'" : std::string("nothing");
  };
  auto partition = [](const std::vector<std::string>& v, std::size_t k) {
    return k < v.size() && v[k].rfind("partition ", 0) == 0;
  };
  if (partition(a, i) || partition(b, i))
    throw InputError(path.string(), "--restart",
                     "the checkpoint is of another partition: " + show(a, i) + " there, " + show(b, i) +
                         " here; restart on the mesh and rank count that wrote it");
  throw InputError(path.string(), "--restart",
                   "the checkpoint's state block " + std::to_string(i + 1) + " is " + show(a, i) +
                       ", the case's " + show(b, i) + " (name size count components)");
}

}  // namespace

Checkpoint Checkpoint::load(const std::filesystem::path& path, const StateLayout& layout) {
  return load_checked(path, layout.size(), layout.describe());
}

Checkpoint Checkpoint::load(const std::filesystem::path& path, const Model& model) {
  return load_checked(path, model.size(), checkpoint_layout(model));
}

// --- The driver -----------------------------------------------------------------------------

namespace {

using Clock = std::chrono::steady_clock;

// Next grid time t0 + k*dt strictly after t (with a relative guard against round-off).
double next_grid_time(double t0, double dt, double t, double t_end) {
  if (dt <= 0.0) return t_end;
  const double eps = 1e-9 * dt;
  const double k = std::floor((t - t0 + eps) / dt) + 1.0;
  return std::min(t0 + k * dt, t_end);
}

// The first time of the fixed-step grid t0 + k*h at or after t (t itself if h <= 0).
double onto_step_grid(double t0, double h, double t, double t_end) {
  if (h <= 0.0) return t;
  const double k = std::ceil((t - t0) / h - 1e-9);
  return std::min(t0 + k * h, t_end);
}

bool all_finite(const std::vector<double>& y) {
  for (double v : y)
    if (!std::isfinite(v)) return false;
  return true;
}

// The model as the integrator sees it: every call is forwarded; each right-hand-side
// evaluation also polls for SIGINT/SIGTERM and, every progress_s wall seconds, prints the
// progress line. Evaluations happen many times per step, so this reports even when a run has
// no output rows and stops within one step of a signal.
class Monitored final : public Model {
 public:
  Monitored(Model& m, const TransientOptions& opt, std::function<long()> steps, double t_first,
            long steps_before)
      : m_(m), opt_(opt), steps_(std::move(steps)), t_first_(t_first),
        steps_before_(steps_before), wall0_(Clock::now()), last_(wall0_) {}

  double t_accepted = 0.0;  // last output time reached (for the Interrupted message)

  // Forwarded too: without it the integrator would take a distributed model's state for a
  // serial one on each rank (local error norms, ranks stepping apart).
  std::optional<StateDistribution> distribution() const override { return m_.distribution(); }
  const StateLayout& layout() const override { return m_.layout(); }
  void initial_state(std::span<double> y0) const override { m_.initial_state(y0); }
  void rhs(double t, std::span<const double> y, std::span<double> f) override {
    tick(t);
    m_.rhs(t, y, f);
  }
  bool has_split() const override { return m_.has_split(); }
  void rhs_explicit(double t, std::span<const double> y, std::span<double> f) override {
    tick(t);
    m_.rhs_explicit(t, y, f);
  }
  void rhs_implicit(double t, std::span<const double> y, std::span<double> f) override {
    tick(t);
    m_.rhs_implicit(t, y, f);
  }
  bool has_jacobian(RhsPart p) const override { return m_.has_jacobian(p); }
  bool implicit_part_is_linear() const override { return m_.implicit_part_is_linear(); }
  CsrMatrix jacobian_pattern(RhsPart p) const override { return m_.jacobian_pattern(p); }
  void jacobian(RhsPart p, double t, std::span<const double> y, CsrMatrix& J) override {
    m_.jacobian(p, t, y, J);
  }
  double stable_step(double t, std::span<const double> y) const override {
    return m_.stable_step(t, y);
  }
  double explicit_stable_step(double t, std::span<const double> y) const override {
    return m_.explicit_stable_step(t, y);
  }
  std::string time_label() const override { return m_.time_label(); }
  std::vector<std::string> diagnostic_names() const override { return m_.diagnostic_names(); }
  void diagnostics(double t, std::span<const double> y, std::span<double> out) const override {
    m_.diagnostics(t, y, out);
  }
  void summarize(double t, std::span<const double> y, Summary& s) const override {
    m_.summarize(t, y, s);
  }
  void post_step(double t, std::span<const double> y) override { m_.post_step(t, y); }
  bool has_freezable_part() const override { return m_.has_freezable_part(); }
  void rhs_staged(double t, std::span<const double> y, std::span<double> f,
                  FreezeMode mode) override {
    tick(t);
    m_.rhs_staged(t, y, f, mode);
  }

 private:
  void tick(double t) {
    if (!interrupt_agreement_set()) throw_if_interrupted(t_accepted);  // on ranks: between advances
    if (opt_.progress_s <= 0.0 || (++calls_ & 15u) != 1) return;
    const auto now = Clock::now();
    if (std::chrono::duration<double>(now - last_).count() < opt_.progress_s) return;
    last_ = now;
    const double el = std::chrono::duration<double>(now - wall0_).count();
    const double frac = (t - t_first_) / (opt_.t_end - t_first_);
    const long steps = steps_();
    std::fprintf(stderr, "[dela] %sstep %ld  t = %.6g / %.6g (%.1f%%)  %.0f steps/s  ETA %s\n",
                 opt_.progress_prefix.c_str(), steps, t, opt_.t_end, 100.0 * (t - opt_.t0) / (opt_.t_end - opt_.t0),
                 el > 0 ? double(steps - steps_before_) / el : 0.0,
                 format_hms(frac > 0 ? el * (1.0 - frac) / frac : -1.0).c_str());
  }

  Model& m_;
  const TransientOptions& opt_;
  std::function<long()> steps_;
  double t_first_;
  long steps_before_;
  Clock::time_point wall0_, last_;
  unsigned calls_ = 0;
};

}  // namespace

TransientResult integrate(Model& model, Integrator& integrator, const TransientOptions& opt,
                          const std::optional<Checkpoint>& restart,
                          const OutputObserver& observer) {
  // A loop of runs (chunks, meshes) stops at its next run once a signal has arrived.
  const auto stop_if_interrupted = [](double t) {
    if (const int sig = agreed_interrupt_signal()) throw Interrupted(sig, t);
  };
  stop_if_interrupted(restart ? restart->t : opt.t0);
  TransientResult r;
  const std::size_t n = model.size();
  std::vector<double> y(n), diag;
  const auto diag_names = model.diagnostic_names();
  diag.resize(diag_names.size());
  r.history.columns.push_back(model.time_label());
  r.history.notes = {"dela time history: one row per output time ([run] output_dt) and at t_end",
                     "columns: time, then the model's diagnostics; units in brackets"};
  for (const auto& d : diag_names) r.history.columns.push_back(d);

  auto record = [&](double t) {
    std::vector<double> row{t};
    if (!diag.empty()) {
      model.diagnostics(t, y, diag);
      row.insert(row.end(), diag.begin(), diag.end());
    }
    r.history.add_row(std::move(row));
  };

  double t = opt.t0, h0 = 0.0;
  IntegratorStats stats;
  if (restart) {
    // The runner checked the physics and the time (check_restart) before writing anything.
    if (restart->history.columns != r.history.columns)
      throw InputError("--restart", "--restart", "checkpoint history columns differ from the case");
    y = restart->y;
    t = restart->t;
    h0 = restart->h_last;
    r.history.rows = restart->history.rows;
    stats = restart->stats;
  } else {
    model.initial_state(y);
    record(t);
    if (observer) observer(t, y);
  }

  Monitored monitored(model, opt, [&] { return stats.steps + integrator.stats().steps; }, t,
                      stats.steps);
  monitored.t_accepted = t;
  const double t_tol = 1e-12 * std::max(1.0, std::abs(opt.t_end));

  try {
    while (t < opt.t_end - t_tol) {
      // Checkpoint boundaries lie on the fixed-step grid, so they add no step.
      const double seg_end = onto_step_grid(
          opt.t0, opt.fixed_dt, next_grid_time(opt.t0, opt.checkpoint_dt, t, opt.t_end), opt.t_end);
      integrator.init(monitored, t, y, h0);
      integrator.set_stop_time(seg_end);
      while (t < seg_end - t_tol) {
        // Rows are written on the output grid t0 + k*output_dt and at t_end; checkpoint
        // boundaries in between are integrated to but not recorded.
        const double t_grid = next_grid_time(opt.t0, opt.output_dt, t, opt.t_end);
        const double tout = std::min(t_grid, seg_end);
        integrator.advance(tout, y);
        t = tout;
        if (opt.check_finite && !all_finite(y))
          throw SolverError("non-finite state (NaN or Inf)", t);
        model.post_step(t, y);
        const bool on_output = tout == t_grid || t >= opt.t_end - t_tol;
        if (on_output) record(t);
        if (observer) observer(t, y);
        monitored.t_accepted = t;
        stop_if_interrupted(t);
      }
      stats += integrator.stats();
      h0 = integrator.last_step();
      if (!opt.checkpoint_file.empty() && seg_end < opt.t_end - t_tol) {
        Checkpoint c{t, h0, y, r.history, stats, opt.physics, checkpoint_layout(model)};
        c.save(opt.checkpoint_file);
      }
    }
  } catch (const SolverError& e) {
    stats += integrator.stats();
    r.failed = true;
    r.failure = e.what();
    r.t_reached = std::max(t, e.t_reached());
    r.y = y;
    r.stats = stats;
    return r;
  } catch (const Interrupted& e) {
    stats += integrator.stats();
    r.interrupt_signal = e.signal();
    r.failure = std::string("interrupted by ") + signal_name(e.signal());
    r.t_reached = t;
    r.y = y;
    r.stats = stats;
    return r;
  }
  r.t_reached = t;
  r.y = std::move(y);
  r.stats = stats;
  return r;
}

std::string format_hms(double s) {
  if (!std::isfinite(s) || s < 0) return "--:--:--";
  if (s >= 360000.0) return ">99:59:59";
  const long v = static_cast<long>(s + 0.5);
  char buf[32];
  std::snprintf(buf, sizeof buf, "%02ld:%02ld:%02ld", v / 3600, (v / 60) % 60, v % 60);
  return buf;
}

}  // namespace dela
