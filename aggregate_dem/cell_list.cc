#include "cell_list.h"

#include "parallel.h"

#include "../common/input_error.h"

#include <algorithm>
#include <cmath>

namespace pscreep::aggregate_dem
{
  void cells_around(int cx, int cy, int cz, const GridSize &m, bool periodic, std::vector<int> &out)
  {
    out.clear();
    auto range = [&](int c, int axis, int &lo, int &hi) {
      lo = periodic ? c - 1 : std::max(0, c - 1);
      hi = periodic ? c + 1 : std::min(m[axis] - 1, c + 1);
    };
    auto wrap = [&](int c, int axis) { return ((c % m[axis]) + m[axis]) % m[axis]; };
    int a0, a1, b0, b1, c0, c1;
    range(cx, 0, a0, a1);
    range(cy, 1, b0, b1);
    range(cz, 2, c0, c1);
    for (int a = a0; a <= a1; ++a)
      for (int b = b0; b <= b1; ++b)
        for (int c = c0; c <= c1; ++c) out.push_back((wrap(a, 0) * m[1] + wrap(b, 1)) * m[2] + wrap(c, 2));
    // With fewer than 3 cells per side some wrapped neighbours coincide.
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
  }

  CellList::CellList(const SpherePack &pack, double skin) : pack_(pack), skin_(skin)
  {
    const double width = 2. * pack.max_radius() + skin;
    if (pack.periodic() && pack.box.minCoeff() < 2. * width)
      throw InputError("the periodic cell (shortest side " + std::to_string(pack.box.minCoeff()) +
                       " m) is narrower than 2 (largest diameter + skin) = " + std::to_string(2. * width) +
                       " m: a pair could touch through two images; use more spheres or a smaller skin");
    for (int a = 0; a < 3; ++a)
      {
        m_[a] = std::clamp(static_cast<int>(pack.box[a] / width), 1, 1000);
        cell_[a] = pack.box[a] / m_[a];
      }
    const std::size_t n = pack.size(), n_cells = static_cast<std::size_t>(m_[0]) * m_[1] * m_[2];
    std::vector<unsigned int> cell(n);
    cell_start_.assign(n_cells + 1, 0);
    for (std::size_t i = 0; i < n; ++i)
      {
        const auto &x = pack.position[i];
        cell[i] = index(cell_of(x[0], 0), cell_of(x[1], 1), cell_of(x[2], 2));
        ++cell_start_[cell[i] + 1];
      }
    for (std::size_t c = 0; c < n_cells; ++c) cell_start_[c + 1] += cell_start_[c];
    sphere_in_cell_.resize(n);
    std::vector<unsigned int> fill(cell_start_.begin(), cell_start_.end() - 1);
    for (std::size_t i = 0; i < n; ++i) sphere_in_cell_[fill[cell[i]]++] = i;  // ascending i per cell
  }

  int CellList::cell_of(double x, int axis) const
  {
    const double L = pack_.box[axis];
    if (pack_.periodic()) x -= L * std::floor(x / L);
    return std::clamp(static_cast<int>(x / cell_[axis]), 0, m_[axis] - 1);
  }

  void CellList::partners(unsigned int i, std::vector<unsigned int> &partners) const
  {
    partners.clear();
    const auto &x = pack_.position[i];
    const int cx = cell_of(x[0], 0), cy = cell_of(x[1], 1), cz = cell_of(x[2], 2);
    auto visit = [&](int k) {
      for (unsigned int s = cell_start_[k]; s < cell_start_[k + 1]; ++s)
        {
          const unsigned int j = sphere_in_cell_[s];
          if (j <= i) continue;
          const double cutoff = pack_.radius[i] + pack_.radius[j] + skin_;
          if (pack_.separation(i, j).squaredNorm() < cutoff * cutoff) partners.push_back(j);
        }
    };
    if (!pack_.periodic())
      {
        for (int a = std::max(0, cx - 1); a <= std::min(m_[0] - 1, cx + 1); ++a)
          for (int b = std::max(0, cy - 1); b <= std::min(m_[1] - 1, cy + 1); ++b)
            for (int c = std::max(0, cz - 1); c <= std::min(m_[2] - 1, cz + 1); ++c) visit(index(a, b, c));
      }
    else
      {
        std::vector<int> around;
        cells_around(cx, cy, cz, m_, true, around);
        for (int k : around) visit(k);
      }
    std::sort(partners.begin(), partners.end());
  }

  std::vector<std::pair<unsigned int, unsigned int>> CellList::close_pairs() const
  {
    // Each chunk of spheres lists its pairs (i ascending, then j), in parallel; the chunks are
    // joined in order, so the list is sorted by (i, j) for any number of threads.
    const std::size_t n = pack_.size();
    std::vector<std::vector<std::pair<unsigned int, unsigned int>>> chunk(chunk_count(n, sphere_grain));
    parallel_chunks(n, sphere_grain, [&](std::size_t c, std::size_t begin, std::size_t end) {
      std::vector<unsigned int> j;
      for (std::size_t i = begin; i < end; ++i)
        {
          partners(i, j);
          for (unsigned int p : j) chunk[c].emplace_back(i, p);
        }
    });
    std::vector<std::pair<unsigned int, unsigned int>> pairs;
    for (const auto &c : chunk) pairs.insert(pairs.end(), c.begin(), c.end());
    return pairs;
  }
}  // namespace pscreep::aggregate_dem
