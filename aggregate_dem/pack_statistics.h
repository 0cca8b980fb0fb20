// The state of a pack in numbers (dry compaction table, creep time series).
//   porosity phi = 1 - V_s / V (V = L_x L_y L_z), V_s = sum of the sphere volumes minus the volume dissolved
//   at the contacts since the flats were assigned (exact caps; elastic overlap is not volume).
//   contacts: force-carrying (approach > 0); coordination of a sphere = its grain-grain plus
//   grain-wall contacts; rattlers: spheres with fewer than 4 contacts, removed iteratively
//   (a sphere that loses its support from rattlers becomes one).
#pragma once

#include "contacts.h"

#include <nlohmann/json.hpp>

#include <vector>

namespace pscreep::aggregate_dem
{
  struct MeanAndStd
  {
    unsigned int count = 0;
    double mean = 0., std = 0.;
    static MeanAndStd of(const std::vector<double> &v);
  };

  struct PackStatistics
  {
    Eigen::Vector3d box = Eigen::Vector3d::Zero();  // L_x, L_y, L_z, m
    double solid_volume = 0.;                       // V_s, m^3
    double porosity = 0.;
    unsigned int n_contacts = 0, n_grain_grain = 0, n_grain_wall = 0, n_rattlers = 0;
    unsigned int n_remembered = 0;              // contacts with a memory (touching at zero load after preparation)
    unsigned int n_new_contacts = 0;            // force-carrying contacts formed after the flats were assigned
    double coordination = 0.;                   // mean over all spheres
    double coordination_without_rattlers = 0.;  // mean over non-rattlers, counting non-rattler partners
    MeanAndStd a_grain_grain, a_grain_wall, N_grain_grain, N_grain_wall, N_all;  // m, N
    // Pa, compression positive: walls: wall force / face area, mean of both walls; periodic:
    // the diagonal of the contact virial (virial_stress).
    double p_x = 0., p_y = 0., p_z = 0., pressure = 0.;
    nlohmann::json to_json() const;
  };

  /// V_s: sphere volumes minus the caps dissolved since each memory was set.
  double solid_volume(const SpherePack &pack, const ContactMemoryMap &memory);
  /// Rattler flags (fewer than `min_contacts` contacts with non-rattlers or walls), iterated.
  std::vector<bool> find_rattlers(unsigned int n_spheres, const std::vector<ContactForce> &contacts,
                                  unsigned int min_contacts = 4);
  /// The diagonal of the contact virial (1/V) sum N d n n (Pa, compression positive), d the
  /// centre distance (centre-to-wall for a wall contact). At force equilibrium in a box it
  /// equals the wall force per face area, in a periodic cell the stress of the cell.
  Eigen::Vector3d virial_stress(const std::vector<ContactForce> &contacts, double volume);
  PackStatistics pack_statistics(const SpherePack &pack, const ContactMemoryMap &memory,
                                 const std::vector<ContactForce> &contacts);
}  // namespace pscreep::aggregate_dem
