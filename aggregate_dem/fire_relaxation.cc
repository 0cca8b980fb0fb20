#include "fire_relaxation.h"

#include "fire_dynamics.h"

namespace pscreep::aggregate_dem
{
  namespace
  {
    /// The whole pack in this process: the System of fire::Dynamics (fire_dynamics.h).
    class PackFireSystem
    {
    public:
      PackFireSystem(PackEnergy &energy, SpherePack &pack, const ContactMemoryMap &memory, bool stress, double p_c)
          : energy_(energy), pack_(pack), memory_(memory), stress_(stress), p_c_(p_c)
      {
      }
      unsigned int n() const { return pack_.size(); }
      std::vector<Eigen::Vector3d> &positions() { return pack_.position; }
      const BoxAxes &box_axes() const { return energy_.box_axes(); }
      double box_coordinate() const { return pack_.box_coordinate(box_axes()); }
      void scale_box(double f) { pack_.set_box_coordinate(box_axes(), box_coordinate() * f); }
      double volume() const { return pack_.volume(); }
      void evaluate(Eigen::VectorXd &g)
      {
        energy_.update(pack_, memory_);
        energy_.evaluate(pack_, false);
        energy_.gradient(pack_, stress_, p_c_, g);
      }
      void sphere_stiffness(std::vector<double> &k) const { energy_.sphere_stiffness(k); }
      double sum(double first, const std::vector<double> &terms) const { return ordered_sum(first, terms); }
      double max(double local) const { return local; }
      double affine_stiffness()
      {
        const auto &e = energy_.evaluations();
        fire::form_terms(e.size(), contact_grain, terms_,
                         [&](std::size_t k) { return PackEnergy::affine_stiffness(e[k], box_axes()); });
        return ordered_sum(0., terms_);
      }
      double first_contact_stiffness() const
      {
        return energy_.candidates().empty() ? 1. : 1e-3 * energy_.candidates().front().E_star * pack_.mean_radius();
      }
      double n_total() const { return pack_.size(); }
      double r_mean() const { return pack_.mean_radius(); }
      double r_min() const { return pack_.min_radius(); }

    private:
      PackEnergy &energy_;
      SpherePack &pack_;
      const ContactMemoryMap &memory_;
      const bool stress_;
      const double p_c_;
      std::vector<double> terms_;
    };
  }  // namespace

  FireReport fire_relax(PackEnergy &energy, SpherePack &pack, const ContactMemoryMap &memory, bool stress, double p_c,
                        double force_target, unsigned int max_iterations, const FireParameters &s,
                        SolveProgress *progress)
  {
    PackFireSystem system(energy, pack, memory, stress, p_c);
    return fire::relax(system, stress, p_c, force_target, max_iterations, s, progress);
  }
}  // namespace pscreep::aggregate_dem
