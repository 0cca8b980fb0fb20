#include "gathered_system.h"

#include "../../common/input_error.h"

#include <mpi.h>

#include <algorithm>
#include <limits>
#include <string>

namespace pscreep::aggregate_dem
{
  namespace
  {
    /// Counts and offsets (in elements) of one contiguous share per rank. MPI counts them in
    /// int: a system beyond that is refused with what to change (collective).
    void shares(MPI_Comm comm, std::size_t mine, std::vector<int> &counts, std::vector<int> &offsets)
    {
      int size = 1;
      MPI_Comm_size(comm, &size);
      unsigned long long total = mine;
      MPI_Allreduce(MPI_IN_PLACE, &total, 1, MPI_UNSIGNED_LONG_LONG, MPI_SUM, comm);
      if (total > static_cast<unsigned long long>(std::numeric_limits<int>::max()))
        throw ConvergenceError("distributed equilibrium: the gathered Newton system (" + std::to_string(total) +
                               " bytes or values) exceeds what one MPI message holds; set 'Equilibrium/Distributed "
                               "linear solver = multigrid' for a pack this large");
      const int m = static_cast<int>(mine);
      counts.resize(size);
      offsets.assign(size, 0);
      MPI_Allgather(&m, 1, MPI_INT, counts.data(), 1, MPI_INT, comm);
      for (int r = 1; r < size; ++r) offsets[r] = offsets[r - 1] + counts[r - 1];
    }
  }  // namespace

  void GatheredNewtonSystem::assemble(const DistributedEnergy &energy,
                                      const std::vector<DistributedEnergy::HessianEntry> &owned, bool stress)
  {
    using Entry = DistributedEnergy::HessianEntry;
    const DistributedPack &pack = energy.pack();
    std::vector<int> counts, offsets;
    shares(pack.communicator(), owned.size() * sizeof(Entry), counts, offsets);
    std::vector<Entry> all((offsets.back() + counts.back()) / sizeof(Entry));
    MPI_Allgatherv(owned.data(), counts[pack.rank()], MPI_BYTE, all.data(), counts.data(), offsets.data(), MPI_BYTE,
                   pack.communicator());
    // Each entry comes from one rank only, so the matrix does not depend on the order of
    // arrival; sorted by column, then row, it fills the compressed columns directly.
    std::sort(all.begin(), all.end(), [](const Entry &a, const Entry &b) {
      return a.column != b.column ? a.column < b.column : a.row < b.row;
    });
    const unsigned int n = 3 * pack.n_global() + (stress ? 1 : 0);
    std::vector<int> outer(n + 1, 0), inner(all.size());
    std::vector<double> values(all.size());
    for (std::size_t k = 0; k < all.size(); ++k)
      {
        ++outer[all[k].column + 1];
        inner[k] = static_cast<int>(all[k].row);
        values[k] = all[k].value;
      }
    for (unsigned int c = 0; c < n; ++c) outer[c + 1] += outer[c];
    Eigen::SparseMatrix<double> H(n, n);
    H.makeCompressed();
    H.resizeNonZeros(static_cast<Eigen::Index>(all.size()));
    std::copy(outer.begin(), outer.end(), H.outerIndexPtr());
    std::copy(inner.begin(), inner.end(), H.innerIndexPtr());
    std::copy(values.begin(), values.end(), H.valuePtr());
    new_pattern_ = new_pattern_ || H_.rows() != H.rows() || H_.nonZeros() != H.nonZeros() ||
                   !std::equal(outer.begin(), outer.end(), H_.outerIndexPtr()) ||
                   !std::equal(inner.begin(), inner.end(), H_.innerIndexPtr());
    H_ = std::move(H);
  }

  void GatheredNewtonSystem::gather(const DistributedPack &pack, const Eigen::VectorXd &g, bool stress,
                                    Eigen::VectorXd &whole) const
  {
    std::vector<int> counts, offsets;
    shares(pack.communicator(), 3 * std::size_t(pack.n_owned()), counts, offsets);
    whole.resize(3 * pack.n_global() + (stress ? 1 : 0));
    MPI_Allgatherv(g.data(), counts[pack.rank()], MPI_DOUBLE, whole.data(), counts.data(), offsets.data(), MPI_DOUBLE,
                   pack.communicator());
    if (stress) whole[whole.size() - 1] = g[g.size() - 1];
  }

  double GatheredNewtonSystem::solve(const Eigen::VectorXd &g_whole, double stiffness_scale, Eigen::VectorXd &step,
                                     unsigned int &factorizations, unsigned int &linear_iterations)
  {
    const unsigned int n = H_.rows();
    if (!solver_ || solver_size_ != n)
      {
        solver_ = create_linear_solver(settings_, n);
        solver_size_ = n;
        new_pattern_ = true;
      }
    const double mu = shifted_newton_step(*solver_, H_, stiffness_scale, new_pattern_, last_shift_, g_whole, step,
                                          factorizations, linear_iterations);
    new_pattern_ = false;
    return mu;
  }
}  // namespace pscreep::aggregate_dem
