#include "euler/distributed_output.hpp"

#include <algorithm>
#include <sstream>

#include "euler/euler_output.hpp"
#include "fem/simplex_vtu.hpp"
#include "parallel/collective.hpp"

namespace dela::euler {

namespace {

// The owned cells of the local mesh and their nodes, numbered in ascending local order.
fem::SimplexMesh owned_cells(const DistributedMesh& part, std::vector<int>& nodes) {
  const fem::SimplexMesh& l = part.local;
  const int k = l.nodes_per_cell();
  fem::SimplexMesh piece;
  piece.dim = l.dim;
  std::vector<int> renumber(l.num_nodes(), -1);
  std::vector<std::size_t> cells;
  for (std::size_t c = 0; c < l.num_cells(); ++c) {
    int lowest = l.dof[std::size_t(l.cell(c)[0])];
    for (int a = 1; a < k; ++a) {
      const int q = l.dof[std::size_t(l.cell(c)[a])];
      if (part.plan.global[std::size_t(q)] < part.plan.global[std::size_t(lowest)]) lowest = q;
    }
    if (lowest >= part.plan.n_owned) continue;  // another rank's cell
    cells.push_back(c);
    for (int a = 0; a < k; ++a) renumber[std::size_t(l.cell(c)[a])] = 0;
  }
  nodes.clear();
  for (std::size_t n = 0; n < renumber.size(); ++n)
    if (renumber[n] == 0) renumber[n] = int(nodes.size()), nodes.push_back(int(n));
  for (std::size_t c : cells)
    for (int a = 0; a < k; ++a) piece.cells.push_back(renumber[std::size_t(l.cell(c)[a])]);
  piece.x.resize(nodes.size() * std::size_t(l.dim));  // positions: set by the caller
  return piece;
}

std::string pvtu_text(const std::vector<fem::SimplexField>& fields, const std::string& stem,
                      int ranks) {
  std::ostringstream o;
  o << "<?xml version=\"1.0\"?>\n"
       "<VTKFile type=\"PUnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
       "<PUnstructuredGrid GhostLevel=\"0\">\n<PPointData>\n";
  for (const auto& f : fields)
    o << "<PDataArray type=\"Float64\" Name=\"" << f.name << "\" NumberOfComponents=\""
      << f.components << "\"/>\n";
  o << "</PPointData>\n<PPoints>\n<PDataArray type=\"Float64\" "
       "NumberOfComponents=\"3\"/>\n</PPoints>\n";
  for (int r = 0; r < ranks; ++r) o << "<Piece Source=\"" << stem << "_" << r << ".vtu\"/>\n";
  o << "</PUnstructuredGrid>\n</VTKFile>\n";
  return o.str();
}

}  // namespace

void write_flow_pieces(const DistributedEulerModel& m, double t, std::span<const double> y,
                       const OutputDir& out, const std::string& stem) {
  const auto& comm = m.comm();
  // Rank 0's staging folder, where every rank puts its piece.
  std::string folder =
      comm.rank() == 0 && out.enabled() ? out.file(stem + ".pvtu").parent_path().string() : "";
  int length = int(folder.size());
  MPI_Bcast(&length, 1, MPI_INT, 0, comm.comm());
  if (length == 0) return;
  folder.resize(std::size_t(length));
  MPI_Bcast(folder.data(), length, MPI_CHAR, 0, comm.comm());

  const auto yl = m.local_state(y);  // collective
  std::vector<double> x;
  std::vector<fem::SimplexField> fields;
  parallel::all_or_none(
      comm, [&] { fields = flow_fields(m.local(), t, yl, x); });  // collective (mass sweeps)
  parallel::all_or_none(comm, [&] {
    std::vector<int> nodes;
    fem::SimplexMesh piece = owned_cells(m.part(), nodes);
    const std::size_t d = std::size_t(piece.dim);
    for (std::size_t i = 0; i < nodes.size(); ++i)
      for (std::size_t r = 0; r < d; ++r) piece.x[i * d + r] = x[std::size_t(nodes[i]) * d + r];
    std::vector<fem::SimplexField> piece_fields = fields;
    for (std::size_t f = 0; f < fields.size(); ++f) {
      const auto c = std::size_t(fields[f].components);
      piece_fields[f].values.resize(nodes.size() * c);
      for (std::size_t i = 0; i < nodes.size(); ++i)
        for (std::size_t j = 0; j < c; ++j)
          piece_fields[f].values[i * c + j] = fields[f].values[std::size_t(nodes[i]) * c + j];
    }
    write_file_atomic(
        std::filesystem::path(folder) / (stem + "_" + std::to_string(comm.rank()) + ".vtu"),
        fem::simplex_vtu_text(piece, piece.x, piece_fields));
  });
  if (comm.rank() == 0) out.write(stem + ".pvtu", pvtu_text(fields, stem, comm.size()));
}

}  // namespace dela::euler
