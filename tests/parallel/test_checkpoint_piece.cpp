// Per-rank checkpoint pieces (issue 15; core/transient.hpp checkpoint_piece, checkpoint_layout):
// plain code, tested in every build. The restarts themselves run under mpirun (mpi_restart.py).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "core/errors.hpp"
#include "core/transient.hpp"

namespace dela {
namespace {

// Two values; a distributed model if `ranks` > 0 (no communicator: nothing here integrates).
class PieceModel final : public Model {
 public:
  PieceModel(int rank, int ranks, std::string partition) : rank_(rank), ranks_(ranks), partition_(std::move(partition)) {
    layout_.add("u", 2);
  }
  std::optional<StateDistribution> distribution() const override {
    if (ranks_ == 0) return std::nullopt;
    StateDistribution d;
    d.global_size = 2 * ranks_;
    d.rank = rank_;
    d.ranks = ranks_;
    d.partition = partition_;
    return d;
  }
  const StateLayout& layout() const override { return layout_; }
  void initial_state(std::span<double> y0) const override { std::fill(y0.begin(), y0.end(), 0.0); }
  void rhs(double, std::span<const double>, std::span<double> f) override { std::fill(f.begin(), f.end(), 0.0); }

 private:
  int rank_, ranks_;
  std::string partition_;
  StateLayout layout_;
};

TEST(CheckpointPiece, NamesOnePieceOfEveryRankBesideTheCheckpoint) {
  EXPECT_EQ(checkpoint_piece("out/checkpoint.bin", 0, 1), std::filesystem::path("out/checkpoint.bin"));
  EXPECT_EQ(checkpoint_piece("out/checkpoint.bin", 0, 2), std::filesystem::path("out/checkpoint.rank0of2.bin"));
  EXPECT_EQ(checkpoint_piece("out/checkpoint.bin", 2, 3), std::filesystem::path("out/checkpoint.rank2of3.bin"));
  EXPECT_EQ(checkpoint_piece("out/checkpoint.bin", PieceModel(0, 0, "")), std::filesystem::path("out/checkpoint.bin"));
  EXPECT_EQ(checkpoint_piece("out/checkpoint.bin", PieceModel(1, 2, "p")),
            std::filesystem::path("out/checkpoint.rank1of2.bin"));
}

TEST(CheckpointPiece, LayoutOfASerialModelIsItsStateLayoutAlone) {
  const PieceModel serial(0, 0, "");
  EXPECT_EQ(checkpoint_layout(serial), serial.layout().describe());
  const PieceModel part(1, 2, "partition rank 1 of 2, 2 of 4 dofs owned, fnv1a 00000000000000ab");
  EXPECT_EQ(checkpoint_layout(part), part.layout().describe() + "partition rank 1 of 2, 2 of 4 dofs owned, fnv1a 00000000000000ab\n");
}

TEST(CheckpointPiece, APieceRestartsOnlyOntoItsOwnPartition) {
  const PieceModel mine(0, 2, "partition rank 0 of 2, 2 of 4 dofs owned, fnv1a 0000000000000001");
  const PieceModel other(0, 2, "partition rank 0 of 2, 2 of 4 dofs owned, fnv1a 0000000000000002");
  const auto file = std::filesystem::temp_directory_path() / ("dela_piece_" + std::to_string(::getpid()) + ".bin");
  Checkpoint c;
  c.y = {1.0, 2.0};
  c.layout = checkpoint_layout(mine);
  c.save(file);
  EXPECT_EQ(Checkpoint::load(file, mine).y, c.y);
  try {
    (void)Checkpoint::load(file, other);
    ADD_FAILURE() << "accepted a piece of another partition";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("of another partition"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("fnv1a 0000000000000001' there"), std::string::npos) << e.what();
  }
  // A serial model refuses the piece too (its layout has no partition line).
  EXPECT_THROW((void)Checkpoint::load(file, PieceModel(0, 0, "")), InputError);
  std::filesystem::remove(file);
}

}  // namespace
}  // namespace dela
