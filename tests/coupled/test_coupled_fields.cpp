// The coupled model's field files (Model::field_files, core/field_series.hpp): flow.vtu is the
// fluid on the mesh the springs moved, plate.vtu the plate at its deformed positions, and
// run.fields_dt writes a ParaView series of them at the output times.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/case_runner.hpp"
#include "core/config.hpp"
#include "core/output.hpp"
#include "coupled/coupled_config.hpp"
#include "box_case.hpp"

namespace dela {
namespace {

// The numbers of the DataArray whose opening tag contains `tag` (a Name="..." or the Points').
std::vector<double> data_array(const std::string& vtu, const std::string& tag) {
  std::size_t at = vtu.find(tag);
  EXPECT_NE(at, std::string::npos) << tag;
  if (at == std::string::npos) return {};
  // the Points' array follows its tag; a named array's tag holds the name
  const std::size_t open = tag == "<Points>" ? vtu.find("<DataArray", at) : vtu.rfind("<DataArray", at);
  at = vtu.find('>', open) + 1;
  std::istringstream in(vtu.substr(at, vtu.find("</DataArray>", at) - at));
  std::vector<double> v;
  for (double x; in >> x;) v.push_back(x);
  return v;
}

// A state with the plate bent (q = 2e-3 s x the initial mode velocity: 2 mm at the centre) and
// moving: the flow file's points are the springs' positions of it, its mesh velocity theirs,
// and the plate file's points the reference nodes plus the displacement it lists (to the 12
// printed digits).
TEST(CoupledFields, FilesHoldTheSurfaceTheFluidAndThePlateShare) {
  auto m = coupled::make_coupled_model(load_case(RawConfig::from_text(box_case("method = erk"), "box")));
  std::vector<double> y(m->size());
  m->initial_state(y);
  const auto sr = m->structure_range();
  const std::size_t n = m->setup().structure->num_free();
  for (std::size_t i = 0; i < n; ++i) y[sr.offset + i] = 2e-3 * y[sr.offset + n + i];
  std::vector<double> x, v;
  m->mesh_state(y, x, v);
  const auto files = m->field_files(0.0, y);
  ASSERT_EQ(files.size(), 2u);
  EXPECT_EQ(files[0].name, "flow");
  EXPECT_EQ(files[1].name, "plate");
  const auto& fluid = m->fluid().mesh();
  const auto px = data_array(files[0].text, "<Points>"), mv = data_array(files[0].text, "Name=\"mesh_velocity\"");
  ASSERT_EQ(px.size(), 3 * fluid.num_nodes());
  ASSERT_EQ(mv.size(), px.size());
  double moved = 0, dx = 0, dv = 0, vmax = 0;
  for (std::size_t i = 0; i < px.size(); ++i) {
    moved = std::max(moved, std::abs(x[i] - fluid.x[i]));
    dx = std::max(dx, std::abs(px[i] - x[i]));
    dv = std::max(dv, std::abs(mv[i] - v[i]));
    vmax = std::max(vmax, std::abs(v[i]));
  }
  EXPECT_GT(moved, 1e-3);  // the wall nodes follow the plate
  EXPECT_LT(dx, 1e-12);
  EXPECT_GT(vmax, 0.5);    // 1 m/s at the centre
  EXPECT_LT(dv, 1e-11 * vmax);
  const auto& s = *m->setup().structure;
  const auto pp = data_array(files[1].text, "<Points>"), u = data_array(files[1].text, "Name=\"displacement\"");
  const auto pv = data_array(files[1].text, "Name=\"velocity\"");
  ASSERT_EQ(pp.size(), 3 * s.mesh().num_nodes());
  ASSERT_EQ(u.size(), pp.size());
  const Eigen::VectorXd ue = s.expand(Eigen::Map<const Eigen::VectorXd>(&y[sr.offset], Eigen::Index(n)));
  const Eigen::VectorXd ve = s.expand(Eigen::Map<const Eigen::VectorXd>(&y[sr.offset + n], Eigen::Index(n)));
  double wmax = 0;
  for (std::size_t i = 0; i < s.mesh().num_nodes(); ++i)
    for (int k = 0; k < 3; ++k) {
      const std::size_t j = 3 * i + std::size_t(k);
      EXPECT_NEAR(pp[j], s.mesh().nodes[i](k) + ue(Eigen::Index(6 * i + k)), 1e-12);
      EXPECT_NEAR(u[j], ue(Eigen::Index(6 * i + k)), 1e-14);
      EXPECT_NEAR(pv[j], ve(Eigen::Index(6 * i + k)), 1e-11);
      if (k == 2) wmax = std::max(wmax, std::abs(u[j]));
    }
  EXPECT_GT(wmax, 1e-3);
}

std::string read(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The case `text` run into the fresh (emptied) folder `dir`.
CaseResult run_into(const std::filesystem::path& dir, const std::string& text, const std::vector<std::string>& overrides) {
  std::filesystem::remove_all(dir);
  RunOptions o;
  o.progress = false;
  o.output_dir = dir;
  return run_case_text(text, dir.filename().string(), overrides, o);
}

// run.fields_dt = 2 x output_dt over four output intervals: frames at t = 0, 5e-4 and 1e-3
// (k = 0, 1, 2), the .pvd listing them with their times, flow.vtu the last frame's state.
TEST(CoupledFields, SeriesAtFieldsDtAndTheFinalState) {
  const auto dir = std::filesystem::path(testing::TempDir()) / "coupled_fields_series";
  const CaseResult r = run_into(dir, box_case("method = erk"), {"run.output_dt=2.5e-4", "run.fields_dt=5e-4"});
  ASSERT_FALSE(r.failed) << r.failure;
  EXPECT_EQ(r.summary.at("field_frames"), 3.0);
  for (const char* name : {"flow", "plate"}) {
    for (int k = 0; k < 3; ++k)
      EXPECT_TRUE(std::filesystem::exists(dir / "fields" / (std::string(name) + "_0000" + std::to_string(k) + ".vtu")));
    EXPECT_FALSE(std::filesystem::exists(dir / "fields" / (std::string(name) + "_00003.vtu")));
    const std::string pvd = read(dir / (std::string(name) + ".pvd"));
    std::vector<double> times;
    for (std::size_t at = pvd.find("timestep=\""); at != std::string::npos; at = pvd.find("timestep=\"", at + 1))
      times.push_back(std::stod(pvd.substr(at + 10)));
    ASSERT_EQ(times.size(), 3u) << pvd;
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(times[std::size_t(k)], 5e-4 * k, 1e-15) << pvd;
    EXPECT_EQ(read(dir / (std::string(name) + ".vtu")), read(dir / "fields" / (std::string(name) + "_00002.vtu")));
  }
  // without fields_dt: the final state only
  const auto plain = std::filesystem::path(testing::TempDir()) / "coupled_fields_plain";
  const CaseResult p = run_into(plain, box_case("method = erk"), {"run.output_dt=2.5e-4"});
  ASSERT_FALSE(p.failed) << p.failure;
  EXPECT_TRUE(std::filesystem::exists(plain / "flow.vtu"));
  EXPECT_TRUE(std::filesystem::exists(plain / "plate.vtu"));
  EXPECT_FALSE(std::filesystem::exists(plain / "fields"));
  EXPECT_EQ(read(plain / "flow.vtu"), read(dir / "flow.vtu"));
}

// fields_dt on a model without fields (the ODE verification model): a valid case, nothing written
// for it and no frames counted.
TEST(CoupledFields, AModelWithoutFieldsWritesNoFrames) {
  const auto dir = std::filesystem::path(testing::TempDir()) / "no_fields_series";
  const CaseResult r = run_into(dir, "[case]\nmodel = verification_ode\n[run]\nt_end = 1\noutput_dt = 0.25\n"
                                     "fields_dt = 0.5\n[integrator]\ndt = 0.05\n", {});
  ASSERT_FALSE(r.failed) << r.failure;
  EXPECT_EQ(r.summary.count("field_frames"), 0u);
  EXPECT_TRUE(std::filesystem::exists(dir / "history.csv"));
  EXPECT_FALSE(std::filesystem::exists(dir / "fields"));
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    EXPECT_NE(e.path().extension(), ".pvd");
    EXPECT_NE(e.path().extension(), ".vtu");
  }
}

}  // namespace
}  // namespace dela
