#include "mirror_tiling.h"

#include "../common/input_error.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace pscreep::aggregate_dem
{
  namespace
  {
    using Copy = std::array<unsigned int, 3>;  // (m_x, m_y, m_z)

    /// The face of the tiling (0..k along the wall's axis) on which wall w of copy m lies:
    /// a mirrored copy has its lower and upper walls swapped.
    unsigned int face_of_wall(const Copy &m, unsigned int w)
    {
      const unsigned int axis = w / 2;
      const bool upper = w % 2 == 1, mirrored = m[axis] % 2 == 1;
      return m[axis] + (upper != mirrored ? 1 : 0);
    }

    /// The copies of the tiling, x fastest (the order of mirror_tiling_index).
    std::vector<Copy> copies(unsigned int k)
    {
      std::vector<Copy> c;
      for (unsigned int mz = 0; mz < k; ++mz)
        for (unsigned int my = 0; my < k; ++my)
          for (unsigned int mx = 0; mx < k; ++mx) c.push_back(Copy{{mx, my, mz}});
      return c;
    }

    /// Centre distance of (i, j), or centre-to-wall distance for j >= n (as evaluate_contact).
    double contact_distance(const SpherePack &pack, unsigned int i, unsigned int j)
    {
      const unsigned int n = pack.size();
      return j >= n ? wall_distance(pack, i, j - n, nullptr) : pack.separation(i, j).norm();
    }

    void place_spheres(const SpherePack &pack, unsigned int k, SpherePack &tiled)
    {
      const unsigned int n = pack.size();
      tiled = SpherePack();
      tiled.box = k * pack.box;
      tiled.boundary = pack.boundary;
      tiled.radius.resize(std::size_t(k) * k * k * n);
      tiled.position.resize(tiled.radius.size());
      for (const Copy &m : copies(k))
        for (unsigned int i = 0; i < n; ++i)
          {
            const unsigned int t = mirror_tiling_index(n, k, m[0], m[1], m[2], i);
            tiled.radius[t] = pack.radius[i];
            for (unsigned int a = 0; a < 3; ++a)
              {
                const double x = pack.position[i][a], L = pack.box[a];
                const bool mirrored = !pack.periodic() && m[a] % 2 == 1;  // periodic: translated copies
                tiled.position[t][a] = m[a] * L + (mirrored ? L - x : x);
              }
          }
    }
  }  // namespace

  MirrorTilingReport mirror_tiling(const SpherePack &pack, const ContactMemoryMap &memory, unsigned int k,
                                   SpherePack &tiled, ContactMemoryMap &tiled_memory)
  {
    const unsigned int n = pack.size();
    if (k < 1) throw InputError("mirror tiling: the copies per axis must be >= 1 (got " + std::to_string(k) + ")");
    if (double(k) * k * k * n + n_walls > double(UINT32_MAX))
      throw InputError("mirror tiling: " + std::to_string(k) + "^3 copies of " + std::to_string(n) +
                       " spheres do not fit the 32-bit sphere indices of the contact keys");
    if (memory.size() == 0) throw InputError("mirror tiling: the pack has no contact memories (not a prepared pack)");
    place_spheres(pack, k, tiled);
    const unsigned int N = tiled.size();
    tiled_memory = ContactMemoryMap(N, memory.flat_geometry());
    MirrorTilingReport report;
    report.copies_per_axis = k;
    std::vector<std::pair<std::uint64_t, double>> dissolved;  // Delta u by key
    // (a, b) of the tiling takes the memory of (i, j), lengths along the normal times f (1, or 2
    // for a mirror pair). h0 is set from the tiled distance and the original gap h0 - distance,
    // so that the approach is exactly f times the original's: the rounding of the shifted
    // centres (~1e-19 m) does not load a contact that touched at zero force.
    auto remember = [&](unsigned int a, unsigned int b, unsigned int i, unsigned int j, const ContactMemory &m,
                        double f) {
      const double h0 = contact_distance(tiled, a, b) + f * (m.h0_reference - contact_distance(pack, i, j));
      tiled_memory.remember(tiled, a, b, m.a0_reference, h0);
      dissolved.emplace_back(ContactMemoryMap::key(a, b), f * m.dissolved);
    };
    for (const Copy &m : copies(k))
      for (const auto &[key, mem] : memory.entries())
        {
          const unsigned int i = ContactMemoryMap::first(key), j = ContactMemoryMap::second(key);
          const unsigned int a = mirror_tiling_index(n, k, m[0], m[1], m[2], i);
          if (pack.periodic())
            {
              // The pair through image shift s: j of the copy m + s (modulo k).
              const Eigen::Vector3d s = pack.image_shift(i, j);
              Copy p;
              for (unsigned int c = 0; c < 3; ++c) p[c] = (m[c] + k + static_cast<int>(s[c])) % k;
              const unsigned int b = mirror_tiling_index(n, k, p[0], p[1], p[2], j);
              if (a < b) remember(a, b, i, j, mem, 1.);
              else remember(b, a, i, j, mem, 1.);
              continue;
            }
          if (!memory.is_wall(j))
            {
              remember(a, mirror_tiling_index(n, k, m[0], m[1], m[2], j), i, j, mem, 1.);
              continue;
            }
          const unsigned int w = j - n, axis = w / 2, f = face_of_wall(m, w);
          if (f == 0 || f == k)  // an outer face: still a wall contact
            {
              remember(a, N + 2 * axis + (f == k ? 1 : 0), i, j, mem, 1.);
              continue;
            }
          // An interior face: the contact of sphere i with its mirror image in the next copy,
          // at twice the centre-to-wall distance (h0 and Delta u of the pair: both grains).
          Copy p = m;
          p[axis] = f == m[axis] ? m[axis] - 1 : m[axis] + 1;
          const unsigned int b = mirror_tiling_index(n, k, p[0], p[1], p[2], i);
          if (a < b)  // once per pair
            {
              remember(a, b, i, j, mem, 2.);
              ++report.interior_wall_memories;
            }
        }
    std::sort(dissolved.begin(), dissolved.end());
    std::vector<double> delta_u;
    delta_u.reserve(dissolved.size());
    for (const auto &d : dissolved) delta_u.push_back(d.second);
    tiled_memory.set_dissolved(tiled, delta_u);
    return report;
  }
}  // namespace pscreep::aggregate_dem
