#include "contact_evolution.h"

#include "surface_profile.h"

#include "../common/hdf5_checksum.h"
#include "../common/hdf5_file.h"
#include "../common/input_error.h"
#include "../common/progress.h"
#include "../laws/eq7_rate_law.h"

#include <deal.II/base/timer.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <sstream>

namespace pscreep
{
  namespace contact_fem
  {
    namespace
    {
      double max_abs_difference(const std::vector<double> &x, const std::vector<double> &y)
      {
        double d = 0.;
        for (std::size_t i = 0; i < x.size(); ++i) d = std::max(d, std::abs(x[i] - y[i]));
        return d;
      }
    }  // namespace

    /// One elastic + film solve for a given dissolved thickness.
    struct Evaluation
    {
      SurfaceContactState contact;
      FilmSolution film;
      std::vector<double> J;        // at the surface nodes (0 outside the contact), kg/m^2/s
      std::vector<double> profile;  // unloaded surface z_s(r) above its lowest point, m
      double lowest_point = 0.;     // m = min(sphere + w), m
    };

    class ContactEvolution::Implementation
    {
    public:
      Implementation(const EvolutionParameters &p_, ContactEvolution &owner_)
        : p(p_), owner(owner_), kinetics(p.material.kinetics(p.temperature, p.retardation_fr)),
          film(kinetics, p.film)
      {}

      EvolutionResult run();

    private:
      const EvolutionParameters &p;
      ContactEvolution &owner;
      const ContactKinetics kinetics;
      const FilmDiffusion film;
      const Eq7RateLaw eq7;  // default coefficients: the raw material of the calibration

      std::unique_ptr<ElasticGrain> grain;
      std::unique_ptr<SurfaceContact> contact;
      double zone_radius = 0., element_size = 0.;
      std::vector<double> w;  // dissolved thickness of the modelled grain at the nodes, m
      double t = 0., dt = 0., m0 = 0., approach0 = 0.;
      unsigned int next_time_target = 0, next_du_target = 0;
      EvolutionResult result;

      void build_grain(double zone, double h);
      void remesh_for(double a);
      Evaluation evaluate(const std::vector<double> &w, const Evaluation *guess) const;
      double scale(const Evaluation &e) const  // a^2/R, m
      {
        return e.contact.radius * e.contact.radius / p.geometry.grain_radius;
      }
      void record(const Evaluation &e, double step, unsigned int fixed_point_iterations);
      void snapshot(const Evaluation &e);
      void write_checkpoint() const;
      void read_checkpoint(const std::string &file);
      void read_checkpoint_content(const std::string &file, const std::string &what);
      [[noreturn]] void fail(const std::string &what) const;
    };

    void ContactEvolution::Implementation::build_grain(double zone, double h)
    {
      MeshSettings m;
      m.global_refinements = p.mesh.global_refinements;
      m.zone_radius = zone;
      m.surface_element_size = h;
      m.grading = p.mesh.grading;
      grain = std::make_unique<ElasticGrain>(p.mesh.body_radius_factor * p.geometry.grain_radius,
                                             p.material.youngs_modulus, p.material.poisson_ratio, m);
      grain->run();
      contact = std::make_unique<SurfaceContact>(*grain, p.contact_solver);
      zone_radius = zone;
      element_size = h;
    }

    void ContactEvolution::Implementation::remesh_for(double a)
    {
      // Refined zone for a contact ~25% larger than now, same elements per contact radius.
      const double a_mesh = 1.25 * a, R = p.geometry.grain_radius;
      const MeshSettings s = p.mesh.for_contact_radius(R, a_mesh);
      if (s.zone_radius < 1.05 * a)
        throw ConvergenceError("the contact (a = " + std::to_string(a) + " m) outgrew the largest refined zone (0.8 R)");
      const std::vector<double> old_r = grain ? grain->node_radii() : std::vector<double>(), old_w = w;
      build_grain(s.zone_radius, s.surface_element_size);
      w.assign(grain->node_radii().size(), 0.);
      if (!old_r.empty())
        for (std::size_t i = 0; i < w.size(); ++i)
          w[i] = grain->node_radii()[i] <= old_r.back() ? interpolate(old_r, old_w, grain->node_radii()[i]) : 0.;
      ++result.remeshes;
    }

    Evaluation ContactEvolution::Implementation::evaluate(const std::vector<double> &w_,
                                                          const Evaluation *guess) const
    {
      Evaluation e;
      const auto &r = grain->node_radii();
      const double R = p.geometry.grain_radius;
      e.profile.resize(r.size());
      for (std::size_t i = 0; i < r.size(); ++i) e.profile[i] = sphere_cap_height(R, r[i]) + w_[i];
      e.lowest_point = *std::min_element(e.profile.begin(), e.profile.end());
      for (double &z : e.profile) z -= e.lowest_point;
      e.contact = contact->solve_force(e.profile, p.normal_force, guess ? &guess->contact : nullptr);

      // Film nodes: the surface nodes in contact and the rim a (a node too close to the rim is
      // replaced by it).
      const unsigned int k = e.contact.last_active;
      const double a = e.contact.radius;
      const double stress_to_X = kinetics.stress_to_driving_force();
      std::vector<double> fr, X;
      const bool drop_last = a - r[k] < 0.2 * (r[k] - r[k - 1]);
      for (unsigned int i = 0; i <= k; ++i)
        if (!(drop_last && i == k))
          {
            fr.push_back(r[i]);
            X.push_back(stress_to_X * e.contact.pressure[i]);
          }
      fr.push_back(a);
      X.push_back(0.);
      std::vector<double> theta_guess;
      if (guess && guess->film.r.size() > 2)
        for (const double x : fr) theta_guess.push_back(interpolate(guess->film.r, guess->film.theta, x));
      e.film = film.solve(fr, X, theta_guess.empty() ? nullptr : &theta_guess);

      e.J.assign(r.size(), 0.);
      const double rho_Ks = kinetics.solid_density * kinetics.dissolution_rate_Ks;
      for (unsigned int i = 0; i <= k; ++i)
        e.J[i] = rho_Ks * (stress_to_X * e.contact.pressure[i] - interpolate(e.film.r, e.film.theta, r[i]));
      return e;
    }

    void ContactEvolution::Implementation::record(const Evaluation &e, double step, unsigned int fp)
    {
      EvolutionSeries &s = result.series;
      const double factor = p.geometry.approach_factor(), R = p.geometry.grain_radius;
      const double a = e.contact.radius, m = e.lowest_point;
      const double du = factor * (m - m0), dh = factor * e.contact.approach;
      const double fem_rate = e.film.mean_thickness_rate(kinetics.solid_density);
      const double eq7_rate = eq7.convergence_rate(kinetics, p.normal_force, a);
      s.time.push_back(t);
      s.delta_u.push_back(du);
      s.elastic_approach.push_back(dh);
      s.convergence.push_back(du + dh - approach0);
      s.contact_radius.push_back(a);
      s.flat_radius.push_back(std::sqrt(std::max(0., 2. * R * m - m * m)));
      s.mean_stress.push_back(e.contact.mean_stress());
      s.delta_u_rate.push_back(step > 0. ? (du - s.delta_u[s.size() - 2]) / step : fem_rate);
      s.fem_rate.push_back(fem_rate);
      s.eq7_rate.push_back(eq7_rate);
      s.rate_ratio.push_back(fem_rate / eq7_rate);
      s.time_step.push_back(step);
      s.active_set_iterations.push_back(e.contact.iterations);
      s.newton_iterations.push_back(e.film.newton_iterations);
      s.fixed_point_iterations.push_back(fp);
      double X_max = 0.;
      for (const double x : e.contact.pressure) X_max = std::max(X_max, x * kinetics.stress_to_driving_force());
      s.max_driving_force.push_back(X_max);
      s.contact_nodes.push_back(std::count(e.contact.active.begin(), e.contact.active.end(), 1));
    }

    void ContactEvolution::Implementation::snapshot(const Evaluation &e)
    {
      ProfileSnapshot sn;
      sn.time = t;
      sn.delta_u = result.series.delta_u.back();
      const auto &r = grain->node_radii();
      for (std::size_t i = 0; i < r.size(); ++i)
        {
          sn.r.push_back(r[i]);
          sn.sigma_n.push_back(e.contact.pressure[i]);
          sn.c.push_back(r[i] <= e.contact.radius ? kinetics.c0 * std::exp(interpolate(e.film.r, e.film.theta, r[i]))
                                                  : kinetics.c0);
          sn.J.push_back(e.J[i]);
          sn.surface_profile.push_back(e.profile[i]);
          sn.dissolved.push_back(w[i]);
        }
      result.profiles.push_back(sn);
      if (owner.snapshot_callback)
        owner.snapshot_callback(result.profiles.size() - 1, [&](const std::string &file) {
          grain->output_results(e.contact.nodal_force, e.contact.approach, file);
        });
    }

    void ContactEvolution::Implementation::write_checkpoint() const
    {
      if (owner.checkpoint_file.empty()) return;
      const std::string tmp = owner.checkpoint_file + ".tmp";
      {
        HDF5File h5(tmp, HDF5File::Mode::create);
        h5.write("/state/scalars",
                 {t, dt, m0, approach0, zone_radius, element_size, double(result.steps), double(result.rejected_steps),
                  double(result.remeshes), double(next_time_target), double(next_du_target)},
                 "mixed: t s, dt s, m0 m, approach0 m, zone m, h m, counters");
        h5.write("/state/r", grain->node_radii(), "m");
        h5.write("/state/dissolved", w, "m");
        write_evolution_datasets(h5, const_cast<EvolutionResult &>(result));
        h5.write("/profiles/count", {double(result.profiles.size())}, "1");
      }
      add_hdf5_content_checksum(tmp);
      std::rename(tmp.c_str(), owner.checkpoint_file.c_str());
    }

    void ContactEvolution::Implementation::read_checkpoint(const std::string &file)
    {
      const std::string what = "checkpoint '" + file + "'";
      verify_hdf5_content_checksum(file, what);
      try
        {
          read_checkpoint_content(file, what);
        }
      catch (const InputError &)
        {
          throw;
        }
      catch (const std::exception &e)
        {
          throw InputError(what + " cannot be read: " + e.what());
        }
    }

    void ContactEvolution::Implementation::read_checkpoint_content(const std::string &file, const std::string &what)
    {
      HDF5File h5(file, HDF5File::Mode::read_only);
      const std::vector<double> s = h5.read("/state/scalars");
      if (s.size() != 11) throw InputError(what + " is not a contact evolution checkpoint");
      for (const double x : s)
        if (!std::isfinite(x)) throw InputError(what + " holds a non-finite time, step or counter");
      if (!(s[0] >= 0. && s[1] > 0. && s[4] > 0. && s[5] > 0.) || s[6] < 0. || s[7] < 0. || s[8] < 0. ||
          s[6] != std::floor(s[6]) || s[7] != std::floor(s[7]) || s[8] != std::floor(s[8]))
        throw InputError(what + " is inconsistent (time, step size, mesh or counters out of range)");
      t = s[0], dt = s[1], m0 = s[2], approach0 = s[3];
      build_grain(s[4], s[5]);
      result.steps = s[6], result.rejected_steps = s[7], result.remeshes = s[8];
      next_time_target = s[9], next_du_target = s[10];
      w = h5.read("/state/dissolved");
      if (w.size() != grain->node_radii().size() ||
          max_abs_difference(h5.read("/state/r"), grain->node_radii()) > 1e-12 * p.geometry.grain_radius)
        throw InputError("checkpoint '" + file + "' does not match the mesh of these parameters (were Mesh settings changed?)");
      for (auto &[name, v] : result.series.columns()) *v = h5.read("/time_series/" + name);
      for (auto &[name, v] : result.series.columns())
        if (v->size() != result.series.time.size() || v->empty())
          throw InputError(what + " is inconsistent (time series of unequal length)");
      if (result.series.time.back() != t) throw InputError(what + " is inconsistent (series and state times differ)");
      const double count = h5.read("/profiles/count").at(0);
      if (!(count >= 0. && count <= 1e4 && count == std::floor(count))) throw InputError(what + " has an invalid profile count");
      const unsigned int n = count;
      for (unsigned int k = 0; k < n; ++k)
        {
          ProfileSnapshot sn;
          const std::string g = "/profiles/" + std::to_string(k);
          sn.time = h5.read(g + "/time")[0];
          sn.delta_u = h5.read(g + "/delta_u")[0];
          sn.r = h5.read(g + "/r");
          sn.sigma_n = h5.read(g + "/sigma_n");
          sn.c = h5.read(g + "/c");
          sn.J = h5.read(g + "/J");
          sn.surface_profile = h5.read(g + "/surface_profile");
          sn.dissolved = h5.read(g + "/dissolved");
          result.profiles.push_back(sn);
        }
    }

    void ContactEvolution::Implementation::fail(const std::string &what) const
    {
      write_checkpoint();
      std::ostringstream msg;
      msg << what << " at t = " << t << " s (step " << result.steps << ", Delta u = "
          << (result.series.delta_u.empty() ? 0. : result.series.delta_u.back()) << " m)";
      if (!owner.checkpoint_file.empty())
        msg << "; checkpoint written to " << owner.checkpoint_file << ": change the advised setting and continue with --resume";
      throw ConvergenceError(msg.str());
    }

    EvolutionResult ContactEvolution::Implementation::run()
    {
      dealii::Timer timer;
      const double R = p.geometry.grain_radius, share = p.geometry.dissolution_share(), rho_s = kinetics.solid_density;
      std::vector<double> du_targets = p.profile_delta_u, time_targets = p.profile_times;
      std::sort(du_targets.begin(), du_targets.end());
      std::sort(time_targets.begin(), time_targets.end());

      Evaluation current;
      if (owner.resume_file.empty())
        {
          const ContactState initial = digby_from_force(p.geometry, p.material, p.normal_force);
          if (initial.radius > 0.5 * R)
            throw InputError("Evolution/Normal force " + std::to_string(p.normal_force) +
                             " N gives an initial contact radius > 0.5 R: outside small-strain contact theory");
          remesh_for(initial.radius);
          result.remeshes = 0;
          // The initial flat a0: the sphere truncated at the height of the flat.
          const double z0 = sphere_cap_height(R, p.geometry.initial_flat_radius);
          for (std::size_t i = 0; i < w.size(); ++i)
            w[i] = std::max(0., z0 - sphere_cap_height(R, grain->node_radii()[i]));
          current = evaluate(w, nullptr);
          m0 = current.lowest_point;
          approach0 = p.geometry.approach_factor() * current.contact.approach;
          record(current, 0., 0);
        }
      else
        {
          read_checkpoint(owner.resume_file);
          current = evaluate(w, nullptr);
        }

      unsigned int consecutive_rejections = 0;
      while (true)
        {
          const double du = result.series.delta_u.back();
          while (next_du_target < du_targets.size() && du >= du_targets[next_du_target] * R - 1e-15 * R)
            {
              snapshot(current);
              ++next_du_target;
            }
          if (du >= p.stop_delta_u * R) { result.stop_reason = "stop Delta u"; break; }
          if (t >= p.final_time * (1. - 1e-14)) { result.stop_reason = "final time"; break; }
          if (result.steps >= p.max_steps) { result.stop_reason = "maximum number of steps"; break; }
          if (result.steps > 0 && result.steps % p.checkpoint_interval == 0 && consecutive_rejections == 0)
            write_checkpoint();

          // The step: explicit predictor, then fixed-point iterations of backward Euler.
          const double sc = scale(current);
          double J_max = 0.;
          for (const double j : current.J) J_max = std::max(J_max, j);
          if (!(J_max > 0.)) fail("the contact stopped dissolving (max J <= 0)");
          if (dt <= 0.)
            dt = p.initial_time_step > 0. ? p.initial_time_step : 0.5 * p.max_increment * sc * rho_s / (share * J_max);
          double step = std::min(dt, p.final_time - t);
          bool hits_time_target = false;
          if (next_time_target < time_targets.size() && t + step >= time_targets[next_time_target])
            {
              step = time_targets[next_time_target] - t;
              hits_time_target = true;
            }

          std::vector<double> w_new(w.size());
          for (std::size_t i = 0; i < w.size(); ++i) w_new[i] = w[i] + step * share * current.J[i] / rho_s;
          Evaluation next;
          bool converged = false;
          unsigned int it = 0;
          std::string failure;
          try
            {
              const Evaluation *guess = &current;
              for (it = 1; it <= p.max_fixed_point_iterations; ++it)
                {
                  next = evaluate(w_new, guess);
                  guess = &next;
                  std::vector<double> w_next(w.size());
                  for (std::size_t i = 0; i < w.size(); ++i) w_next[i] = w[i] + step * share * next.J[i] / rho_s;
                  const double change = max_abs_difference(w_next, w_new);
                  w_new.swap(w_next);
                  if (change <= p.fixed_point_tolerance * sc) { converged = true; break; }
                }
              if (!converged) failure = "the elasticity-film coupling (fixed point) did not converge";
            }
          catch (const ConvergenceError &e)
            {
              failure = e.what();
            }
          catch (const InputError &e)
            {
              failure = e.what();  // e.g. the contact no longer resolved by the mesh
            }

          double increment = 0., error = 0.;
          if (converged)
            {
              increment = max_abs_difference(w_new, w);
              for (std::size_t i = 0; i < w.size(); ++i)
                error = std::max(error, 0.5 * step * share * std::abs(next.J[i] - current.J[i]) / rho_s);
            }
          const double inc_ratio = increment / (p.max_increment * sc), err_ratio = error / (p.error_tolerance * sc);
          if (!converged || inc_ratio > 1.5 || err_ratio > 1.)
            {
              ++result.rejected_steps;
              if (++consecutive_rejections > 15)
                fail("15 consecutive time steps rejected (" + (failure.empty() ? std::string("error control") : failure) +
                     "); reduce 'Time stepping/Maximum increment' or increase 'Mesh/Elements per contact radius'");
              dt = step * (converged ? std::clamp(0.9 / std::max(inc_ratio, std::sqrt(err_ratio)), 0.2, 0.5) : 0.25);
              continue;
            }
          consecutive_rejections = 0;
          ++result.steps;
          t += step;
          w = w_new;
          // A fresh evaluation at the accepted state (no guesses): the continuation depends on
          // (w, t, dt) only, so that --resume reproduces an uninterrupted run exactly.
          current = evaluate(w, nullptr);
          record(current, step, it);
          if (hits_time_target)
            {
              snapshot(current);
              ++next_time_target;
            }
          const double grow = 0.9 / std::max({inc_ratio, std::sqrt(err_ratio), 0.45});
          dt = (hits_time_target ? std::max(dt, step) : step) * std::min(grow, 2.);
          if (owner.progress)
            owner.progress->update(t, result.series.delta_u.back() / R,
                                   std::min(1., result.series.delta_u.back() / (p.stop_delta_u * R)));
          if (current.contact.radius > p.remesh_fraction * zone_radius)
            {
              remesh_for(current.contact.radius);
              current = evaluate(w, nullptr);
            }
        }
      write_checkpoint();
      result.wall_seconds = timer.wall_time();
      return result;
    }

    void write_evolution_datasets(HDF5File &h5, EvolutionResult &r)
    {
      for (const auto &[name, v] : r.series.columns())
        h5.write("/time_series/" + name, *v, EvolutionSeries::units(name));
      for (std::size_t k = 0; k < r.profiles.size(); ++k)
        {
          const ProfileSnapshot &s = r.profiles[k];
          const std::string g = "/profiles/" + std::to_string(k);
          h5.write(g + "/time", {s.time}, "s");
          h5.write(g + "/delta_u", {s.delta_u}, "m");
          h5.write(g + "/r", s.r, "m");
          h5.write(g + "/sigma_n", s.sigma_n, "Pa");
          h5.write(g + "/c", s.c, "1");
          h5.write(g + "/J", s.J, "kg/(m^2 s)");
          h5.write(g + "/surface_profile", s.surface_profile, "m");
          h5.write(g + "/dissolved", s.dissolved, "m");
        }
    }

    ContactEvolution::ContactEvolution(const EvolutionParameters &p) : parameters(p) { parameters.validate(); }
    ContactEvolution::~ContactEvolution() = default;

    EvolutionResult ContactEvolution::run()
    {
      Implementation impl(parameters, *this);
      return impl.run();
    }

    EvolutionResult run_contact_evolution(const EvolutionParameters &parameters)
    {
      ContactEvolution evolution(parameters);
      return evolution.run();
    }
  }  // namespace contact_fem
}  // namespace pscreep
