// Digby contacts of a sphere pack with a memory of the dissolved geometry (docs/physics.md, section 3).
//
// Contact (i, j): j < n is a grain, j >= n is wall j - n (0: x = 0, 1: x = L, 2: y = 0,
// 3: y = L, 4: z = 0, 5: z = L). Every contact that has ever carried force keeps a memory
// (a0 and h0 when it was set, plus the thickness Delta u dissolved since); a pair without
// memory is a "new" contact and gets the new-contact a0 (0 = Hertz, during preparation).
// The memory survives when a contact opens: if it closes again it has the same flats.
// The flats follow Delta u through the flat geometry of the map (common/flat_geometry.h;
// the cap by default): the cap's flat of the dissolved spheres, the elastic flat Digby sees
// and the flat of the stressed radius the rate law sees.
#pragma once

#include "sphere_pack.h"

#include "../common/contact_law.h"
#include "../common/digby.h"
#include "../common/flat_geometry.h"

#include <array>
#include <cstdint>
#include <map>
#include <vector>

namespace pscreep::aggregate_dem
{
  constexpr unsigned int n_walls = 6;

  struct ContactMemory
  {
    double a0_reference = 0.;  // flat radius a0 when the memory was set (Delta u = 0), m
    double h0_reference = 0.;  // unloaded centre(-to-wall) distance h0 then, m
    double h_cap = 0.;         // distance at which the full spheres intersect in a0_reference, m
    double dissolved = 0.;     // Delta u since then (both grains together), m
    // Current geometry: h0 = h0_reference - Delta u; a0_cap = intersection radius of the
    // spheres (exact cap geometry) at h_cap - Delta u, continuous at Delta u = 0; a0 = the
    // flat geometry's elastic flat of a0_cap and a0_reference (a0 = a0_cap for the cap).
    double a0 = 0., h0 = 0., a0_cap = 0.;
  };

  /// The elastic law of every contact: the moduli, the new-contact flat, and the normal law of
  /// `Contact law/Model` (common/contact_law.h). Digby's, the default, is called inline (null
  /// `normal`): the law is evaluated for every contact in every FIRE iteration.
  struct ContactLaw
  {
    double E_grain_grain = 0.;                 // E* = E_Y/(1 - nu^2), Pa
    double E_grain_wall = 0.;                  // 2 E_Y/(1 - nu^2), Pa
    double new_contact_flat_radius = 0.;       // a0 of a pair without memory, m (0: Hertz)
    const NormalContactLaw *normal = nullptr;  // another registered law (owned elsewhere); null: Digby
    double modulus(bool wall) const { return wall ? E_grain_wall : E_grain_grain; }

    ContactState state_from_approach(double E_star, double r_ij, double a0, double approach) const
    {
      return normal ? normal->state_from_approach(E_star, r_ij, a0, approach)
                    : digby::state_from_approach(E_star, r_ij, a0, approach);
    }
    ContactState state_from_force(double E_star, double r_ij, double a0, double force) const
    {
      return normal ? normal->state_from_force(E_star, r_ij, a0, force)
                    : digby::state_from_force(E_star, r_ij, a0, force);
    }
    double elastic_energy(double E_star, double r_ij, double a0, double approach) const
    {
      return normal ? normal->elastic_energy(E_star, r_ij, a0, approach)
                    : digby::elastic_energy(E_star, r_ij, a0, approach);
    }
  };

  /// r_ij of grain i with grain j, or with a wall (r_ij = 2 r_i).
  inline double equivalent_radius(const SpherePack &pack, unsigned int i, unsigned int j, bool wall)
  {
    return wall ? digby::equivalent_radius_wall(pack.radius[i])
                : digby::equivalent_radius(pack.radius[i], pack.radius[j]);
  }

  class ContactMemoryMap
  {
  public:
    explicit ContactMemoryMap(unsigned int n_spheres = 0, const FlatGeometry &geometry = default_flat_geometry())
        : n_(n_spheres), geometry_(&geometry)
    {
    }
    /// The flat geometry of every contact; `geometry` must outlive the map. Updates the flats.
    void set_flat_geometry(const SpherePack &pack, const FlatGeometry &geometry);
    const FlatGeometry &flat_geometry() const { return *geometry_; }
    static std::uint64_t key(unsigned int i, unsigned int j) { return (std::uint64_t(i) << 32) | j; }
    static unsigned int first(std::uint64_t k) { return k >> 32; }
    static unsigned int second(std::uint64_t k) { return k & 0xffffffffu; }
    unsigned int n_spheres() const { return n_; }
    bool is_wall(unsigned int j) const { return j >= n_; }

    const ContactMemory *find(unsigned int i, unsigned int j) const;
    /// Sets the memory of (i, j) from a flat radius a0 and unloaded distance h0 (Delta u = 0).
    void remember(const SpherePack &pack, unsigned int i, unsigned int j, double a0, double h0);
    /// Stores a memory computed elsewhere as it is (the flats are not recomputed): a copy of
    /// another map's memory for the same two spheres under other indices.
    void insert(unsigned int i, unsigned int j, const ContactMemory &m) { entries_[key(i, j)] = m; }
    /// The same for many memories at once, given in ascending key order (linear time).
    void insert_sorted(const std::vector<std::pair<std::uint64_t, ContactMemory>> &sorted)
    {
      for (const auto &[k, m] : sorted) entries_.insert_or_assign(entries_.end(), k, m);
    }
    /// The memory a contact without one would get under `law` (new-contact a0, cap geometry h0).
    ContactMemory new_contact(const SpherePack &pack, unsigned int i, unsigned int j, const ContactLaw &law) const;
    /// The memory of (i, j) if it has one, else new_contact(pack, i, j, law).
    ContactMemory find_or_new(const SpherePack &pack, unsigned int i, unsigned int j, const ContactLaw &law) const
    {
      const ContactMemory *m = find(i, j);
      return m ? *m : new_contact(pack, i, j, law);
    }
    /// find() for keys asked in ascending order: one walk along the map instead of a search
    /// per key (the neighbour-list rebuild asks for its candidates in (i, j) order).
    class AscendingLookup
    {
    public:
      AscendingLookup(const ContactMemoryMap &map, unsigned int first_sphere)
          : end_(map.entries_.end()), at_(map.entries_.lower_bound(key(first_sphere, 0)))
      {
      }
      /// The memory of (i, j), or nullptr; (i, j) must not be below the previous call's.
      const ContactMemory *find(unsigned int i, unsigned int j)
      {
        const std::uint64_t k = key(i, j);
        while (at_ != end_ && at_->first < k) ++at_;
        return at_ != end_ && at_->first == k ? &at_->second : nullptr;
      }

    private:
      std::map<std::uint64_t, ContactMemory>::const_iterator end_, at_;
    };
    /// Delta u of every remembered contact, in key order (the creep state vector).
    std::vector<double> dissolved() const;
    void set_dissolved(const SpherePack &pack, const std::vector<double> &delta_u);
    std::size_t size() const { return entries_.size(); }
    const std::map<std::uint64_t, ContactMemory> &entries() const { return entries_; }
    void clear() { entries_.clear(); }
    /// Multiplies every length by s (grain-size scaling).
    void scale(double s);

  private:
    unsigned int n_;
    const FlatGeometry *geometry_;
    std::map<std::uint64_t, ContactMemory> entries_;
    void update_geometry(ContactMemory &m, double r_i, double r_j, bool wall) const;
    void update_geometry(std::uint64_t key, ContactMemory &m, const SpherePack &pack) const;
  };

  /// One evaluated contact.
  struct ContactForce
  {
    unsigned int i = 0, j = 0;
    Eigen::Vector3d normal = Eigen::Vector3d::Zero();  // unit vector from i towards (the image of) j / the wall
    double distance = 0.;                              // centre distance (grain) or centre-to-wall distance, m
    double r_ij = 0., E_star = 0., a0 = 0., h0 = 0.;   // a0: the elastic flat
    double law_flat = 0.;                              // the rate law's a0 (the flat geometry's law flat), m
    bool remembered = false;
    // force N, approach h0 - distance and stiffness of Digby at a0; radius: the stressed radius
    // the rate law sees (Digby's at a0, or at the geometry's stressed flat at the same N).
    digby::ContactState state;
    bool active() const { return state.approach > 0.; }
  };

  /// Geometry and force of the pair (i, j) (j >= n: a wall) at the current positions.
  ContactForce evaluate_contact(const SpherePack &pack, const ContactMemoryMap &memory, const ContactLaw &law,
                                unsigned int i, unsigned int j);
  /// Distance from centre i to wall w (0..5) and the unit normal towards the wall.
  double wall_distance(const SpherePack &pack, unsigned int i, unsigned int w, Eigen::Vector3d *normal);
  /// p_x, p_y, p_z (Pa) from the total force on each wall: (lower + upper face) / (2 face area),
  /// the faces L_y L_z, L_z L_x, L_x L_y (a cube's L^2).
  Eigen::Vector3d wall_stress(const SpherePack &pack, const std::array<double, n_walls> &wall_force);

  /// Every force-carrying contact (approach > 0), grain-grain through the cell list (nearest
  /// images in a periodic cell) and grain-wall directly, sorted by (i, j).
  std::vector<ContactForce> find_contacts(const SpherePack &pack, const ContactMemoryMap &memory,
                                          const ContactLaw &law);
  /// Gives every force-carrying contact without memory its new-contact memory; returns how
  /// many were added.
  unsigned int remember_new_contacts(const SpherePack &pack, ContactMemoryMap &memory, const ContactLaw &law);
}  // namespace pscreep::aggregate_dem
