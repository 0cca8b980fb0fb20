// One sphere pack spread over the MPI ranks of a communicator (docs/distributed.md).
//
// Ownership: the spheres are numbered along x (ties by their index in the pack) and cut into
// P slabs of nearly equal count, each a whole number of blocks of `block` spheres; rank r owns
// the contiguous range [first, first + n_owned) of that numbering, its "global index".
// Sums over the pack are taken block by block in global order (sum_over_spheres), so they are
// bitwise the same for any number of ranks. Each rank keeps a local pack: its owned spheres first (local
// index = global - first), then ghost copies of the other ranks' spheres within the contact
// reach of its own (2 r_max + the neighbour skin, along x), ordered by global index. Ghost
// positions follow their owners through deal.II's ghosted distributed vector; the ghost set
// itself is chosen again (Utilities::MPI::some_to_some) whenever the neighbour list is rebuilt.
// The contact memories of every local pair and wall are copied to the local memory map.
#pragma once

#include "../contacts.h"

#include <deal.II/base/index_set.h>
#include <deal.II/base/mpi.h>
#include <deal.II/lac/la_parallel_vector.h>

#include <vector>

namespace pscreep::aggregate_dem
{
  class DistributedPack
  {
  public:
    /// Partitions `pack` (the same on every rank) with its memories; `skin` in m.
    DistributedPack(MPI_Comm comm, const SpherePack &pack, const ContactMemoryMap &memory, double skin);

    MPI_Comm communicator() const { return comm_; }
    unsigned int rank() const { return rank_; }
    unsigned int n_ranks() const { return n_ranks_; }
    unsigned int n_global() const { return n_global_; }
    unsigned int n_owned() const { return n_owned_; }
    unsigned int first_owned() const { return first_; }
    unsigned int n_ghosts() const { return local_.size() - n_owned_; }
    /// Global index of local sphere i (owned or ghost).
    unsigned int global_index(unsigned int i) const { return global_[i]; }
    bool owned(unsigned int i) const { return i < n_owned_; }

    /// Owned spheres and ghosts, with the box; the owned positions are this rank's to move.
    SpherePack &local() { return local_; }
    const SpherePack &local() const { return local_; }
    const ContactMemoryMap &memory() const { return local_memory_; }

    /// Copies the owned positions and the box side to the ghosts on every rank (collective).
    void update_ghosts();
    /// Chooses the ghosts again at the present positions and rebuilds the local pack and
    /// memories (collective).
    void select_ghosts();
    /// The whole pack on every rank, at the present positions (collective).
    void gather(SpherePack &pack) const;

    /// Spheres per block of the global numbering (slabs are whole blocks): a power of two
    /// between 8 and 4096 that depends on n alone, so that a sum gathers at most ~4096 numbers.
    static unsigned int block_size(unsigned int n);
    unsigned int block() const { return block_; }
    /// The sum over all spheres of terms[i] (one per owned sphere, in owned order): each block
    /// summed in order, the block sums in block order, on every rank. Bitwise the same number
    /// on every rank and for any number of ranks (collective).
    double sum_over_spheres(const std::vector<double> &terms) const;
    /// Global sum of one number per rank, added in rank order (collective). Not independent of
    /// the number of ranks: for counts and diagnostics.
    double sum(double local) const;
    /// Global maximum (collective).
    double max(double local) const
    {
      ++communication_.reductions;
      return dealii::Utilities::MPI::max(local, comm_);
    }

    /// What this rank sent and received since construction (docs/distributed_scaling.md, "Communication").
    struct Communication
    {
      unsigned long ghost_updates = 0;     // ghost exchanges (one per energy evaluation)
      unsigned long ghost_values = 0;      // doubles received by them
      unsigned long reductions = 0;        // sums and maxima of one number per rank
      unsigned long block_gathers = 0;     // sums over the spheres (MPI_Allgatherv of the block sums)
      unsigned long block_values = 0;      // doubles received by them
      unsigned long ghost_selections = 0;  // choices of the ghosts (some_to_some)
      unsigned long ghosts_selected = 0;   // ghosts received by them
      Communication &operator+=(const Communication &o);
    };
    const Communication &communication() const { return communication_; }
    /// Owned degrees of freedom (3 per sphere, global numbering 3 g + c).
    const dealii::IndexSet &owned_dofs() const { return owned_dofs_; }
    double min_radius() const { return r_min_; }
    double max_radius() const { return r_max_; }
    double mean_radius() const { return r_mean_; }

  private:
    MPI_Comm comm_;
    unsigned int rank_, n_ranks_, n_global_, block_, first_ = 0, n_owned_ = 0;
    double skin_, r_min_, r_max_, r_mean_;
    SpherePack local_;
    ContactMemoryMap local_memory_;
    std::vector<unsigned int> global_;          // local index -> global index
    std::vector<unsigned int> original_;        // global index -> index in the input pack
    std::vector<unsigned int> owned_original_;  // owned local index -> index in the input pack
    // The memories of the owned spheres' contacts (pairs and walls), keyed by input indices,
    // kept to build the local map after each selection. A pair of two ghosts gets none: it only
    // enters ghost rows, which this rank never uses.
    std::vector<std::pair<std::uint64_t, ContactMemory>> owned_memories_;
    const FlatGeometry *geometry_;
    unsigned int n_input_;
    std::vector<int> block_counts_, block_offsets_;  // blocks of each rank, and where they start
    dealii::IndexSet owned_dofs_;
    dealii::LinearAlgebra::distributed::Vector<double> exchange_;
    mutable Communication communication_;

    struct Ghost
    {
      unsigned int global = 0, original = 0;
      double radius = 0., x = 0., y = 0., z = 0.;
      template <class Archive>
      void serialize(Archive &ar, const unsigned int)
      {
        ar &global &original &radius &x &y &z;
      }
    };
    void build_local(const std::vector<Ghost> &ghosts);
    void build_exchange();
  };
}  // namespace pscreep::aggregate_dem
