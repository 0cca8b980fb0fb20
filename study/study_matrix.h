// The matrix of a study (section "Study"): which creep runs it holds. For every geometry
// (3-D aggregate, 1-D chain isostatic or oedometric) and film retardation f_r: the reference
// run (reference T, p and radius), the temperatures at the reference pressure, the pressures
// at the reference temperature and the mean radii at both references. Runs equal to 6
// significant digits are one run (the reference run belongs to all three series).
#pragma once

#include "../common/parameters.h"

#include <deal.II/base/parameter_handler.h>

#include <string>
#include <vector>

namespace pscreep::study
{
  struct StudyRun
  {
    std::string geometry;  // "3d", "3d_oedometric", "3d_triaxial", "1d_isostatic", "1d_oedometric"
    double temperature = 0., pressure = 0., retardation = 0., radius = 0.;  // K, Pa, -, m
    double cost = 0.;                                                       // expected work (study_cost_model.h)
    /// The run directory's name, e.g. "3d_fr1_T873_p80MPa_r40um" (6 significant digits).
    std::string name() const;
    bool is_3d() const { return geometry.rfind("3d", 0) == 0; }
    /// Loading/Path of a 3-D run: isostatic (3d), oedometric, triaxial.
    std::string loading_path() const { return geometry == "3d" ? "isostatic" : geometry.substr(3); }
  };

  struct StudyMatrixParameters
  {
    std::string geometry_list = "3d, 1d_isostatic, 1d_oedometric";
    double reference_temperature = 873., reference_pressure = 80e6;  // K, Pa
    NumberList temperatures{"773, 873, 973"};                        // K, at the reference pressure
    NumberList pressures{"40e6, 80e6, 120e6"};                       // Pa, at the reference temperature
    NumberList retardations{"1, 1e-3"};
    NumberList radii{"20e-6, 40e-6, 80e-6"};  // m, at the reference T and p

    /// Section "Study" (the matrix), bound to the members.
    void add_parameters(dealii::ParameterHandler &prm);
    void validate() const;
    /// The distinct names of geometry_list, in order.
    std::vector<std::string> geometries() const;
  };

  std::vector<StudyRun> study_matrix(const StudyMatrixParameters &s, double reference_radius_3d,
                                     double reference_radius_chain);
}  // namespace pscreep::study
