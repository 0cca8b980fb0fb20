#include "pack_statistics.h"

#include "../common/cap_geometry.h"

#include <cmath>

namespace pscreep::aggregate_dem
{
  MeanAndStd MeanAndStd::of(const std::vector<double> &v)
  {
    MeanAndStd m;
    m.count = v.size();
    if (v.empty()) return m;
    for (double x : v) m.mean += x;
    m.mean /= v.size();
    for (double x : v) m.std += (x - m.mean) * (x - m.mean);
    m.std = std::sqrt(m.std / v.size());
    return m;
  }

  double solid_volume(const SpherePack &pack, const ContactMemoryMap &memory)
  {
    double v = pack.sphere_volume();
    for (const auto &e : memory.entries())
      {
        const ContactMemory &m = e.second;
        if (m.dissolved == 0.) continue;
        const unsigned int i = ContactMemoryMap::first(e.first), j = ContactMemoryMap::second(e.first);
        // the dissolved caps: the cap's flat, whatever the elastic flat (the flat geometry)
        v -=
          cap_geometry::cap_volume(pack.radius[i], m.a0_cap) - cap_geometry::cap_volume(pack.radius[i], m.a0_reference);
        if (!memory.is_wall(j))
          v -= cap_geometry::cap_volume(pack.radius[j], m.a0_cap) -
               cap_geometry::cap_volume(pack.radius[j], m.a0_reference);
      }
    return v;
  }

  std::vector<bool> find_rattlers(unsigned int n, const std::vector<ContactForce> &contacts, unsigned int min_contacts)
  {
    std::vector<bool> rattler(n, false);
    for (bool changed = true; changed;)
      {
        changed = false;
        std::vector<unsigned int> count(n, 0);
        for (const ContactForce &c : contacts)
          {
            const bool wall = c.j >= n;
            if (rattler[c.i] || (!wall && rattler[c.j])) continue;
            ++count[c.i];
            if (!wall) ++count[c.j];
          }
        for (unsigned int i = 0; i < n; ++i)
          if (!rattler[i] && count[i] < min_contacts)
            {
              rattler[i] = true;
              changed = true;
            }
      }
    return rattler;
  }

  Eigen::Vector3d virial_stress(const std::vector<ContactForce> &contacts, double volume)
  {
    Eigen::Vector3d sigma = Eigen::Vector3d::Zero();
    for (const ContactForce &c : contacts) sigma += (c.state.force * c.distance) * c.normal.cwiseProduct(c.normal);
    return sigma / volume;
  }

  PackStatistics pack_statistics(const SpherePack &pack, const ContactMemoryMap &memory,
                                 const std::vector<ContactForce> &contacts)
  {
    PackStatistics s;
    const unsigned int n = pack.size();
    s.box = pack.box;
    s.n_remembered = memory.size();
    s.solid_volume = solid_volume(pack, memory);
    s.porosity = 1. - s.solid_volume / pack.volume();
    std::vector<double> a_gg, a_gw, N_gg, N_gw, N_all;
    std::array<double, n_walls> wall_force{};
    for (const ContactForce &c : contacts)
      {
        const bool wall = c.j >= n;
        (wall ? a_gw : a_gg).push_back(c.state.radius);
        (wall ? N_gw : N_gg).push_back(c.state.force);
        N_all.push_back(c.state.force);
        if (wall) wall_force[c.j - n] += c.state.force;
        if (!c.remembered) ++s.n_new_contacts;
      }
    s.n_contacts = contacts.size();
    s.n_grain_grain = a_gg.size();
    s.n_grain_wall = a_gw.size();
    s.a_grain_grain = MeanAndStd::of(a_gg);
    s.a_grain_wall = MeanAndStd::of(a_gw);
    s.N_grain_grain = MeanAndStd::of(N_gg);
    s.N_grain_wall = MeanAndStd::of(N_gw);
    s.N_all = MeanAndStd::of(N_all);
    if (pack.periodic())
      {
        const Eigen::Vector3d sigma = virial_stress(contacts, pack.volume());
        s.p_x = sigma[0];
        s.p_y = sigma[1];
        s.p_z = sigma[2];
      }
    else
      {
        const Eigen::Vector3d p = wall_stress(pack, wall_force);
        s.p_x = p[0];
        s.p_y = p[1];
        s.p_z = p[2];
      }
    s.pressure = (s.p_x + s.p_y + s.p_z) / 3.;

    s.coordination = n ? (2. * s.n_grain_grain + s.n_grain_wall) / n : 0.;
    const std::vector<bool> rattler = find_rattlers(n, contacts);
    unsigned int ends = 0;
    for (const ContactForce &c : contacts)
      {
        const bool wall = c.j >= n;
        if (rattler[c.i] || (!wall && rattler[c.j])) continue;
        ends += wall ? 1 : 2;
      }
    for (unsigned int i = 0; i < n; ++i) s.n_rattlers += rattler[i];
    s.coordination_without_rattlers = n > s.n_rattlers ? double(ends) / (n - s.n_rattlers) : 0.;
    return s;
  }

  nlohmann::json PackStatistics::to_json() const
  {
    auto ms = [](const MeanAndStd &m) { return nlohmann::json{{"count", m.count}, {"mean", m.mean}, {"std", m.std}}; };
    nlohmann::json j = {{"box_lengths", {box[0], box[1], box[2]}},
                        {"solid_volume", solid_volume},
                        {"porosity", porosity},
                        {"contacts", n_contacts},
                        {"grain_grain_contacts", n_grain_grain},
                        {"grain_wall_contacts", n_grain_wall},
                        {"new_contacts", n_new_contacts},
                        {"remembered_contacts", n_remembered},
                        {"coordination", coordination},
                        {"coordination_without_rattlers", coordination_without_rattlers},
                        {"rattlers", n_rattlers},
                        {"a_grain_grain", ms(a_grain_grain)},
                        {"a_grain_wall", ms(a_grain_wall)},
                        {"N_grain_grain", ms(N_grain_grain)},
                        {"N_grain_wall", ms(N_grain_wall)},
                        {"N", ms(N_all)},
                        {"p_x", p_x},
                        {"p_y", p_y},
                        {"p_z", p_z},
                        {"pressure", pressure}};
    if (box[0] == box[1] && box[1] == box[2]) j["box_side"] = box[0];
    return j;
  }
}  // namespace pscreep::aggregate_dem
