// Quasi-static mechanical equilibrium of a frictionless sphere pack (docs/aggregate_dem.md):
// the contact forces derive from a potential, so equilibrium is a minimum of
//   strain control (box side L given):          U(x)
//   stress control (isostatic cube, p_c given): U(x, L) + p_c L^3   (L is an unknown)
// found by Newton's method on the sparse Hessian with a backtracking line search on that
// energy. Where the Hessian (pair block k_n n n^T - (N/d)(I - n n^T)) is indefinite, it is
// shifted by mu I (Levenberg-Marquardt, mu grown until LDL^T is positive). A tiny diagonal shift keeps
// rattlers (no or too few contacts) from making the matrix singular.
#pragma once

#include "contacts.h"

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include <string>
#include <vector>

namespace dealii { class ParameterHandler; }

namespace pscreep
{
  /// Section "Equilibrium".
  struct EquilibriumSettings
  {
    double force_tolerance = 1e-6;   // N: max unbalanced force per sphere (and on the box)
    unsigned int max_iterations = 1000;
    double skin = 0.1;               // Verlet skin of the neighbour list, in mean radii
    double max_displacement = 0.25;  // largest move of a sphere per Newton step, in min radii

    static void declare_parameters(dealii::ParameterHandler &prm);
    void parse_parameters(dealii::ParameterHandler &prm);
  };

  /// What every equilibrium solve reports.
  struct EquilibriumReport
  {
    bool stress_controlled = false;
    unsigned int iterations = 0;
    unsigned int shifted_steps = 0;  // steps where the Hessian was indefinite and shifted
    double max_unbalanced_force = 0.;     // N, max over spheres of |sum of contact forces|
    double box_force_residual = 0.;       // N, d(U + p_c L^3)/dL (stress control)
    double box_side = 0.;                 // L, m
    double target_pressure = 0.;          // p_c, Pa (stress control)
    double pressure = 0.;                 // (p_x + p_y + p_z)/3 from the wall forces, Pa
    double pressure_error = 0.;           // |pressure - p_c| / p_c (stress control)
    std::string describe() const;
  };

  class QuasiStaticEquilibrium
  {
  public:
    QuasiStaticEquilibrium(const ContactLaw &law, const EquilibriumSettings &settings);

    /// Moves the spheres of `pack` to equilibrium in its box (L fixed).
    EquilibriumReport solve_strain_controlled(SpherePack &pack, const ContactMemoryMap &memory);
    /// Moves the spheres and the box side L to equilibrium under the confining pressure p_c.
    EquilibriumReport solve_stress_controlled(SpherePack &pack, const ContactMemoryMap &memory,
                                              double confining_pressure);

    const ContactLaw &law() const { return law_; }
    const EquilibriumSettings &settings() const { return settings_; }
    unsigned long total_iterations() const { return total_iterations_; }

  private:
    struct Candidate
    {
      unsigned int i, j;  // j >= n: wall j - n
      ContactMemory memory;
    };
    ContactLaw law_;
    EquilibriumSettings settings_;
    unsigned long total_iterations_ = 0;

    // Neighbour list (pairs closer than r_i + r_j + skin) and where it was built.
    std::vector<Candidate> candidates_;
    std::vector<std::uint64_t> pattern_;  // keys of the candidates: the sparsity pattern
    std::vector<Eigen::Vector3d> built_at_;
    double built_box_ = 0.;
    bool pattern_changed_ = true;
    bool analyzed_stress_ = false;
    Eigen::SparseMatrix<double> hessian_;
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt_;

    EquilibriumReport solve(SpherePack &pack, const ContactMemoryMap &memory, bool stress, double p_c);
    void setup_candidates(const SpherePack &pack, const ContactMemoryMap &memory);
    bool candidates_stale(const SpherePack &pack) const;
    /// Energy; with `g` its gradient; with `hessian` the (full or semi-definite) Hessian.
    double assemble(const SpherePack &pack, bool stress, double p_c, Eigen::VectorXd *g,
                    bool full_hessian, bool with_hessian);
    bool newton_direction(const Eigen::VectorXd &g, Eigen::VectorXd &step, double mu);
    double shift_ = 0., stiffness_scale_ = 1.;
    bool debug_ = false;
  };
}  // namespace pscreep
