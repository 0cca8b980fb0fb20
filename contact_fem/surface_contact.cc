#include "surface_contact.h"

#include "../common/input_error.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace pscreep
{
  namespace contact_fem
  {
    double SurfaceContactState::mean_stress() const { return radius > 0. ? force / (M_PI * radius * radius) : 0.; }

    double SurfaceContactState::max_stress() const
    {
      return pressure.empty() ? 0. : *std::max_element(pressure.begin(), pressure.end());
    }

    SurfaceContact::SurfaceContact(const ElasticGrain &grain, const ContactSolverParameters &s)
        : elastic_grain(grain), settings(s)
    {
    }

    SurfaceContactState SurfaceContact::solve_force(const std::vector<double> &profile, double force,
                                                    const SurfaceContactState *guess) const
    {
      require_positive("normal force N", force, "N");
      return solve(profile, true, force, guess);
    }

    SurfaceContactState SurfaceContact::solve_approach(const std::vector<double> &profile, double approach,
                                                       const SurfaceContactState *guess) const
    {
      require_positive("approach", approach, "m");
      return solve(profile, false, approach, guess);
    }

    namespace
    {
      /// The guess's active set, or the lowest nodes; never empty.
      std::vector<char> initial_active_set(const std::vector<double> &z, double z_min, const SurfaceContactState *guess)
      {
        const unsigned int n = z.size();
        std::vector<char> active(n, 0);
        if (guess && guess->active.size() == n) active = guess->active;
        else
          for (unsigned int i = 0; i < n; ++i) active[i] = z[i] <= z_min;
        if (std::find(active.begin(), active.end(), 1) == active.end())
          active[std::min_element(z.begin(), z.end()) - z.begin()] = 1;
        return active;
      }

      /// Nodal forces with the gap closed on the active set A: C_AA f_A = d 1 - z_A (force
      /// control adds sum f_A = N and gives d); zero elsewhere.
      Eigen::VectorXd closed_gap_forces(const Eigen::MatrixXd &C, const std::vector<double> &z,
                                        const std::vector<char> &active, bool force_control, double value, double &d)
      {
        const unsigned int n = z.size();
        std::vector<unsigned int> A;
        for (unsigned int i = 0; i < n; ++i)
          if (active[i]) A.push_back(i);
        const unsigned int m = A.size();
        Eigen::MatrixXd CAA(m, m);
        Eigen::VectorXd zA(m);
        for (unsigned int a = 0; a < m; ++a)
          {
            zA(a) = z[A[a]];
            for (unsigned int b = 0; b < m; ++b) CAA(a, b) = C(A[a], A[b]);
          }
        const Eigen::LLT<Eigen::MatrixXd> llt(CAA);
        const Eigen::VectorXd y1 = llt.solve(Eigen::VectorXd::Ones(m)), y2 = llt.solve(zA);
        d = force_control ? (value + y2.sum()) / y1.sum() : value;
        const Eigen::VectorXd fA = d * y1 - y2;
        Eigen::VectorXd f = Eigen::VectorXd::Zero(n);
        for (unsigned int a = 0; a < m; ++a) f(A[a]) = fA(a);
        return f;
      }

      /// The primal-dual update: an active node stays with a compressive force, an inactive one
      /// enters where it penetrates. Records forces, gaps and the complementarity violation in s.
      std::vector<char> next_active_set(const std::vector<double> &z, const std::vector<char> &active,
                                        const Eigen::VectorXd &f, const Eigen::VectorXd &Cf, double d, double d_scale,
                                        SurfaceContactState &s)
      {
        const unsigned int n = z.size();
        double violation = 0.;
        std::vector<char> next(n, 0);
        const double f_scale = std::max(std::abs(s.force), 1e-300);
        for (unsigned int i = 0; i < n; ++i)
          {
            s.nodal_force[i] = f(i);
            s.gap[i] = active[i] ? 0. : z[i] - d + Cf(i);
            if (active[i])
              {
                next[i] = f(i) > 0.;
                violation = std::max(violation, -f(i) / f_scale);
              }
            else
              {
                next[i] = s.gap[i] < -1e-13 * d_scale;
                violation = std::max(violation, -s.gap[i] / std::max(std::abs(d), 1e-300));
              }
          }
        s.complementarity_residual = violation;
        return next;
      }
    }  // namespace

    SurfaceContactState SurfaceContact::solve(const std::vector<double> &z, bool force_control, double value,
                                              const SurfaceContactState *guess) const
    {
      const Eigen::MatrixXd &C = elastic_grain.surface_compliance();
      const unsigned int n = C.rows();
      if (z.size() != n) throw std::logic_error("profile size does not match the contact nodes");
      const double z_min = *std::min_element(z.begin(), z.end());
      if (!(z_min >= -1e-12 * elastic_grain.grain_radius()))
        throw InputError("contact profile below the plane: z_s must be >= 0 (height above the lowest point)");

      std::vector<char> active = initial_active_set(z, z_min, guess);
      SurfaceContactState s;
      s.nodal_force.assign(n, 0.);
      s.gap.assign(n, 0.);
      const double d_scale = std::max(1e-30, *std::max_element(z.begin(), z.end()));
      for (unsigned int it = 1; it <= settings.max_iterations; ++it)
        {
          double d = 0.;
          const Eigen::VectorXd f = closed_gap_forces(C, z, active, force_control, value, d);
          const Eigen::VectorXd Cf = C * f;
          s.approach = d;
          s.force = f.sum();
          s.iterations = it;
          std::vector<char> next = next_active_set(z, active, f, Cf, d, d_scale, s);
          s.force_residual = force_control ? std::abs(s.force - value) / value : 0.;
          if (next == active)
            {
              s.active = active;
              finish_state(z, s);
              return s;
            }
          if (std::find(next.begin(), next.end(), 1) == next.end())
            next[std::min_element(z.begin(), z.end()) - z.begin()] = 1;
          active = next;
        }
      std::ostringstream msg;
      msg << "the contact active set did not settle in " << settings.max_iterations
          << " iterations (last complementarity violation " << s.complementarity_residual
          << "); increase 'Contact solver/Maximum active-set iterations' or refine the mesh near the rim";
      throw ConvergenceError(msg.str());
    }

    void SurfaceContact::finish_state(const std::vector<double> &z, SurfaceContactState &s) const
    {
      const auto &r = elastic_grain.node_radii();
      const auto &area = elastic_grain.node_areas();
      const unsigned int n = r.size();
      s.pressure.assign(n, 0.);
      unsigned int k = 0, n_active = 0;
      for (unsigned int i = 0; i < n; ++i)
        if (s.active[i])
          {
            s.pressure[i] = s.nodal_force[i] / area[i];
            k = i;
            ++n_active;
          }
      s.last_active = k;
      if (k + 2 >= n)
        {
          std::ostringstream msg;
          msg << "the contact reached the end of the refined contact zone (r = " << r.back()
              << " m); increase 'Mesh/Zone radius factor' (or the zone radius)";
          throw ConvergenceError(msg.str());
        }
      if (n_active < 4)
        {
          std::ostringstream msg;
          msg << "the contact spans only " << n_active << " surface node(s) (a ~ " << r[k]
              << " m): the mesh is too coarse to resolve it; reduce 'Mesh/Surface element size' "
                 "(increase 'Mesh/Elements per contact radius')";
          throw InputError(msg.str());
        }
      // The gap opens like (r - a)^(3/2) outside a smooth contact edge: locate a between the
      // last node in contact and the first open one from the two nearest open gaps.
      const double r1 = r[k + 1], r2 = r[k + 2];
      const double g1 = s.gap[k + 1], g2 = s.gap[k + 2];
      double a = 0.5 * (r[k] + r1);
      if (g1 > 0. && g2 > g1)
        {
          const double q = std::pow(g1 / g2, 2. / 3.);
          a = (r1 - q * r2) / (1. - q);
        }
      s.radius = std::clamp(a, r[k], r1);
      (void)z;
    }

    double SurfaceContact::pressure_integral(const SurfaceContactState &s) const
    {
      const auto &r = elastic_grain.node_radii();
      std::vector<double> x(r.begin(), r.begin() + s.last_active + 1),
        p(s.pressure.begin(), s.pressure.begin() + s.last_active + 1);
      if (s.radius > x.back())
        {
          x.push_back(s.radius);
          p.push_back(0.);
        }
      double total = 0.;
      for (std::size_t i = 0; i + 1 < x.size(); ++i)
        {
          // exact integral of a linear p(r) times 2 pi r over [x_i, x_i+1]
          const double h = x[i + 1] - x[i];
          total += 2. * M_PI * h * (p[i] * (x[i] / 2. + h / 6.) + p[i + 1] * (x[i] / 2. + h / 3.));
        }
      return total;
    }
  }  // namespace contact_fem
}  // namespace pscreep
