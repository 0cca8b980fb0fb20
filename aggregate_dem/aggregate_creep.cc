#include "aggregate_creep.h"

#include "pack_io.h"

#include "../common/hdf5_file.h"
#include "../common/hdf5_checksum.h"
#include "../common/input_error.h"
#include "../common/physical_ranges.h"
#include "../common/parameters.h"
#include "../common/progress.h"
#include "../common/resume.h"
#include "../common/run_directory.h"
#include "../common/test_hooks.h"

#include <deal.II/base/parameter_handler.h>

#include <algorithm>
#include <cmath>
#include <csignal>
#include <iostream>
#include <sstream>

namespace pscreep::aggregate_dem
{
  namespace
  {
    // Version 2 adds the equilibrium counters (summary.json reports the same counts after a
    // resume), 3 the parameters key and the run record.
    constexpr const char *checkpoint_format = "pscreep aggregate creep checkpoint 4";
  }  // namespace

  CreepParameters::CreepParameters()
  {
    // Chosen by a convergence study of the default pack (docs/aggregate_dem.md): the reported
    // times agree with those of max-norm 1e-4 / 1e-12 m to 1e-4, at a quarter of the steps.
    integrator.relative_tolerance = 1e-3;
    integrator.absolute_tolerance = 1e-10;
    integrator.error_norm = CreepIntegrator::Parameters::Norm::rms;
  }

  void CreepParameters::add_parameters(dealii::ParameterHandler &prm)
  {
    using dealii::Patterns::Double;
    using dealii::Patterns::Integer;
    prm.enter_subsection("Creep");
    add_parameter(prm, "Confining pressure", confining_pressure, "Pa",
                  "p_c, held constant (> 0): on the oedometric path sigma_v, on the triaxial and strain_rate "
                  "paths sigma_3 (Loading/Path).",
                  Double());
    add_parameter(prm, "Temperature", temperature, "K", "T.", Double());
    add_parameter(prm, "Film retardation f_r", retardation, "-",
                  "D = f_r D_m in the contact film (1: fast diffusion, 1e-3: slow).", Double());
    add_parameter(prm, "Loading increments", loading_increments, "-",
                  "Equal pressure increments from the stress-free prepared pack to p_c before the creep.", Integer(1));
    add_parameter(prm, "Stop porosity", stop_porosity, "-", "The run stops when the porosity reaches this.", Double());
    add_parameter(prm, "Stop strain", stop_strain, "-", "... or when eps = 1 - L/L0 reaches this.", Double());
    add_parameter(prm, "Final time", final_time, "s", "... or at this time.", Double());
    add_parameter(prm, "Maximum number of steps", max_steps, "-", "... or after this many accepted steps.", Integer(1));
    add_parameter(prm, "Report strains", report_strains, "-",
                  "Strains at which summary.json reports the time (time_at_strain).", dealii::Patterns::Anything());
    add_parameter(prm, "Report porosities", report_porosities, "-",
                  "Porosities at which summary.json reports the time (time_at_porosity).",
                  dealii::Patterns::Anything());
    add_parameter(prm, "Relative tolerance", integrator.relative_tolerance, "-",
                  "Local error tolerance of the Bogacki-Shampine 3(2) pair on every Delta u.", Double());
    add_parameter(prm, "Absolute tolerance", integrator.absolute_tolerance, "m",
                  "Error floor on Delta u (young contacts); it also sets the first step.", Double());
    add_parameter(prm, "Error norm", integrator.error_norm,
                  {{"max", CreepIntegrator::Parameters::Norm::max}, {"rms", CreepIntegrator::Parameters::Norm::rms}},
                  "-",
                  "Norm of the scaled local error over the contacts: max (every Delta u within its "
                  "tolerance) or rms (root mean square).");
    add_parameter(
      prm, "Checkpoint interval", checkpoint_interval, "steps",
      "checkpoint.h5 (atomic replacement) every this many accepted steps; 0: none. Resume with --resume DIR.",
      Integer(0));
    add_parameter(prm, "Snapshot interval", snapshot_interval, "steps",
                  "snapshot_<step>.h5 every this many accepted steps; 0: only the initial and final states.",
                  Integer(0));
    add_parameter(prm, "VTP snapshots", vtp_snapshots, "-", "Also write spheres/contacts VTP files at every snapshot.");
    prm.leave_subsection();
  }

  void CreepParameters::validate() const
  {
    report_strains.check("Creep/Report strains");
    report_porosities.check("Creep/Report porosities");
    require_pressure("Creep/Confining pressure", confining_pressure);
    require_temperature("Creep/Temperature", temperature);
    require_retardation("Creep/Film retardation f_r", retardation);
    require_count("Creep/Loading increments", loading_increments, 1000);
    require_range("Creep/Stop porosity", stop_porosity, 0., 1., "in [0, 1)");
    if (!(stop_strain > 0. && stop_strain < 1.)) throw_out_of_range("Creep/Stop strain", stop_strain, "in (0, 1)");
    require_positive("Creep/Final time", final_time, "s");
    require_positive("Creep/Relative tolerance", integrator.relative_tolerance, "");
    require_positive("Creep/Absolute tolerance", integrator.absolute_tolerance, "m");
    for (double e : report_strains)
      if (!(e > 0. && e < 1.)) throw_out_of_range("Creep/Report strains", e, "in (0, 1)");
    for (double p : report_porosities)
      if (!(p > 0. && p < 1.)) throw_out_of_range("Creep/Report porosities", p, "in (0, 1)");
  }

  const std::vector<std::pair<std::string, std::string>> &CreepSeries::names_and_units()
  {
    static const std::vector<std::pair<std::string, std::string>> n{{"time", "s"},
                                                                    {"strain", "1"},
                                                                    {"strain_x", "1"},
                                                                    {"strain_y", "1"},
                                                                    {"volumetric_strain", "1"},
                                                                    {"porosity", "1"},
                                                                    {"box_x", "m"},
                                                                    {"box_y", "m"},
                                                                    {"box_z", "m"},
                                                                    {"time_step", "s"},
                                                                    {"equilibrium_iterations", "1"},
                                                                    {"coordination", "1"},
                                                                    {"coordination_without_rattlers", "1"},
                                                                    {"rattlers", "1"},
                                                                    {"contacts", "1"},
                                                                    {"new_contacts", "1"},
                                                                    {"grain_grain/N_mean", "N"},
                                                                    {"grain_grain/N_std", "N"},
                                                                    {"grain_grain/a_mean", "m"},
                                                                    {"grain_grain/a_std", "m"},
                                                                    {"grain_wall/N_mean", "N"},
                                                                    {"grain_wall/N_std", "N"},
                                                                    {"grain_wall/a_mean", "m"},
                                                                    {"grain_wall/a_std", "m"},
                                                                    {"N_mean", "N"},
                                                                    {"N_std", "N"},
                                                                    {"p_x", "Pa"},
                                                                    {"p_y", "Pa"},
                                                                    {"p_z", "Pa"},
                                                                    {"K0", "1"}};
    return n;
  }

  void CreepSeries::push(double t, const Eigen::Vector3d &strain, double volumetric_strain, double dt,
                         unsigned int iterations, unsigned long new_contacts, const PackStatistics &s)
  {
    const double v[] = {t,
                        strain[2],
                        strain[0],
                        strain[1],
                        volumetric_strain,
                        s.porosity,
                        s.box[0],
                        s.box[1],
                        s.box[2],
                        dt,
                        double(iterations),
                        s.coordination,
                        s.coordination_without_rattlers,
                        double(s.n_rattlers),
                        double(s.n_contacts),
                        double(new_contacts),
                        s.N_grain_grain.mean,
                        s.N_grain_grain.std,
                        s.a_grain_grain.mean,
                        s.a_grain_grain.std,
                        s.N_grain_wall.mean,
                        s.N_grain_wall.std,
                        s.a_grain_wall.mean,
                        s.a_grain_wall.std,
                        s.N_all.mean,
                        s.N_all.std,
                        s.p_x,
                        s.p_y,
                        s.p_z,
                        0.5 * (s.p_x + s.p_y) / s.p_z};
    std::size_t k = 0;
    for (const auto &c : names_and_units()) columns[c.first].push_back(v[k++]);
  }

  AggregateCreep::AggregateCreep(const SpherePack &pack, const ContactMemoryMap &memory, const ContactLaw &law,
                                 const EquilibriumParameters &equilibrium, const RateLaw &rate_law,
                                 const ContactKinetics &kinetics, const CreepParameters &settings,
                                 const LoadingParameters &loading)
      : AggregateCreep(pack, memory, law, std::make_unique<QuasiStaticEquilibrium>(law, equilibrium), rate_law,
                       kinetics, settings, loading)
  {
  }

  AggregateCreep::AggregateCreep(const SpherePack &pack, const ContactMemoryMap &memory, const ContactLaw &law,
                                 std::unique_ptr<CreepEquilibrium> equilibrium, const RateLaw &rate_law,
                                 const ContactKinetics &kinetics, const CreepParameters &settings,
                                 const LoadingParameters &loading)
      : pack_(pack), memory_(memory), law_(law), equilibrium_(std::move(equilibrium)), rate_law_(rate_law),
        kinetics_(kinetics), settings_(settings), loading_(loading), kill_after_steps_(test_kill_after_steps()),
        integrator_([this](double t, const std::vector<double> &y, std::vector<double> &f) { rates(t, y, f); },
                    settings.integrator)
  {
    settings_.validate();
    loading_.validate();
    equilibrium_->set_box_axes(loading_.stress_axes());
  }

  double AggregateCreep::porosity_of(const SpherePack &p) const { return 1. - solid_volume(p, memory_) / p.volume(); }

  SpherePack AggregateCreep::equilibrium_at(const std::vector<double> &delta_u, double t)
  {
    memory_.set_dissolved(pack_, delta_u);
    SpherePack p;
    const double s = settings_.confining_pressure;
    const EquilibriumReport rep =
      equilibrium_on_path(loading_, p, s, equilibrium_->force_tolerance(), [&](SpherePack &q, double f) {
        // On the strain-rate path L_z(t) is prescribed: the reference (at the accepted time)
        // is strained to it; on the triaxial path f is the iterate.
        const double held = loading_.path == LoadingPath::strain_rate ? axial_length_at(t) / pack_.box[2] : f;
        return equilibrium_->solve_from_reference(q, memory_, Eigen::Vector3d(1., 1., held));
      });
    step_iterations_ += rep.iterations;
    equilibrium_iterations_ += rep.iterations;
    return p;
  }

  void AggregateCreep::rates(double t, const std::vector<double> &delta_u, std::vector<double> &dydt)
  {
    stage_pack_ = equilibrium_at(delta_u, t);
    contact_rates(stage_pack_, dydt);
  }

  void AggregateCreep::contact_rates(const SpherePack &p, std::vector<double> &dydt) const
  {
    dydt.assign(memory_.size(), 0.);
    std::size_t k = 0;
    for (const auto &e : memory_.entries())
      {
        const ContactForce c =
          evaluate_contact(p, memory_, law_, ContactMemoryMap::first(e.first), ContactMemoryMap::second(e.first));
        dydt[k++] =
          c.active() ? rate_law_.convergence_rate_at_flat(kinetics_, c.state.force, c.state.radius, c.law_flat) : 0.;
      }
  }

  void AggregateCreep::record(double t, double dt, const SpherePack &p)
  {
    series_.push(t, axis_strain_of(p), 1. - p.volume() / box0_.prod(), dt, step_iterations_, new_contacts_,
                 pack_statistics(p, memory_, find_contacts(p, memory_, law_)));
  }

  void AggregateCreep::setup()
  {
    equilibrium_->set_box_axes(loading_.loading_axes());
    const unsigned int m = settings_.loading_increments;
    for (unsigned int k = 1; k <= m; ++k)
      {
        const EquilibriumReport rep =
          stress_controlled_on_path(loading_, *equilibrium_, pack_, memory_, settings_.confining_pressure * k / m);
        equilibrium_iterations_ += rep.iterations;
      }
    // Contacts formed by the loading get their memory now: they are part of the initial state.
    remember_new_contacts(pack_, memory_, law_);
    box0_ = pack_.box;
    equilibrium_->set_box_axes(loading_.stress_axes());
    equilibrium_->set_reference_state(pack_, memory_, settings_.confining_pressure);
    integrator_.initialize(0., memory_.dissolved());
    record(0., 0., pack_);
  }

  void AggregateCreep::locate_reports(double e0, double phi0, double e1, double phi1)
  {
    const double t0 = integrator_.previous_time(), t1 = integrator_.time();
    const std::vector<double> accepted = integrator_.state();
    auto at = [&](double t) { return equilibrium_at(integrator_.interpolate(t), t); };
    for (double e : settings_.report_strains)
      if (!time_at_strain_.count(e) && e > e0 && e <= e1)
        time_at_strain_[e] = locate_crossing([&](double t) { return strain_of(at(t)) - e; }, t0, e0 - e, t1, e1 - e);
    for (double phi : settings_.report_porosities)
      if (!time_at_porosity_.count(phi) && phi < phi0 && phi >= phi1)
        time_at_porosity_[phi] =
          locate_crossing([&](double t) { return porosity_of(at(t)) - phi; }, t0, phi0 - phi, t1, phi1 - phi);
    memory_.set_dissolved(pack_, accepted);
  }

  void AggregateCreep::run(const std::string &checkpoint_file, ProgressReporter *progress,
                           const std::function<void(const std::string &)> &snapshot)
  {
    // A resumed run's initial snapshot is the earlier run's, written at its start.
    if (!resumed_) snapshot("initial");
    double e0 = series_.last("strain"), phi0 = series_.last("porosity");
    const double phi_start = series_.columns.at("porosity").front();
    // A criterion met by the loaded pack itself (or at a resume): a clean stop, not a step to
    // a crossing behind it.
    const std::string when = resumed_ ? " at the resume" : " at the start";
    if (stop_reason_.empty() && phi0 <= settings_.stop_porosity) stop_reason_ = "stop porosity already reached" + when;
    if (stop_reason_.empty() && e0 >= settings_.stop_strain) stop_reason_ = "stop strain already reached" + when;
    while (stop_reason_.empty())
      {
        if (integrator_.accepted_steps() >= settings_.max_steps)
          {
            stop_reason_ = "maximum number of steps";
            break;
          }
        step_iterations_ = 0;
        // Every stage of the step starts from the accepted state pack_ with its factorised
        // Hessian (predictor and chord steps). Set here, from exactly what a checkpoint holds,
        // so that a resumed run repeats the same arithmetic.
        equilibrium_->set_reference_state(pack_, memory_, settings_.confining_pressure);
        integrator_.step(settings_.final_time);
        // The last evaluation (FSAL stage) is the accepted state.
        memory_.set_dissolved(pack_, integrator_.state());
        const SpherePack accepted = stage_pack_;
        const double e1 = strain_of(accepted), phi1 = porosity_of(accepted);
        const double t0 = integrator_.previous_time(), t1 = integrator_.time();
        locate_reports(e0, phi0, e1, phi1);
        const bool stop_phi = phi1 <= settings_.stop_porosity, stop_eps = e1 >= settings_.stop_strain;
        if (stop_phi || stop_eps)
          {
            const double ts =
              stop_phi
                ? locate_crossing(
                    [&](double t) {
                      return porosity_of(equilibrium_at(integrator_.interpolate(t), t)) - settings_.stop_porosity;
                    },
                    t0, phi0 - settings_.stop_porosity, t1, phi1 - settings_.stop_porosity)
                : locate_crossing(
                    [&](double t) {
                      return strain_of(equilibrium_at(integrator_.interpolate(t), t)) - settings_.stop_strain;
                    },
                    t0, e0 - settings_.stop_strain, t1, e1 - settings_.stop_strain);
            pack_ = equilibrium_at(integrator_.interpolate(ts), ts);
            record(ts, ts - t0, pack_);
            stop_reason_ = stop_phi ? "stop porosity" : "stop strain";
            break;
          }
        pack_ = accepted;
        // Contacts that formed during the step join the state vector with Delta u = 0.
        const unsigned int added = remember_new_contacts(pack_, memory_, law_);
        if (added > 0)
          {
            new_contacts_ += added;
            // A remembered new contact has the state it had as an unremembered one (Delta u =
            // 0, the new-contact flat), so pack_ is still the equilibrium: only the rates of
            // the grown state are needed, not another solve.
            std::vector<double> y = memory_.dissolved(), f;
            contact_rates(pack_, f);
            integrator_.restore(t1, y, f, integrator_.next_step_size(), integrator_.accepted_steps(),
                                integrator_.rejected_steps());
          }
        record(t1, t1 - t0, pack_);
        e0 = e1;
        phi0 = phi1;
        if (t1 >= settings_.final_time) stop_reason_ = "final time";
        const unsigned long steps = integrator_.accepted_steps();
        if (settings_.snapshot_interval > 0 && steps % settings_.snapshot_interval == 0)
          snapshot("step_" + std::to_string(steps));
        if (!checkpoint_file.empty() && settings_.checkpoint_interval > 0 && steps % settings_.checkpoint_interval == 0)
          write_checkpoint(checkpoint_file);
        if (kill_after_steps_ > 0 && steps >= kill_after_steps_) std::raise(SIGKILL);
        if (progress)
          progress->update(t1, e1, std::clamp((phi_start - phi1) / (phi_start - settings_.stop_porosity), 0., 1.));
      }
    if (progress) progress->finish(series_.last("time"), series_.last("strain"));
    snapshot("final");
  }

  void AggregateCreep::write_time_series(HDF5File &h5, const std::string &g) const
  {
    for (const auto &c : CreepSeries::names_and_units())
      h5.write(g + "/" + c.first, series_.columns.at(c.first), c.second);
  }

  namespace
  {
    std::string key(double x)
    {
      std::ostringstream s;
      s << x;
      return s.str();
    }
    nlohmann::json times(const std::vector<double> &reports, const std::map<double, double> &found)
    {
      nlohmann::json j = nlohmann::json::object();
      for (double x : reports) j[key(x)] = found.count(x) ? nlohmann::json(found.at(x)) : nlohmann::json(nullptr);
      return j;
    }
  }  // namespace

  CreepConditions AggregateCreep::conditions() const
  {
    // The pack's own radii: dissolution truncates the spheres, it does not change r.
    // The isostatic path is the paper's "3d"; the others are named after their path.
    const std::string geometry =
      loading_.path == LoadingPath::isostatic ? "3d" : std::string("3d_") + loading_path_name(loading_.path);
    return {geometry, settings_.temperature, settings_.confining_pressure, settings_.retardation, pack_.mean_radius()};
  }

  nlohmann::json AggregateCreep::summary() const
  {
    nlohmann::json final_state = pack_statistics(pack_, memory_, contacts()).to_json();
    final_state["time"] = series_.last("time");
    final_state["strain"] = series_.last("strain");
    const Eigen::Vector3d e = axis_strain_of(pack_);
    final_state["strain_per_axis"] = {e[0], e[1], e[2]};
    final_state["volumetric_strain"] = series_.last("volumetric_strain");
    final_state["stress_per_axis"] = {series_.last("p_x"), series_.last("p_y"), series_.last("p_z")};
    if (loading_.path == LoadingPath::oedometric) final_state["K0"] = series_.last("K0");
    nlohmann::json s = {{"time_at_strain", times(settings_.report_strains.values, time_at_strain_)},
                        {"time_at_porosity", times(settings_.report_porosities.values, time_at_porosity_)},
                        {"initial_porosity", series_.columns.at("porosity").front()},
                        {"initial_box_lengths", {box0_[0], box0_[1], box0_[2]}},
                        {"final", final_state},
                        {"loading_path", loading_path_name(loading_.path)},
                        {"stop_reason", stop_reason_},
                        {"steps", integrator_.accepted_steps()},
                        {"rejected_steps", integrator_.rejected_steps()},
                        {"equilibrium_iterations", equilibrium_iterations_},
                        {"new_contacts", new_contacts_},
                        {"first_time_step", series_.size() > 1 ? series_.columns.at("time_step")[1] : 0.},
                        {"conditions", conditions_json(conditions())},
                        {"rate_law", rate_law_.description()}};
    if (box0_[0] == box0_[1] && box0_[1] == box0_[2]) s["initial_box_side"] = box0_[0];
    for (const auto &c : equilibrium_->work_counters()) s[c.first] = c.second;
    return s;
  }

  void AggregateCreep::write_checkpoint(const std::string &path) const
  {
    // Atomic: written to path.tmp, renamed when complete.
    const std::string tmp = path + ".tmp";
    {
      HDF5File h5(tmp, HDF5File::Mode::create);
      h5.write_attribute("/", "format", checkpoint_format);
      write_checkpoint_identity(h5, parameters_key_, integrator_.accepted_steps());
      h5.write_attribute("/", "run_record", run_record_.dump());
      write_pack(h5, "/pack", pack_, memory_);
      h5.write("/integrator/time", {integrator_.time()}, "s");
      h5.write("/integrator/state", integrator_.state(), "m");
      h5.write("/integrator/rate", integrator_.rate(), "m/s");
      h5.write("/integrator/next_step", {integrator_.next_step_size()}, "s");
      h5.write_integers("/integrator/counters",
                        {(long long)integrator_.accepted_steps(), (long long)integrator_.rejected_steps(),
                         (long long)new_contacts_, (long long)equilibrium_iterations_});
      std::vector<long long> counts;
      std::string names;
      for (const auto &c : equilibrium_->work_counters())
        {
          counts.push_back((long long)c.second);
          names += (names.empty() ? "" : ",") + c.first;
        }
      h5.write_integers("/equilibrium/counters", counts);
      h5.write_attribute("/equilibrium/counters", "names", names);
      h5.write("/creep/initial_box", {box0_[0], box0_[1], box0_[2]}, "m");
      std::vector<double> ts, tt, ps, pt;
      for (const auto &e : time_at_strain_) ts.push_back(e.first), tt.push_back(e.second);
      for (const auto &e : time_at_porosity_) ps.push_back(e.first), pt.push_back(e.second);
      h5.write("/creep/time_at_strain/strain", ts, "1");
      h5.write("/creep/time_at_strain/time", tt, "s");
      h5.write("/creep/time_at_porosity/porosity", ps, "1");
      h5.write("/creep/time_at_porosity/time", pt, "s");
      write_time_series(h5, "/time_series");
    }
    add_hdf5_content_checksum(tmp);
    std::rename(tmp.c_str(), path.c_str());
  }

  void AggregateCreep::restore(const std::string &path)
  {
    const std::string what = "checkpoint '" + path + "'";
    try
      {
        verify_hdf5_content_checksum(path, what);
        const HDF5File h5(path, HDF5File::Mode::read_only);
        if (h5.read_attribute("/", "format") != checkpoint_format)
          throw InputError(what + " has an unknown format (expected '" + std::string(checkpoint_format) +
                           "'; a checkpoint of another version cannot be resumed)");
        read_pack(h5, "/pack", what, pack_, memory_);
        run_record_ = nlohmann::json::parse(h5.read_attribute("/", "run_record"), nullptr, false);
        if (!run_record_.is_object()) throw InputError(what + " is inconsistent (run record)");
        resumed_ = true;
        const auto y = h5.read("/integrator/state"), f = h5.read("/integrator/rate");
        const auto c = h5.read_integers("/integrator/counters");
        if (y.size() != memory_.size() || f.size() != y.size() || c.size() != 4)
          throw InputError(what + " is inconsistent (state and contact memory differ)");
        const double t = h5.read("/integrator/time").at(0), h = h5.read("/integrator/next_step").at(0);
        if (!(std::isfinite(t) && t >= 0. && std::isfinite(h) && h > 0.) || c[0] < 0 || c[1] < 0 || c[2] < 0 ||
            c[3] < 0)
          throw InputError(what + " is inconsistent (time, step size or counters out of range)");
        require_finite_field(y, what, "/integrator/state (Delta u, m)", 0.);
        require_finite_field(f, what, "/integrator/rate");
        integrator_.restore(t, y, f, h, c[0], c[1]);
        new_contacts_ = c[2];
        equilibrium_iterations_ = c[3];
        restore_work_counters(h5, what);
        const std::vector<double> box0 = h5.read("/creep/initial_box");
        if (box0.size() != 3) throw InputError(what + " is inconsistent (/creep/initial_box)");
        box0_ = Eigen::Vector3d(box0[0], box0[1], box0[2]);
        const auto ts = h5.read("/creep/time_at_strain/strain"), tt = h5.read("/creep/time_at_strain/time");
        const auto ps = h5.read("/creep/time_at_porosity/porosity"), pt = h5.read("/creep/time_at_porosity/time");
        for (std::size_t k = 0; k < ts.size(); ++k) time_at_strain_[ts[k]] = tt[k];
        for (std::size_t k = 0; k < ps.size(); ++k) time_at_porosity_[ps[k]] = pt[k];
        for (const auto &col : CreepSeries::names_and_units())
          series_.columns[col.first] = h5.read("/time_series/" + col.first);
        const std::size_t n = series_.columns.at("time").size();
        for (const auto &col : series_.columns)
          {
            if (col.second.size() != n || n == 0)
              throw InputError(what + " is inconsistent (time series of unequal length)");
            require_finite_field(col.second, what, "/time_series/" + col.first);
          }
        require_finite_field(box0, what, "/creep/initial_box", std::numeric_limits<double>::min());
        for (const auto *v : {&ts, &tt, &ps, &pt}) require_finite_field(*v, what, "/creep report tables", 0.);
        if (series_.columns.at("time").back() != t)
          throw InputError(what + " is inconsistent (series and integrator times differ)");
        if (ts.size() != tt.size() || ps.size() != pt.size())
          throw InputError(what + " is inconsistent (report tables)");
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
  void AggregateCreep::restore_work_counters(const HDF5File &h5, const std::string &what)
  {
    const auto values = h5.read_integers("/equilibrium/counters");
    if (!values.empty() && *std::min_element(values.begin(), values.end()) < 0)
      throw InputError(what + " is inconsistent (equilibrium counters)");
    // Checkpoints without names are the one-process solver's: three counters before the
    // local corrections, five since.
    std::vector<std::string> names = QuasiStaticEquilibrium::work_counter_names();
    if (h5.has_attribute("/equilibrium/counters", "names"))
      {
        names.clear();
        std::stringstream list(h5.read_attribute("/equilibrium/counters", "names"));
        for (std::string n; std::getline(list, n, ',');) names.push_back(n);
      }
    else if (values.size() != 3 && values.size() != 5)
      throw InputError(what + " is inconsistent (equilibrium counters)");
    if (names.size() < values.size()) throw InputError(what + " is inconsistent (equilibrium counter names)");
    std::vector<unsigned long> restored;
    bool any = false;
    for (const auto &c : equilibrium_->work_counters())
      {
        const auto k = std::find(names.begin(), names.end(), c.first) - names.begin();
        any |= std::size_t(k) < values.size();
        restored.push_back(std::size_t(k) < values.size() ? (unsigned long)values[k] : 0ul);
      }
    if (!any && !values.empty())
      std::cerr << "pscreep aggregate: " << what << " was written by another equilibrium solver (one process "
                << "against several ranks): its work counters start again from 0\n";
    equilibrium_->restore_work_counters(restored);
  }
}  // namespace pscreep::aggregate_dem
