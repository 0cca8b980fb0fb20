// Parameters of `pscreep calibrate` (and of `pscreep report`, which reads the calibrate
// run's parameters.prm): the case matrix (section Calibration), the held-out cases (section
// Validation, the same lists; a list left empty takes Calibration's, all empty: none), the
// fit, the report levels, and the contact-FEM settings every case runs with.
#pragma once

#include "aggregate_check.h"
#include "calibration_case.h"
#include "compared_laws.h"
#include "eq7_fit.h"
#include "matrix_design.h"

#include "../common/material.h"
#include "../common/flat_geometry.h"
#include "../common/parameters.h"
#include "../contact_fem/contact_evolution.h"

#include <deal.II/base/parameter_handler.h>

#include <memory>
#include <string>
#include <vector>

namespace pscreep::calibration
{
  struct CalibrationParameters
  {
    std::vector<CalibrationCase> cases;             // fitted
    std::vector<CalibrationCase> validation_cases;  // held out: run, cached and reported, never fitted
    unsigned int samples_per_case = 40;
    Eq7FitParameters fit;
    std::vector<double> report_convergence_fractions{0.01, 0.02, 0.05};  // centre convergence / R
    Material material;
    /// The geometry of the one-contact model (section Flat geometry; null: the default, cap).
    std::shared_ptr<const FlatGeometry> geometry;
    /// The laws the report compares besides eq7_default and eq7_calibrated (Report/Compared laws).
    std::vector<ComparedLawSetting> compared_laws;

    const FlatGeometry &flat_geometry() const { return geometry ? *geometry : default_flat_geometry(); }
    /// The calibration cases, then the validation cases (the order of the sweep's series).
    std::vector<CalibrationCase> all_cases() const;
  };

  /// The lists of one case matrix as the input file gives them (section Calibration, or
  /// Validation, where an empty list takes Calibration's). The initial flats are given either
  /// in m (`flats`) or as fractions of the Hertz radius at the case's N and R (`flat_fractions`);
  /// both empty in Calibration: a Hertz start.
  struct CaseMatrixLists
  {
    std::string families;
    NumberList radii, forces, flats, temperatures, retardations, flat_fractions;
  };

  /// Everything `pscreep calibrate` and `pscreep report` read, bound to the entries
  /// (common/parameters.h).
  struct CalibrationInput
  {
    CaseMatrixLists calibration{"grain-grain", "40e-6", "0.5", "", "873", "1, 1e-3", ""};
    CaseMatrixLists validation;
    MatrixDesign design = MatrixDesign::full_factorial;  // of both the Calibration and the Validation lists
    unsigned int samples_per_case = 40;
    Eq7FitParameters::Objective objective = Eq7FitParameters::Objective::convergence_time;
    std::string level_spacing = "linear";
    bool fit_transition_exponent = false;
    bool fit_flat_fraction = false;
    std::string rate_law = "eq7";  // the form fitted (a registered rate law)
    NumberList report_levels{"0.01, 0.02, 0.05"};
    std::string compared_laws;             // Report/Compared laws (calibration/compared_laws.h)
    contact_fem::EvolutionParameters fem;  // the contact-FEM settings of every case, Material included
    AggregateCheckParameters aggregate_check;
    FlatGeometryParameters geometry;  // of the one-contact model; the FEM does not use it

    void add_parameters(dealii::ParameterHandler &prm);
    /// The case matrices, the fit and the report settings, validated (InputError for empty
    /// or non-physical lists).
    CalibrationParameters settings() const;
  };
  /// Every parameter that changes what a case computes (all but the Calibration, Validation,
  /// Report, Aggregate check and Flat geometry sections), as text: cached cases computed with
  /// other settings are computed again.
  std::string fem_key(const dealii::ParameterHandler &prm);
}  // namespace pscreep::calibration
