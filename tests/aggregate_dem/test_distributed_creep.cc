// The 3-D creep of a small prepared pack with its equilibria spread over MPI ranks
// (DistributedEquilibrium), run with two ranks, against the same creep on one rank and with
// the one-process solver (QuasiStaticEquilibrium). Over the ranks FIRE's sums and Newton's
// gathered solves do not depend on the number of ranks, so 1 and 2 ranks take the same steps
// to the same bits. The one-process solver stops its chord steps at another point inside the
// force tolerance (1e-9 N here): times, strains, porosities and mean forces to 1e-6 of their
// range (seen: 3e-8). Checkpoints: a run resumed on the same ranks or on another number of
// ranks is bitwise the uninterrupted one.
#include "prepared_test_pack.h"

#include "../../aggregate_dem/aggregate_creep.h"
#include "../../laws/eq7_rate_law.h"
#include "../../aggregate_dem/distributed/distributed_equilibrium.h"
#include "../../common/material.h"

#include <deal.II/base/mpi.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace
{
  using namespace pscreep;
  using namespace pscreep::laws;
  using namespace pscreep::aggregate_dem;

  const pscreep_test::PreparedTestPack &prepared()
  {
    static const pscreep_test::PreparedTestPack p(60, 5);
    return p;
  }

  EquilibriumParameters tight_settings()
  {
    EquilibriumParameters s;
    s.force_tolerance = 1e-9;  // N
    return s;
  }

  CreepParameters creep_settings(unsigned long steps)
  {
    CreepParameters s;
    s.max_steps = steps;
    s.report_strains = {0.002};
    s.report_porosities = {};
    return s;
  }

  std::unique_ptr<CreepEquilibrium> solver(MPI_Comm comm)
  {
    if (comm == MPI_COMM_NULL) return std::make_unique<QuasiStaticEquilibrium>(prepared().law, tight_settings());
    return std::make_unique<DistributedEquilibrium>(comm, prepared().law, tight_settings());
  }

  const RateLaw &eq7()
  {
    static const Eq7RateLaw law;
    return law;
  }

  /// A creep of `steps` accepted steps with the solver of `comm` (MPI_COMM_NULL: one process),
  /// from the prepared pack or from `resume`; writes `checkpoint` (on rank 0) if not empty.
  std::unique_ptr<AggregateCreep> creep(MPI_Comm comm, unsigned long steps, const std::string &resume = "",
                                        const std::string &checkpoint = "", unsigned int checkpoint_interval = 0)
  {
    CreepParameters s = creep_settings(steps);
    s.checkpoint_interval = checkpoint_interval;
    auto c = std::make_unique<AggregateCreep>(prepared().pack, prepared().memory, prepared().law, solver(comm), eq7(),
                                              Material().kinetics(873., 1.), s);
    if (resume.empty()) c->setup();
    else c->restore(resume);
    const bool writer = dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;
    c->run(writer ? checkpoint : "", nullptr, [](const std::string &) {});
    return c;
  }

  double relative(double a, double b) { return std::abs(a - b) / std::max(std::abs(b), 1e-300); }

  /// The two runs took the same steps, and their time series agree to `tolerance` relative.
  void expect_same_run(const AggregateCreep &a, const AggregateCreep &b, double tolerance)
  {
    ASSERT_EQ(a.series().size(), b.series().size());
    EXPECT_EQ(a.summary()["rejected_steps"], b.summary()["rejected_steps"]);
    EXPECT_EQ(a.memory().size(), b.memory().size());
    for (const char *column : {"time", "strain", "porosity", "box_z", "N_mean"})
      {
        // Relative to the column's last value: the strain starts at 0.
        const auto &x = a.series().columns.at(column), &y = b.series().columns.at(column);
        double largest = 0.;
        for (std::size_t k = 1; k < x.size(); ++k) largest = std::max(largest, std::abs(x[k] - y[k]));
        largest /= std::abs(y.back());
        EXPECT_LE(largest, tolerance) << column;
      }
    const auto ta = a.summary()["time_at_strain"]["0.002"], tb = b.summary()["time_at_strain"]["0.002"];
    ASSERT_FALSE(ta.is_null());
    EXPECT_LE(relative(ta.get<double>(), tb.get<double>()), tolerance);
  }
}  // namespace

/// The reference run, 8 steps on all ranks, shared by the tests (released before MPI ends:
/// its solver holds communicators).
class DistributedCreep : public ::testing::Test
{
protected:
  static void SetUpTestSuite() { reference_ = creep(MPI_COMM_WORLD, 8); }
  static void TearDownTestSuite() { reference_.reset(); }
  static const AggregateCreep &on_all_ranks() { return *reference_; }

private:
  static std::unique_ptr<AggregateCreep> reference_;
};
std::unique_ptr<AggregateCreep> DistributedCreep::reference_;

TEST_F(DistributedCreep, TwoRanksCreepAsOneRankAndAsOneProcess)
{
  const AggregateCreep &two = on_all_ranks();
  EXPECT_EQ(two.summary()["steps"], 8);
  EXPECT_GT(two.series().last("strain"), 0.002);
  EXPECT_GT(two.summary()["stages_converged_by_newton"].get<long>(), 0);
  expect_same_run(two, *creep(MPI_COMM_SELF, 8), 0.);  // bitwise
  expect_same_run(two, *creep(MPI_COMM_NULL, 8), 1e-6);
}

TEST_F(DistributedCreep, CheckpointsMoveBetweenRankCounts)
{
  const std::string on_two = "distributed_creep_two.h5", on_one = "distributed_creep_one.h5";
  // Checkpoints at step 4 (rank 0 writes; every rank reads the same file).
  creep(MPI_COMM_WORLD, 4, "", on_two, 4);
  creep(MPI_COMM_SELF, 4, "", on_one, 4);
  MPI_Barrier(MPI_COMM_WORLD);
  const auto resumed = creep(MPI_COMM_WORLD, 8, on_two);
  expect_same_run(*resumed, on_all_ranks(), 0.);  // bitwise
  // The work counters continue across the restart (and those of another solver start at 0).
  EXPECT_EQ(resumed->summary()["newton_iterations"], on_all_ranks().summary()["newton_iterations"]);
  expect_same_run(*creep(MPI_COMM_SELF, 8, on_two), on_all_ranks(), 0.);
  expect_same_run(*creep(MPI_COMM_WORLD, 8, on_one), on_all_ranks(), 0.);
  MPI_Barrier(MPI_COMM_WORLD);
  if (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
    for (const std::string &f : {on_two, on_one}) std::remove(f.c_str());
}

#include "../mpi_test_main.h"
