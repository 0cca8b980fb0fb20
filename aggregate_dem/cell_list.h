// O(n) neighbour search: spheres binned into cells of at least one largest diameter
// plus the skin, so every pair closer than r_i + r_j + skin lies in neighbouring cells (in a
// periodic cell, through the faces, the centres binned by their wrapped coordinates).
#pragma once

#include "sphere_pack.h"

#include <array>
#include <utility>
#include <vector>

namespace pscreep::aggregate_dem
{
  /// Cells per axis of a grid (index (a m_y + b) m_z + c of cell (a, b, c)).
  using GridSize = std::array<int, 3>;
  /// The cells around cell (cx, cy, cz) of a grid of size m, itself included, each once, into
  /// `out` (ascending): clamped at the faces of a box, wrapped through those of a periodic cell.
  void cells_around(int cx, int cy, int cz, const GridSize &m, bool periodic, std::vector<int> &out);

  class CellList
  {
  public:
    /// Bins the spheres of `pack` (with walls, centres slightly outside [0, L] go to the border
    /// cells). InputError for a periodic cell narrower than two cutoffs: a pair could then
    /// touch through two images.
    CellList(const SpherePack &pack, double skin);
    /// Every pair (i < j) with |x_i - x_j| < r_i + r_j + skin, sorted by (i, j): a
    /// deterministic order for bitwise reproducible assembly.
    std::vector<std::pair<unsigned int, unsigned int>> close_pairs() const;
    /// The partners j > i of sphere i among the close pairs, ascending, into `j` (thread-safe).
    void partners(unsigned int i, std::vector<unsigned int> &j) const;

  private:
    const SpherePack &pack_;
    double skin_;
    Eigen::Vector3d cell_;                                   // cell lengths, m
    GridSize m_;                                             // cells per axis
    std::vector<unsigned int> cell_start_, sphere_in_cell_;  // counting-sort bins
    int cell_of(double x, int axis) const;
    int index(int a, int b, int c) const { return (a * m_[1] + b) * m_[2] + c; }
  };
}  // namespace pscreep::aggregate_dem
