#include "distributed_pack.h"

#include "../../common/input_error.h"

#include <algorithm>
#include <limits>
#include <map>
#include <numeric>

namespace pscreep::aggregate_dem
{
  namespace
  {
    /// First global index of rank r's slab: nearly equal counts, in whole blocks.
    unsigned int slab_begin(unsigned int n, unsigned int r, unsigned int n_ranks)
    {
      const unsigned long long block = DistributedPack::block_size(n), blocks = (n + block - 1) / block;
      return static_cast<unsigned int>(std::min<unsigned long long>(n, blocks * r / n_ranks * block));
    }
  }  // namespace

  unsigned int DistributedPack::block_size(unsigned int n)
  {
    unsigned int b = 8;
    while (b < 4096 && static_cast<unsigned long long>(b) * 4096 < n) b *= 2;
    return b;
  }

  DistributedPack::DistributedPack(MPI_Comm comm, const SpherePack &pack, const ContactMemoryMap &memory, double skin)
      : comm_(comm), rank_(dealii::Utilities::MPI::this_mpi_process(comm)),
        n_ranks_(dealii::Utilities::MPI::n_mpi_processes(comm)), n_global_(pack.size()),
        block_(block_size(pack.size())), skin_(skin), r_min_(pack.min_radius()), r_max_(pack.max_radius()),
        r_mean_(pack.mean_radius()), geometry_(&memory.flat_geometry()), n_input_(pack.size())
  {
    // Numbering along x, ties by input index: the same on every rank.
    original_.resize(n_global_);
    std::iota(original_.begin(), original_.end(), 0u);
    std::stable_sort(original_.begin(), original_.end(),
                     [&](unsigned int a, unsigned int b) { return pack.position[a].x() < pack.position[b].x(); });
    first_ = slab_begin(n_global_, rank_, n_ranks_);
    n_owned_ = slab_begin(n_global_, rank_ + 1, n_ranks_) - first_;
    std::vector<unsigned int> global_of_input(n_global_);
    for (unsigned int g = 0; g < n_global_; ++g) global_of_input[original_[g]] = g;
    auto mine = [&](unsigned int input) { return global_of_input[input] - first_ < n_owned_; };

    local_.box = pack.box;
    local_.boundary = pack.boundary;
    for (unsigned int k = 0; k < n_owned_; ++k)
      {
        const unsigned int input = original_[first_ + k];
        owned_original_.push_back(input);
        local_.radius.push_back(pack.radius[input]);
        local_.position.push_back(pack.position[input]);
      }
    for (const auto &[key, m] : memory.entries())
      {
        const unsigned int i = ContactMemoryMap::first(key), j = ContactMemoryMap::second(key);
        if (mine(i) || (j < n_input_ && mine(j))) owned_memories_.emplace_back(key, m);
      }
    block_counts_.resize(n_ranks_);
    block_offsets_.assign(n_ranks_, 0);
    for (unsigned int r = 0; r < n_ranks_; ++r)
      block_counts_[r] =
        (slab_begin(n_global_, r + 1, n_ranks_) - slab_begin(n_global_, r, n_ranks_) + block_ - 1) / block_;
    for (unsigned int r = 1; r < n_ranks_; ++r) block_offsets_[r] = block_offsets_[r - 1] + block_counts_[r - 1];
    owned_dofs_.set_size(3ull * n_global_);
    owned_dofs_.add_range(3ull * first_, 3ull * (first_ + n_owned_));
    owned_dofs_.compress();
    select_ghosts();
  }

  void DistributedPack::select_ghosts()
  {
    double lo = std::numeric_limits<double>::max(), hi = -lo;
    for (unsigned int i = 0; i < n_owned_; ++i)
      {
        lo = std::min(lo, local_.position[i].x());
        hi = std::max(hi, local_.position[i].x());
      }
    const auto extents = dealii::Utilities::MPI::all_gather(comm_, std::make_pair(lo, hi));
    // A pair can enter the neighbour list if its centres are closer than r_i + r_j + skin.
    // In a periodic cell also through the x faces: the slabs at both ends are neighbours.
    const double reach = 2. * r_max_ + skin_, L = local_.box[0];  // the slabs' axis x
    auto near = [&](double x, unsigned int q) {
      return x >= extents[q].first - reach && x <= extents[q].second + reach;
    };
    std::map<unsigned int, std::vector<Ghost>> send;
    for (unsigned int q = 0; q < n_ranks_; ++q)
      {
        if (q == rank_) continue;
        for (unsigned int i = 0; i < n_owned_; ++i)
          {
            const Eigen::Vector3d &x = local_.position[i];
            if (near(x.x(), q) || (local_.periodic() && (near(x.x() - L, q) || near(x.x() + L, q))))
              send[q].push_back({first_ + i, owned_original_[i], local_.radius[i], x.x(), x.y(), x.z()});
          }
      }
    std::vector<Ghost> ghosts;
    for (auto &[q, list] : dealii::Utilities::MPI::some_to_some(comm_, send))
      ghosts.insert(ghosts.end(), list.begin(), list.end());
    std::sort(ghosts.begin(), ghosts.end(), [](const Ghost &a, const Ghost &b) { return a.global < b.global; });
    ++communication_.ghost_selections;
    communication_.ghosts_selected += ghosts.size();
    build_local(ghosts);
    build_exchange();
  }

  void DistributedPack::build_local(const std::vector<Ghost> &ghosts)
  {
    local_.radius.resize(n_owned_);
    local_.position.resize(n_owned_);
    global_.resize(n_owned_);
    std::iota(global_.begin(), global_.end(), first_);
    // (input index, local index) of every local sphere, sorted: a contiguous search table,
    // rebuilt at every choice of the ghosts (the hot path of a rearranging pack).
    std::vector<std::pair<unsigned int, unsigned int>> local_of_input;
    local_of_input.reserve(n_owned_ + ghosts.size());
    for (unsigned int i = 0; i < n_owned_; ++i) local_of_input.emplace_back(owned_original_[i], i);
    for (const Ghost &g : ghosts)
      {
        local_of_input.emplace_back(g.original, local_.size());
        global_.push_back(g.global);
        local_.radius.push_back(g.radius);
        local_.position.emplace_back(g.x, g.y, g.z);
      }
    std::sort(local_of_input.begin(), local_of_input.end());
    constexpr unsigned int absent = std::numeric_limits<unsigned int>::max();
    auto local_index = [&](unsigned int input) {
      const auto it = std::lower_bound(local_of_input.begin(), local_of_input.end(), std::make_pair(input, 0u));
      return it != local_of_input.end() && it->first == input ? it->second : absent;
    };
    const unsigned int n_local = local_.size();
    std::vector<std::pair<std::uint64_t, unsigned int>> order;  // (local key, owned memory)
    order.reserve(owned_memories_.size());
    for (unsigned int k = 0; k < owned_memories_.size(); ++k)
      {
        const std::uint64_t key = owned_memories_[k].first;
        const unsigned int i = ContactMemoryMap::first(key), j = ContactMemoryMap::second(key);
        unsigned int a = local_index(i), b;
        if (a == absent) continue;  // a pair of a ghost that is out of reach now
        if (j >= n_input_) b = n_local + (j - n_input_);
        else
          {
            b = local_index(j);
            if (b == absent) continue;
            if (a > b) std::swap(a, b);
          }
        order.emplace_back(ContactMemoryMap::key(a, b), k);
      }
    std::sort(order.begin(), order.end());
    // As computed from the input's orientation of the pair: the cap formulas are not bitwise
    // symmetric in the two radii, and every rank must see the same flats.
    std::vector<std::pair<std::uint64_t, ContactMemory>> entries;
    entries.reserve(order.size());
    for (const auto &[key, k] : order) entries.emplace_back(key, owned_memories_[k].second);
    local_memory_ = ContactMemoryMap(n_local, *geometry_);
    local_memory_.insert_sorted(entries);
  }

  void DistributedPack::build_exchange()
  {
    dealii::IndexSet ghost_dofs(3ull * n_global_);
    for (unsigned int i = n_owned_; i < local_.size(); ++i)
      ghost_dofs.add_range(3ull * global_[i], 3ull * global_[i] + 3);
    ghost_dofs.compress();
    exchange_.reinit(owned_dofs_, ghost_dofs, comm_);
  }

  void DistributedPack::update_ghosts()
  {
    exchange_.zero_out_ghost_values();
    for (unsigned int i = 0; i < n_owned_; ++i)
      for (unsigned int c = 0; c < 3; ++c) exchange_.local_element(3 * i + c) = local_.position[i][c];
    exchange_.update_ghost_values();
    ++communication_.ghost_updates;
    communication_.ghost_values += 3ul * (local_.size() - n_owned_);
    // Ghost entries follow the owned ones in the order of the ghost index set (global order).
    for (unsigned int i = n_owned_; i < local_.size(); ++i)
      for (unsigned int c = 0; c < 3; ++c) local_.position[i][c] = exchange_.local_element(3 * i + c);
  }

  double DistributedPack::sum(double local) const
  {
    std::vector<double> all(n_ranks_);
    ++communication_.reductions;
    MPI_Allgather(&local, 1, MPI_DOUBLE, all.data(), 1, MPI_DOUBLE, comm_);
    double s = 0.;
    for (double a : all) s += a;
    return s;
  }

  double DistributedPack::sum_over_spheres(const std::vector<double> &terms) const
  {
    // first_ is a multiple of the block, so this rank's blocks are whole blocks of the global
    // numbering (the last one of the pack may be short).
    std::vector<double> mine((n_owned_ + block_ - 1) / block_, 0.);
    for (unsigned int i = 0; i < n_owned_; ++i) mine[i / block_] += terms[i];
    std::vector<double> all(block_offsets_.back() + block_counts_.back());
    ++communication_.block_gathers;
    communication_.block_values += all.size();
    MPI_Allgatherv(mine.data(), mine.size(), MPI_DOUBLE, all.data(), block_counts_.data(), block_offsets_.data(),
                   MPI_DOUBLE, comm_);
    double s = 0.;
    for (double b : all) s += b;
    return s;
  }

  DistributedPack::Communication &DistributedPack::Communication::operator+=(const Communication &o)
  {
    ghost_updates += o.ghost_updates;
    ghost_values += o.ghost_values;
    reductions += o.reductions;
    block_gathers += o.block_gathers;
    block_values += o.block_values;
    ghost_selections += o.ghost_selections;
    ghosts_selected += o.ghosts_selected;
    return *this;
  }

  void DistributedPack::gather(SpherePack &pack) const
  {
    std::vector<double> mine;
    mine.reserve(3 * n_owned_);
    for (unsigned int i = 0; i < n_owned_; ++i)
      mine.insert(mine.end(), local_.position[i].data(), local_.position[i].data() + 3);
    const auto all = dealii::Utilities::MPI::all_gather(comm_, mine);
    pack.position.resize(n_global_);
    for (unsigned int r = 0; r < n_ranks_; ++r)
      {
        const unsigned int begin = slab_begin(n_global_, r, n_ranks_);
        for (std::size_t k = 0; 3 * k < all[r].size(); ++k)
          pack.position[original_[begin + k]] = Eigen::Vector3d(all[r][3 * k], all[r][3 * k + 1], all[r][3 * k + 2]);
      }
    pack.box = local_.box;
  }
}  // namespace pscreep::aggregate_dem
