// Synthetic creep runs with known exponents, written as run directories with the layout of
// `pscreep aggregate` (Task = creep) and `pscreep chain`: parameters.prm, summary.json and
// results.h5 with /time_series/{time, strain[, porosity]}.
//
// The strain follows eps = f(k t) with k = k_ref (p/p_ref)^n (d/d_ref)^-m exp(-H/R (1/T - 1/T_ref)):
// at every fixed strain d eps/dt is proportional to k, so n, H and m are exact at every
// strain level, whatever the shape f.
#pragma once

#include "../../common/hdf5_file.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace synthetic
{
  struct Truth
  {
    double n = 1.7, H = 150e3, m = 2.6;  // H in J/mol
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

  inline void write_text(const std::filesystem::path &p, const std::string &text)
  {
    std::ofstream(p) << text;
  }

  inline void write_run(const std::filesystem::path &dir, const Run &run, bool with_strain = true)
  {
    std::filesystem::create_directories(dir);
    const bool chain = run.geometry != "3d";
    std::ostringstream prm;
    prm.precision(17);
    if (chain)
      prm << "# Parameters of pscreep chain, synthetic\nsubsection Chain\n  set Grain radius = " << run.r
          << " # default: 4e-05\n  set Loading mode = " << run.geometry.substr(3)
          << "\nend\nsubsection Conditions\n  set Film retardation f_r = " << run.fr << "\n  set Pressure = " << run.p
          << "\n  set Temperature = " << run.T << "\nend\n";
    else
      prm << "# Parameters of pscreep aggregate, synthetic\nsubsection Aggregate\n  set Task = creep\nend\n"
          << "subsection Creep\n  set Confining pressure = " << run.p << "\n  # [K] T.\n  set Temperature = " << run.T
          << "\n  set Film retardation f_r = " << run.fr << "\nend\nsubsection Pack\n  set Mean radius = " << run.r
          << "\n  set Grain size scaling = 1\nend\n";
    write_text(dir / "parameters.prm", prm.str());
    write_text(dir / "summary.json", std::string("{\"command\": \"") + (chain ? "chain" : "aggregate") + "\"}\n");
    pscreep::HDF5File h5((dir / "results.h5").string(), pscreep::HDF5File::Mode::create);
    h5.write("/time_series/time", run.time, "s");
    if (with_strain) h5.write("/time_series/strain", run.strain, "1");
    if (!run.porosity.empty()) h5.write("/time_series/porosity", run.porosity, "1");
    for (const auto &[name, values] : run.extra) h5.write("/time_series/" + name, values, "1");
  }
}  // namespace synthetic
