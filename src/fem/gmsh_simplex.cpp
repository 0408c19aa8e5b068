#include "fem/gmsh_simplex.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <set>
#include <sstream>
#include <stdexcept>
#include <unordered_map>

extern char** environ;

namespace dela::fem {

namespace {

[[noreturn]] void bad(const std::filesystem::path& f, const std::string& what) {
  throw std::runtime_error(f.string() + ": " + what);
}

struct RawElements {
  int type = 0, dim = 0, entity = 0;
  std::vector<long> nodes;  // gmsh node tags, nodes-per-element each
};

int nodes_of_type(int type) {
  switch (type) {
    case 15: return 1;  // point
    case 1: return 2;   // line
    case 2: return 3;   // triangle
    case 4: return 4;   // tetrahedron
    default: return -1;
  }
}

}  // namespace

MshRead read_simplex_msh(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) bad(file, "cannot open mesh file");
  std::map<std::pair<int, int>, std::string> phys_name;           // (dim, tag) -> name
  std::map<std::pair<int, int>, std::vector<int>> entity_phys;    // (dim, entity) -> tags
  std::unordered_map<long, std::array<double, 3>> coords;
  std::vector<RawElements> blocks;
  std::vector<std::pair<long, long>> periodic;
  std::string line;
  bool format_ok = false;
  while (std::getline(in, line)) {
    if (line == "$MeshFormat") {
      double version;
      int binary, size;
      in >> version >> binary >> size;
      if (version < 4.1 - 1e-9 || version >= 5) bad(file, "msh format " + std::to_string(version) + " not supported (write 4.1: gmsh -format msh41)");
      if (binary) bad(file, "binary .msh not supported (write ASCII)");
      format_ok = true;
    } else if (line == "$PhysicalNames") {
      int n;
      in >> n;
      for (int k = 0; k < n; ++k) {
        int dim, tag;
        in >> dim >> tag;
        std::getline(in, line);
        const auto a = line.find('"'), b = line.rfind('"');
        phys_name[{dim, tag}] = a != std::string::npos && b > a ? line.substr(a + 1, b - a - 1) : "";
      }
    } else if (line == "$Entities") {
      long np, nc, ns, nv;
      in >> np >> nc >> ns >> nv;
      const long counts[4] = {np, nc, ns, nv};
      for (int dim = 0; dim < 4; ++dim)
        for (long k = 0; k < counts[dim]; ++k) {
          int tag;
          double box[6];
          in >> tag;
          for (int j = 0; j < (dim == 0 ? 3 : 6); ++j) in >> box[j];
          long nphys;
          in >> nphys;
          for (long p = 0; p < nphys; ++p) {
            int pt;
            in >> pt;
            entity_phys[{dim, tag}].push_back(std::abs(pt));
          }
          if (dim > 0) {
            long nb, dummy;
            in >> nb;
            for (long b = 0; b < nb; ++b) in >> dummy;
          }
        }
    } else if (line == "$Nodes") {
      long nb, nn, mn, mx;
      in >> nb >> nn >> mn >> mx;
      for (long b = 0; b < nb; ++b) {
        int dim, ent, param;
        long count;
        in >> dim >> ent >> param >> count;
        std::vector<long> tags(std::size_t(std::max(0L, count)));
        for (auto& t : tags) in >> t;
        for (long t : tags) {
          std::array<double, 3> p;
          in >> p[0] >> p[1] >> p[2];
          for (int j = 0; j < (param ? dim : 0); ++j) {
            double u;
            in >> u;
          }
          coords[t] = p;
        }
      }
    } else if (line == "$Elements") {
      long nb, ne, mn, mx;
      in >> nb >> ne >> mn >> mx;
      for (long b = 0; b < nb; ++b) {
        RawElements e;
        long count;
        in >> e.dim >> e.entity >> e.type >> count;
        const int k = nodes_of_type(e.type);
        if (k < 0) bad(file, "element type " + std::to_string(e.type) + " not supported (linear points, lines, triangles, tetrahedra only)");
        e.nodes.resize(std::size_t(count * k));
        for (long j = 0; j < count; ++j) {
          long tag;
          in >> tag;
          for (int a = 0; a < k; ++a) in >> e.nodes[std::size_t(j * k + a)];
        }
        blocks.push_back(std::move(e));
      }
    } else if (line == "$Periodic") {
      long nl;
      in >> nl;
      for (long l = 0; l < nl; ++l) {
        int dim, tag, master;
        long naff, ncorr;
        in >> dim >> tag >> master >> naff;
        for (long a = 0; a < naff; ++a) {
          double v;
          in >> v;
        }
        in >> ncorr;
        for (long c = 0; c < ncorr; ++c) {
          long a, m;
          in >> a >> m;
          periodic.push_back({a, m});
        }
      }
    }
    if (!in) bad(file, "malformed .msh (reading section " + line + ")");
  }
  if (!format_ok) bad(file, "not a gmsh .msh file (no $MeshFormat)");

  auto groups_of = [&](int dim, int entity) {
    std::vector<std::string> r;
    auto it = entity_phys.find({dim, entity});
    if (it == entity_phys.end()) return r;
    for (int p : it->second) {
      auto n = phys_name.find({dim, p});
      r.push_back(n != phys_name.end() ? n->second : "physical_" + std::to_string(p));
    }
    return r;
  };
  // Cells: elements of the `fluid` group of the highest dimension present.
  int dim = 0;
  for (const auto& b : blocks)
    for (const auto& g : groups_of(b.dim, b.entity))
      if (g == "fluid") dim = std::max(dim, b.dim);
  if (dim < 2) bad(file, "no triangles or tetrahedra in a physical group named 'fluid'");
  MshRead r;
  SimplexMesh& m = r.mesh;
  m.dim = dim;
  std::unordered_map<long, int> index;
  auto node = [&](long tag) {
    auto it = index.find(tag);
    if (it != index.end()) return it->second;
    auto c = coords.find(tag);
    if (c == coords.end()) bad(file, "element refers to node " + std::to_string(tag) + " which is not in $Nodes");
    const int id = int(index.size());
    index[tag] = id;
    for (int j = 0; j < dim; ++j) m.x.push_back(c->second[std::size_t(j)]);
    if (dim == 2 && std::abs(c->second[2]) > 1e-12) bad(file, "2-D mesh with a node off the plane z = 0 (node " + std::to_string(tag) + ")");
    return id;
  };
  const int cell_type = dim == 2 ? 2 : 4, face_type = dim == 2 ? 1 : 2;
  for (const auto& b : blocks) {
    if (b.dim != dim || b.type != cell_type) continue;
    bool fluid = false;
    for (const auto& g : groups_of(b.dim, b.entity)) fluid = fluid || g == "fluid";
    if (!fluid) continue;
    for (long t : b.nodes) m.cells.push_back(node(t));
  }
  for (const auto& b : blocks) {
    if (b.dim != dim - 1 || b.type != face_type) continue;
    for (const auto& g : groups_of(b.dim, b.entity)) {
      int gi = m.group_index(g);
      if (gi < 0) {
        gi = int(m.groups.size());
        m.groups.push_back(g);
      }
      for (std::size_t j = 0; j < b.nodes.size(); j += std::size_t(dim)) {
        for (int a = 0; a < dim; ++a) {
          auto it = index.find(b.nodes[j + std::size_t(a)]);
          if (it == index.end()) bad(file, "boundary group '" + g + "' has a node that no 'fluid' cell uses");
          m.faces.push_back(it->second);
        }
        m.face_group.push_back(gi);
      }
    }
  }
  std::vector<std::pair<int, int>> links;
  for (auto [a, b] : periodic) {
    auto ia = index.find(a), ib = index.find(b);
    if (ia != index.end() && ib != index.end()) links.push_back({ia->second, ib->second});
  }
  r.problems = finalize(m, links);
  return r;
}

void run_gmsh(const std::filesystem::path& geo, const std::filesystem::path& out,
              const std::map<std::string, double>& numbers) {
  std::vector<std::string> args = {"gmsh", geo.string(), "-3", "-format", "msh41", "-o",
                                   out.string(), "-v", "2"};
  for (const auto& [k, v] : numbers) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    args.insert(args.end(), {"-setnumber", k, buf});
  }
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const std::string log = out.string() + ".log";
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&fa, 1, 2);
  posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
  pid_t pid;
  const int rc = posix_spawnp(&pid, "gmsh", &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  if (rc != 0) throw std::runtime_error(geo.string() + ": cannot run gmsh (is it installed? apt-get install gmsh)");
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || !std::filesystem::exists(out)) {
    std::ifstream l(log);
    std::string s, last;
    while (std::getline(l, s))
      if (s.find("rror") != std::string::npos) last = s;
    throw std::runtime_error(geo.string() + ": gmsh failed" + (last.empty() ? "" : ": " + last) + " (log " + log + ")");
  }
}

std::filesystem::path cached_gmsh(const std::filesystem::path& geo,
                                  const std::map<std::string, double>& numbers,
                                  const std::filesystem::path& cache_dir) {
  std::ifstream in(geo);
  if (!in) throw std::runtime_error(geo.string() + ": cannot open .geo file");
  std::stringstream text;
  text << in.rdbuf();
  std::string key = text.str();
  for (const auto& [k, v] : numbers) {
    char buf[80];
    std::snprintf(buf, sizeof buf, "|%s=%.17g", k.c_str(), v);
    key += buf;
  }
  char hash[32];
  std::snprintf(hash, sizeof hash, "%016zx", std::hash<std::string>{}(key));
  std::filesystem::create_directories(cache_dir);
  const auto msh = cache_dir / (geo.stem().string() + "_" + hash + ".msh");
  if (std::filesystem::exists(msh)) return msh;
  // gmsh writes a temporary name of its own, per process and per call (the rows of a validation
  // mesh the same file on several threads); the rename makes concurrent runs safe.
  static std::atomic<long> calls{0};
  const auto tmp = cache_dir / (msh.filename().string() + ".tmp" + std::to_string(::getpid()) + "_" +
                                std::to_string(calls++));
  run_gmsh(geo, tmp, numbers);
  std::filesystem::rename(tmp, msh);
  std::error_code ec;
  std::filesystem::rename(tmp.string() + ".log", msh.string() + ".log", ec);
  return msh;
}

}  // namespace dela::fem
