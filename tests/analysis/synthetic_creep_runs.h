// Synthetic creep runs with known exponents, written as run directories with the layout of
// `pscreep aggregate` (Task = creep) and `pscreep chain`: summary.json (with the run's conditions)
// and results.h5 with /time_series/{time, strain[, porosity]}.
//
// The strain follows eps = f(k t) with k = k_ref (p/p_ref)^n (d/d_ref)^-m exp(-H/R (1/T - 1/T_ref)):
// at every fixed strain d eps/dt is proportional to k, so n, H and m are exact at every
// strain level, whatever the shape f.
#pragma once

#include "../../common/creep_conditions.h"
#include "../../common/hdf5_checksum.h"
#include "../../common/hdf5_file.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace synthetic
{
  struct Truth
  {
    double n = 1.7, H = 150e3, m = 2.6;                              // H in J/mol
    double p_ref = 80e6, T_ref = 873., r_ref = 40e-6, k_ref = 1e-3;  // k_ref in 1/s
    double rate_constant(double p, double T, double r) const
    {
      return k_ref * std::pow(p / p_ref, n) * std::pow(r / r_ref, -m) *
             std::exp(-H / 8.314462618 * (1. / T - 1. / T_ref));
    }
  };

  struct Run
  {
    std::string geometry = "3d";  // or 1d_isostatic, 1d_oedometric
    double T = 873., p = 80e6, fr = 1., r = 40e-6;
    std::vector<double> time, strain, porosity;
    std::map<std::string, std::vector<double>> extra;  // more /time_series/<name> datasets
  };

  /// eps = f(k t) at `per_decade` log-uniform times from t0 until eps reaches eps_end, after a
  /// first state t = 0, eps = 0 (as the runs record the loaded start).
  inline void sample(Run &run, const std::function<double(double)> &f, double k, double t0, double eps_end,
                     double per_decade = 20)
  {
    run.time = {0.};
    run.strain = {0.};
    for (double t = t0; run.strain.back() < eps_end; t *= std::pow(10., 1. / per_decade))
      {
        run.time.push_back(t);
        run.strain.push_back(f(k * t));
      }
  }

  inline void write_text(const std::filesystem::path &p, const std::string &text) { std::ofstream(p) << text; }

  /// summary.json as the run commands write it: the command, the task and the conditions.
  inline std::string summary_text(const Run &run)
  {
    const bool chain = run.geometry != "3d";
    nlohmann::json j = {{"command", chain ? "chain" : "aggregate"},
                        {"conditions", pscreep::conditions_json({run.geometry, run.T, run.p, run.fr, run.r})}};
    if (!chain) j["task"] = "creep";
    return j.dump(2) + "\n";
  }

  inline void write_run(const std::filesystem::path &dir, const Run &run, bool with_strain = true)
  {
    std::filesystem::create_directories(dir);
    write_text(dir / "summary.json", summary_text(run));
    {
      pscreep::HDF5File h5((dir / "results.h5").string(), pscreep::HDF5File::Mode::create);
      h5.write("/time_series/time", run.time, "s");
      if (with_strain) h5.write("/time_series/strain", run.strain, "1");
      if (!run.porosity.empty()) h5.write("/time_series/porosity", run.porosity, "1");
      for (const auto &[name, values] : run.extra) h5.write("/time_series/" + name, values, "1");
    }
    pscreep::add_hdf5_content_checksum((dir / "results.h5").string());  // as every run's results.h5
  }
}  // namespace synthetic
