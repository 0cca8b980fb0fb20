#include "contacts.h"

#include "cell_list.h"

#include "../common/cap_geometry.h"
#include "../common/input_error.h"

#include <stdexcept>

namespace pscreep::aggregate_dem
{
  const ContactMemory *ContactMemoryMap::find(unsigned int i, unsigned int j) const
  {
    const auto it = entries_.find(key(i, j));
    return it == entries_.end() ? nullptr : &it->second;
  }

  void ContactMemoryMap::update_geometry(ContactMemory &m, double r_i, double r_j, bool wall) const
  {
    m.h0 = m.h0_reference - m.dissolved;
    const double h = m.h_cap - m.dissolved;
    try
      {
        m.a0_cap =
          wall ? cap_geometry::flat_radius_grain_wall(r_i, h) : cap_geometry::flat_radius_grain_grain(r_i, r_j, h);
      }
    catch (const std::domain_error &e)
      {
        throw ConvergenceError(std::string("a contact has dissolved through a grain (") + e.what() +
                               "); stop the creep earlier (Stop porosity / Stop strain)");
      }
    m.a0 = geometry_->elastic_flat_radius(m.a0_cap, m.a0_reference, m.dissolved);
  }

  void ContactMemoryMap::update_geometry(std::uint64_t k, ContactMemory &m, const SpherePack &pack) const
  {
    const unsigned int i = first(k), j = second(k);
    update_geometry(m, pack.radius[i], is_wall(j) ? 0. : pack.radius[j], is_wall(j));
  }

  void ContactMemoryMap::set_flat_geometry(const SpherePack &pack, const FlatGeometry &geometry)
  {
    geometry_ = &geometry;
    for (auto &e : entries_) update_geometry(e.first, e.second, pack);
  }

  void ContactMemoryMap::remember(const SpherePack &pack, unsigned int i, unsigned int j, double a0, double h0)
  {
    ContactMemory m;
    m.a0_reference = a0;
    m.h0_reference = h0;
    const bool wall = is_wall(j);
    const double r_i = pack.radius[i], r_j = wall ? 0. : pack.radius[j];
    m.h_cap = wall ? cap_geometry::centre_distance_grain_wall(r_i, a0)
                   : cap_geometry::centre_distance_grain_grain(r_i, r_j, a0);
    update_geometry(m, r_i, r_j, wall);
    entries_[key(i, j)] = m;
  }

  ContactMemory ContactMemoryMap::new_contact(const SpherePack &pack, unsigned int i, unsigned int j,
                                              const ContactLaw &law) const
  {
    ContactMemory m;
    const double a0 = law.new_contact_flat_radius, r_i = pack.radius[i];
    const bool wall = is_wall(j);
    m.a0_reference = m.a0 = m.a0_cap = a0;
    m.h_cap = wall ? cap_geometry::centre_distance_grain_wall(r_i, a0)
                   : cap_geometry::centre_distance_grain_grain(r_i, pack.radius[j], a0);
    m.h0_reference = m.h0 = m.h_cap;  // consistent truncated spheres, unstressed when touching
    return m;
  }

  std::vector<double> ContactMemoryMap::dissolved() const
  {
    std::vector<double> du;
    du.reserve(entries_.size());
    for (const auto &e : entries_) du.push_back(e.second.dissolved);
    return du;
  }

  void ContactMemoryMap::set_dissolved(const SpherePack &pack, const std::vector<double> &delta_u)
  {
    if (delta_u.size() != entries_.size()) throw std::logic_error("ContactMemoryMap::set_dissolved: size mismatch");
    std::size_t k = 0;
    for (auto &e : entries_)
      {
        e.second.dissolved = delta_u[k++];
        update_geometry(e.first, e.second, pack);
      }
  }

  void ContactMemoryMap::scale(double s)
  {
    for (auto &e : entries_)
      {
        ContactMemory &m = e.second;
        m.a0_reference *= s;
        m.h0_reference *= s;
        m.h_cap *= s;
        m.dissolved *= s;
        m.a0 *= s;
        m.a0_cap *= s;
        m.h0 *= s;
      }
  }

  double wall_distance(const SpherePack &pack, unsigned int i, unsigned int w, Eigen::Vector3d *normal)
  {
    const unsigned int axis = w / 2;
    const bool upper = w % 2 == 1;
    if (normal)
      {
        normal->setZero();
        (*normal)[axis] = upper ? 1. : -1.;
      }
    const double x = pack.position[i][axis];
    return upper ? pack.box[axis] - x : x;
  }

  Eigen::Vector3d wall_stress(const SpherePack &pack, const std::array<double, n_walls> &f)
  {
    const Eigen::Vector3d &L = pack.box;
    const Eigen::Vector3d area =
      pack.cube() ? Eigen::Vector3d::Constant(L[0] * L[0]) : Eigen::Vector3d(L[1] * L[2], L[2] * L[0], L[0] * L[1]);
    Eigen::Vector3d p;
    for (int a = 0; a < 3; ++a) p[a] = (f[2 * a] + f[2 * a + 1]) / (2. * area[a]);
    return p;
  }

  ContactForce evaluate_contact(const SpherePack &pack, const ContactMemoryMap &memory, const ContactLaw &law,
                                unsigned int i, unsigned int j)
  {
    ContactForce c;
    c.i = i;
    c.j = j;
    const bool wall = memory.is_wall(j);
    if (wall)
      {
        c.distance = wall_distance(pack, i, j - memory.n_spheres(), &c.normal);
      }
    else
      {
        const Eigen::Vector3d d = pack.separation(i, j);
        c.distance = d.norm();
        c.normal = d / c.distance;
      }
    c.r_ij = equivalent_radius(pack, i, j, wall);
    c.E_star = law.modulus(wall);
    const ContactMemory *m = memory.find(i, j);
    c.remembered = m != nullptr;
    const ContactMemory fresh = m ? ContactMemory() : memory.new_contact(pack, i, j, law);
    if (!m) m = &fresh;
    c.a0 = m->a0;
    c.h0 = m->h0;
    c.state = law.state_from_approach(c.E_star, c.r_ij, c.a0, c.h0 - c.distance);
    c.law_flat = memory.flat_geometry().law_flat_radius(m->a0_cap, m->a0_reference);
    if (c.active())
      c.state.radius =
        memory.flat_geometry().stressed_radius(m->a0_cap, m->a0_reference, c.a0, c.state.radius, [&](double flat) {
          return law.state_from_force(c.E_star, c.r_ij, flat, c.state.force).radius;
        });
    return c;
  }

  std::vector<ContactForce> find_contacts(const SpherePack &pack, const ContactMemoryMap &memory, const ContactLaw &law)
  {
    const unsigned int n = pack.size();
    const CellList cells(pack, 0.);
    std::vector<unsigned int> partners;
    std::vector<ContactForce> contacts;
    for (unsigned int i = 0; i < n; ++i)
      {
        cells.partners(i, partners);
        for (unsigned int j : partners)  // ascending j
          {
            ContactForce c = evaluate_contact(pack, memory, law, i, j);
            if (c.active()) contacts.push_back(c);
          }
        for (unsigned int w = 0; w < (pack.periodic() ? 0 : n_walls); ++w)
          if (wall_distance(pack, i, w, nullptr) < pack.radius[i])
            {
              ContactForce c = evaluate_contact(pack, memory, law, i, n + w);
              if (c.active()) contacts.push_back(c);
            }
      }
    return contacts;
  }

  unsigned int remember_new_contacts(const SpherePack &pack, ContactMemoryMap &memory, const ContactLaw &law)
  {
    unsigned int added = 0;
    for (const ContactForce &c : find_contacts(pack, memory, law))
      if (!c.remembered)
        {
          memory.remember(pack, c.i, c.j, law.new_contact_flat_radius,
                          memory.new_contact(pack, c.i, c.j, law).h0_reference);
          ++added;
        }
    return added;
  }
}  // namespace pscreep::aggregate_dem
