#include "contact_evolution.h"

#include "step_controller.h"
#include "surface_profile.h"

#include "../common/hdf5_checksum.h"
#include "../common/hdf5_file.h"
#include "../common/input_error.h"
#include "../common/progress.h"
#include "../common/resume.h"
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

    /// One attempted backward-Euler step: the dissolved thickness it reached, the evaluation
    /// there, and what the step controller needs to know about it.
    struct StepAttempt
    {
      double step = 0.;
      bool hits_time_target = false;  // shortened to end at an output time
      std::vector<double> w;
      Evaluation next;
      unsigned int iterations = 0;
      StepMeasurement measurement;
      std::string failure;  // why the fixed point failed, if it did
    };

    class ContactEvolution::Implementation
    {
    public:
      Implementation(const EvolutionParameters &p_, ContactEvolution &owner_)
          : p(p_), owner(owner_), kinetics(p.material.kinetics(p.temperature, p.retardation_fr)),
            film(kinetics, p.film), du_targets(sorted(p.profile_delta_u)), time_targets(sorted(p.profile_times))
      {
      }

      EvolutionResult run();

    private:
      const EvolutionParameters &p;
      ContactEvolution &owner;
      const ContactKinetics kinetics;
      const FilmDiffusion film;
      const laws::Eq7RateLaw eq7;                          // default coefficients: the raw material of the calibration
      const std::vector<double> du_targets, time_targets;  // profile outputs, sorted

      std::unique_ptr<ElasticGrain> grain;
      std::unique_ptr<SurfaceContact> contact;
      double zone_radius = 0., element_size = 0.;
      std::vector<double> w;       // dissolved thickness of the modelled grain at the nodes, m
      std::vector<double> w_mesh;  // the w whose shape the elastic body has (Follow dissolved surface)
      double t = 0., dt = 0., m0 = 0., approach0 = 0.;
      unsigned int next_time_target = 0, next_du_target = 0, consecutive_rejections = 0;
      StepController controller;
      EvolutionResult result;

      static std::vector<double> sorted(std::vector<double> v)
      {
        std::sort(v.begin(), v.end());
        return v;
      }

      // The steps of run().
      Evaluation start_from_initial_contact();
      Evaluation start_from_checkpoint();
      void write_due_delta_u_profiles(const Evaluation &current);
      bool stop_criterion_reached();
      void write_checkpoint_if_due() const;
      StepAttempt plan_step(const Evaluation &current);
      void solve_backward_euler(const Evaluation &current, StepAttempt &attempt) const;
      void iterate_fixed_point(const Evaluation &current, StepAttempt &attempt) const;
      void measure_step(const Evaluation &current, StepAttempt &attempt) const;
      void reject(const StepAttempt &attempt);
      void accept(Evaluation &current, StepAttempt &attempt);
      void report_progress() const;
      void remesh_if_needed(Evaluation &current);
      void follow_surface_if_needed(Evaluation &current);
      void follow_surface(const std::vector<double> &dissolved);

      void build_grain(double zone, double h);
      void remesh_for(double a);
      Evaluation evaluate(const std::vector<double> &w, const Evaluation *guess) const;
      std::vector<double> backward_euler_update(double step, const std::vector<double> &J) const;
      double scale(const Evaluation &e) const  // a^2/R, m
      {
        return e.contact.radius * e.contact.radius / p.geometry.grain_radius;
      }
      void record(const Evaluation &e, double step, unsigned int fixed_point_iterations);
      void snapshot(const Evaluation &e);
      void write_checkpoint() const;
      void read_checkpoint(const std::string &file);
      void read_checkpoint_content(const std::string &file, const std::string &what);
      /// The dissolved shape the checkpointed body had (Follow dissolved surface), restored.
      void read_followed_surface(const HDF5File &h5, const std::string &what);
      [[noreturn]] void fail(const std::string &what) const;
    };

    void ContactEvolution::Implementation::build_grain(double zone, double h)
    {
      MeshRefinement m;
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
      const MeshRefinement s = p.mesh.for_contact_radius(R, a_mesh);
      if (s.zone_radius < 1.05 * a)
        throw ConvergenceError(
          "the contact (a = " + std::to_string(a) +
          " m) outgrew the largest refined zone (0.8 R): lower 'Time stepping/Stop contact radius'");
      const std::vector<double> old_r = grain ? grain->node_radii() : std::vector<double>(), old_w = w;
      build_grain(s.zone_radius, s.surface_element_size);
      w.assign(grain->node_radii().size(), 0.);
      if (!old_r.empty())
        for (std::size_t i = 0; i < w.size(); ++i)
          w[i] = grain->node_radii()[i] <= old_r.back() ? interpolate(old_r, old_w, grain->node_radii()[i]) : 0.;
      ++result.remeshes;
    }

    Evaluation ContactEvolution::Implementation::evaluate(const std::vector<double> &w_, const Evaluation *guess) const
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
        std::vector<double> scalars = {t,
                                       dt,
                                       m0,
                                       approach0,
                                       zone_radius,
                                       element_size,
                                       double(result.steps),
                                       double(result.rejected_steps),
                                       double(result.remeshes),
                                       double(next_time_target),
                                       double(next_du_target)};
        for (const double x : controller.state()) scalars.push_back(x);
        h5.write("/state/scalars", scalars,
                 "mixed: t s, dt s, m0 m, approach0 m, zone m, h m, counters, step controller history");
        h5.write("/state/r", grain->node_radii(), "m");
        h5.write("/state/dissolved", w, "m");
        if (p.mesh.follow_dissolved_surface)
          {
            h5.write("/state/mesh_dissolved", w_mesh, "m");
            h5.write("/state/surface_updates", {double(result.surface_updates)}, "1");
          }
        write_evolution_datasets(h5, const_cast<EvolutionResult &>(result));
        h5.write("/profiles/count", {double(result.profiles.size())}, "1");
        if (!owner.parameters_key.empty()) write_checkpoint_identity(h5, owner.parameters_key, result.steps);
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
      if (s.size() != 11 + StepController::state_size)
        throw InputError(what + " is not a contact evolution checkpoint of this version");
      for (const double x : s)
        if (!std::isfinite(x)) throw InputError(what + " holds a non-finite time, step or counter");
      if (!(s[0] >= 0. && s[1] > 0. && s[4] > 0. && s[5] > 0.) || s[6] < 0. || s[7] < 0. || s[8] < 0. ||
          s[6] != std::floor(s[6]) || s[7] != std::floor(s[7]) || s[8] != std::floor(s[8]))
        throw InputError(what + " is inconsistent (time, step size, mesh or counters out of range)");
      t = s[0], dt = s[1], m0 = s[2], approach0 = s[3];
      build_grain(s[4], s[5]);
      result.steps = s[6], result.rejected_steps = s[7], result.remeshes = s[8];
      next_time_target = s[9], next_du_target = s[10];
      controller.set_state(std::vector<double>(s.begin() + 11, s.end()));
      w = h5.read("/state/dissolved");
      require_finite_field(w, what, "/state/dissolved");
      if (w.size() != grain->node_radii().size() ||
          max_abs_difference(h5.read("/state/r"), grain->node_radii()) > 1e-12 * p.geometry.grain_radius)
        throw InputError("checkpoint '" + file +
                         "' does not match the mesh of these parameters (were Mesh settings changed?)");
      read_followed_surface(h5, what);
      for (auto &[name, v] : result.series.columns()) *v = h5.read("/time_series/" + name);
      for (auto &[name, v] : result.series.columns())
        {
          if (v->size() != result.series.time.size() || v->empty())
            throw InputError(what + " is inconsistent (time series of unequal length)");
          require_finite_field(*v, what, "/time_series/" + std::string(name));
        }
      if (result.series.time.back() != t) throw InputError(what + " is inconsistent (series and state times differ)");
      const double count = h5.read("/profiles/count").at(0);
      if (!(count >= 0. && count <= 1e4 && count == std::floor(count)))
        throw InputError(what + " has an invalid profile count");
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
          for (const auto *v : {&sn.r, &sn.sigma_n, &sn.c, &sn.J, &sn.surface_profile, &sn.dissolved})
            require_finite_field(*v, what, g);
          require_finite_field({sn.time, sn.delta_u}, what, g);
          result.profiles.push_back(sn);
        }
    }

    void ContactEvolution::Implementation::read_followed_surface(const HDF5File &h5, const std::string &what)
    {
      const bool followed = h5.exists("/state/mesh_dissolved");
      if (followed != p.mesh.follow_dissolved_surface)
        throw InputError(what + (followed ? " was written with" : " was written without") +
                         " 'Mesh/Follow dissolved surface'; resume it with the same setting");
      if (!followed) return;
      const std::vector<double> shape = h5.read("/state/mesh_dissolved");
      require_finite_field(shape, what, "/state/mesh_dissolved");
      if (shape.size() != w.size()) throw InputError(what + " is inconsistent (dissolved shape of the mesh)");
      follow_surface(shape);
      result.surface_updates = h5.read("/state/surface_updates").at(0);
    }

    void ContactEvolution::Implementation::fail(const std::string &what) const
    {
      write_checkpoint();
      std::ostringstream msg;
      msg << what << " at t = " << t << " s (step " << result.steps
          << ", Delta u = " << (result.series.delta_u.empty() ? 0. : result.series.delta_u.back()) << " m)";
      if (!owner.checkpoint_file.empty())
        msg << "; checkpoint written to " << owner.checkpoint_file
            << ": change the advised setting and continue with --resume";
      throw ConvergenceError(msg.str());
    }

    // The algorithm: from the initial contact (or a checkpoint), backward-Euler steps of the
    // dissolved thickness, each accepted or retried by the step controller, until Delta u,
    // the final time or the step count is reached.
    EvolutionResult ContactEvolution::Implementation::run()
    {
      dealii::Timer timer;
      Evaluation current = owner.resume_file.empty() ? start_from_initial_contact() : start_from_checkpoint();
      while (true)
        {
          write_due_delta_u_profiles(current);
          if (stop_criterion_reached()) break;
          write_checkpoint_if_due();

          StepAttempt attempt = plan_step(current);
          solve_backward_euler(current, attempt);
          measure_step(current, attempt);
          if (!StepController::acceptable(attempt.measurement))
            {
              reject(attempt);
              continue;
            }
          accept(current, attempt);
          report_progress();
          remesh_if_needed(current);
          follow_surface_if_needed(current);
        }
      write_checkpoint();
      result.wall_seconds = timer.wall_time();
      return result;
    }

    Evaluation ContactEvolution::Implementation::start_from_initial_contact()
    {
      const double R = p.geometry.grain_radius;
      const ContactState initial = digby_from_force(p.geometry, p.material, p.normal_force);
      if (initial.radius > 0.5 * R)
        throw InputError("Evolution/Normal force " + std::to_string(p.normal_force) +
                         " N gives an initial contact radius > 0.5 R: outside small-strain contact theory");
      remesh_for(initial.radius);
      result.remeshes = 0;
      // The initial flat a0: the sphere truncated at the height of the flat.
      const double z0 = sphere_cap_height(R, p.geometry.initial_flat_radius);
      for (std::size_t i = 0; i < w.size(); ++i) w[i] = std::max(0., z0 - sphere_cap_height(R, grain->node_radii()[i]));
      if (p.mesh.follow_dissolved_surface) follow_surface(w);
      const Evaluation e = evaluate(w, nullptr);
      m0 = e.lowest_point;
      approach0 = p.geometry.approach_factor() * e.contact.approach;
      record(e, 0., 0);
      return e;
    }

    Evaluation ContactEvolution::Implementation::start_from_checkpoint()
    {
      read_checkpoint(owner.resume_file);
      return evaluate(w, nullptr);
    }

    void ContactEvolution::Implementation::write_due_delta_u_profiles(const Evaluation &current)
    {
      const double du = result.series.delta_u.back(), R = p.geometry.grain_radius;
      while (next_du_target < du_targets.size() && du >= du_targets[next_du_target] * R - 1e-15 * R)
        {
          snapshot(current);
          ++next_du_target;
        }
    }

    bool ContactEvolution::Implementation::stop_criterion_reached()
    {
      const double R = p.geometry.grain_radius;
      if (result.series.delta_u.back() >= p.stop_delta_u * R) result.stop_reason = "stop Delta u";
      else if (result.series.contact_radius.back() >= p.stop_contact_radius * R)
        result.stop_reason = "stop contact radius";
      else if (t >= p.final_time * (1. - 1e-14)) result.stop_reason = "final time";
      else if (result.steps >= p.max_steps) result.stop_reason = "maximum number of steps";
      return !result.stop_reason.empty();
    }

    void ContactEvolution::Implementation::write_checkpoint_if_due() const
    {
      if (result.steps > 0 && result.steps % p.checkpoint_interval == 0 && consecutive_rejections == 0)
        write_checkpoint();
    }

    // The step size: the controller's dt (the first one from the increment bound with the
    // explicit rate), shortened to end at the final time or at the next output time.
    StepAttempt ContactEvolution::Implementation::plan_step(const Evaluation &current)
    {
      const double J_max = *std::max_element(current.J.begin(), current.J.end());
      if (!(J_max > 0.)) fail("the contact stopped dissolving (max J <= 0)");
      if (dt <= 0.)
        dt = p.initial_time_step > 0. ? p.initial_time_step
                                      : 0.5 * p.max_increment * scale(current) * kinetics.solid_density /
                                          (p.geometry.dissolution_share() * J_max);
      StepAttempt attempt;
      attempt.step = std::min(dt, p.final_time - t);
      if (next_time_target < time_targets.size() && t + attempt.step >= time_targets[next_time_target])
        {
          attempt.step = time_targets[next_time_target] - t;
          attempt.hits_time_target = true;
        }
      return attempt;
    }

    std::vector<double> ContactEvolution::Implementation::backward_euler_update(double step,
                                                                                const std::vector<double> &J) const
    {
      const double f = step * p.geometry.dissolution_share() / kinetics.solid_density;
      std::vector<double> w_new(w.size());
      for (std::size_t i = 0; i < w.size(); ++i) w_new[i] = w[i] + f * J[i];
      return w_new;
    }

    // Explicit predictor, then the fixed point of backward Euler; a solver failure (or the
    // contact leaving the mesh) makes the attempt unconverged, to be retried smaller.
    void ContactEvolution::Implementation::solve_backward_euler(const Evaluation &current, StepAttempt &attempt) const
    {
      attempt.w = backward_euler_update(attempt.step, current.J);
      try
        {
          iterate_fixed_point(current, attempt);
        }
      catch (const ConvergenceError &e)
        {
          attempt.failure = e.what();
        }
      catch (const InputError &e)
        {
          attempt.failure = e.what();  // e.g. the contact no longer resolved by the mesh
        }
    }

    // w <- w^n + dt s J(w) / rho_s until the change is below the tolerance. The contraction
    // factor is the geometric mean of the ratios of successive changes; the iteration stops
    // early when the changes have grown three times in a row (it diverges: the step is too long).
    void ContactEvolution::Implementation::iterate_fixed_point(const Evaluation &current, StepAttempt &a) const
    {
      StepMeasurement &m = a.measurement;
      const double tolerance = p.fixed_point_tolerance * scale(current);
      const Evaluation *guess = &current;
      std::vector<double> changes;
      for (a.iterations = 1; a.iterations <= p.max_fixed_point_iterations; ++a.iterations)
        {
          a.next = evaluate(a.w, guess);
          guess = &a.next;
          std::vector<double> w_next = backward_euler_update(a.step, a.next.J);
          changes.push_back(max_abs_difference(w_next, a.w));
          a.w.swap(w_next);
          if (changes.size() > 1 && changes.front() > 0.)
            m.contraction = std::pow(changes.back() / changes.front(), 1. / (changes.size() - 1));
          if (changes.back() <= tolerance)
            {
              m.converged = true;
              return;
            }
          const std::size_t n = changes.size();
          if (n >= 4 && changes[n - 1] > changes[n - 2] && changes[n - 2] > changes[n - 3] &&
              changes[n - 3] > changes[n - 4])
            {
              m.diverging = true;
              break;
            }
        }
      a.failure = m.diverging ? "the elasticity-film coupling (fixed point) diverged"
                              : "the elasticity-film coupling (fixed point) did not converge";
    }

    // The increment and the local error of backward Euler, dt/2 |J^{n+1} - J^n| s / rho_s,
    // as ratios to their bounds.
    void ContactEvolution::Implementation::measure_step(const Evaluation &current, StepAttempt &a) const
    {
      StepMeasurement &m = a.measurement;
      if (!m.converged) return;
      const double sc = scale(current), f = 0.5 * a.step * p.geometry.dissolution_share() / kinetics.solid_density;
      double error = 0.;
      for (std::size_t i = 0; i < w.size(); ++i) error = std::max(error, f * std::abs(a.next.J[i] - current.J[i]));
      m.increment_ratio = max_abs_difference(a.w, w) / (p.max_increment * sc);
      m.error_ratio = error / (p.error_tolerance * sc);
    }

    void ContactEvolution::Implementation::reject(const StepAttempt &a)
    {
      ++result.rejected_steps;
      if (++consecutive_rejections > 15)
        fail("15 consecutive time steps rejected (" + (a.failure.empty() ? std::string("error control") : a.failure) +
             "); reduce 'Time stepping/Maximum increment' or increase 'Mesh/Elements per contact radius'");
      dt = controller.after_reject(a.step, a.measurement);
    }

    void ContactEvolution::Implementation::accept(Evaluation &current, StepAttempt &a)
    {
      consecutive_rejections = 0;
      ++result.steps;
      t += a.step;
      w.swap(a.w);
      // A fresh evaluation at the accepted state (no guesses): the continuation depends on
      // (w, t, dt, controller history) only, so that --resume reproduces an uninterrupted run exactly.
      current = evaluate(w, nullptr);
      record(current, a.step, a.iterations);
      if (a.hits_time_target)
        {
          snapshot(current);
          ++next_time_target;
        }
      dt = controller.after_accept(a.step, a.hits_time_target ? std::max(dt, a.step) : a.step, a.measurement);
    }

    void ContactEvolution::Implementation::report_progress() const
    {
      if (!owner.progress) return;
      const double du = result.series.delta_u.back() / p.geometry.grain_radius;
      owner.progress->update(t, du, std::min(1., du / p.stop_delta_u));
    }

    void ContactEvolution::Implementation::remesh_if_needed(Evaluation &current)
    {
      const double a = current.contact.radius;
      if (a <= p.remesh_fraction * zone_radius) return;
      // At the largest zone a new mesh has the same zone and coarser elements: keep this one.
      const bool zone_at_largest =
        p.mesh.for_contact_radius(p.geometry.grain_radius, 1.25 * a).zone_radius <= zone_radius;
      if (zone_at_largest && a < zone_radius / 1.05) return;
      remesh_for(a);
      if (p.mesh.follow_dissolved_surface) follow_surface(w);
      current = evaluate(w, nullptr);
    }

    void ContactEvolution::Implementation::follow_surface_if_needed(Evaluation &current)
    {
      if (!p.mesh.follow_dissolved_surface || w_mesh.size() != w.size() ||
          max_abs_difference(w, w_mesh) <= p.mesh.surface_update * scale(current))
        return;
      follow_surface(w);
      current = evaluate(w, nullptr);
    }

    void ContactEvolution::Implementation::follow_surface(const std::vector<double> &dissolved)
    {
      grain->follow_dissolved_surface(dissolved);
      w_mesh = dissolved;
      ++result.surface_updates;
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
