#include "cell_list.h"

#include <algorithm>

namespace pscreep
{
  CellList::CellList(const SpherePack &pack, double skin) : pack_(pack), skin_(skin)
  {
    const double width = 2. * pack.max_radius() + skin;
    m_ = std::clamp(static_cast<int>(pack.box_side / width), 1, 1000);
    cell_ = pack.box_side / m_;
    const std::size_t n = pack.size(), n_cells = static_cast<std::size_t>(m_) * m_ * m_;
    std::vector<unsigned int> cell(n);
    cell_start_.assign(n_cells + 1, 0);
    for (std::size_t i = 0; i < n; ++i)
      {
        const auto &x = pack.position[i];
        cell[i] = (cell_of(x[0]) * m_ + cell_of(x[1])) * m_ + cell_of(x[2]);
        ++cell_start_[cell[i] + 1];
      }
    for (std::size_t c = 0; c < n_cells; ++c) cell_start_[c + 1] += cell_start_[c];
    sphere_in_cell_.resize(n);
    std::vector<unsigned int> fill(cell_start_.begin(), cell_start_.end() - 1);
    for (std::size_t i = 0; i < n; ++i) sphere_in_cell_[fill[cell[i]]++] = i;  // ascending i per cell
  }

  int CellList::cell_of(double x) const
  {
    return std::clamp(static_cast<int>(x / cell_), 0, m_ - 1);
  }

  std::vector<std::pair<unsigned int, unsigned int>> CellList::close_pairs() const
  {
    std::vector<std::pair<unsigned int, unsigned int>> pairs;
    const std::size_t n = pack_.size();
    for (std::size_t i = 0; i < n; ++i)
      {
        const auto &x = pack_.position[i];
        const int cx = cell_of(x[0]), cy = cell_of(x[1]), cz = cell_of(x[2]);
        for (int a = std::max(0, cx - 1); a <= std::min(m_ - 1, cx + 1); ++a)
          for (int b = std::max(0, cy - 1); b <= std::min(m_ - 1, cy + 1); ++b)
            for (int c = std::max(0, cz - 1); c <= std::min(m_ - 1, cz + 1); ++c)
              {
                const int k = (a * m_ + b) * m_ + c;
                for (unsigned int s = cell_start_[k]; s < cell_start_[k + 1]; ++s)
                  {
                    const unsigned int j = sphere_in_cell_[s];
                    if (j <= i) continue;
                    const double cutoff = pack_.radius[i] + pack_.radius[j] + skin_;
                    if ((pack_.position[j] - x).squaredNorm() < cutoff * cutoff)
                      pairs.emplace_back(i, j);
                  }
              }
      }
    std::sort(pairs.begin(), pairs.end());
    return pairs;
  }
}  // namespace pscreep
