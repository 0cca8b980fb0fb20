#include "film_diffusion.h"

#include "../common/input_error.h"

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/tria.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/sparse_direct.h>
#include <deal.II/lac/sparse_matrix.h>
#include <deal.II/lac/vector.h>
#include <deal.II/dofs/dof_tools.h>

#include <cmath>
#include <sstream>

namespace pscreep
{
  namespace contact_fem
  {
    using namespace dealii;

    double FilmSolution::mean_thickness_rate(double rho_s) const
    {
      const double a = r.back();
      return dissolution_rate / (rho_s * M_PI * a * a);
    }

    FilmDiffusion::FilmDiffusion(const ContactKinetics &k, const FilmTransportParameters &s) : kinetics(k), settings(s)
    {
    }

    namespace
    {
      /// The discrete problem in the scaled form  (r e^theta theta')' / r + k^2 (X - theta) = 0
      /// with k^2 = rho_s K_s / (rho_f Z); residual and Jacobian with the weight r (2 pi dropped).
      class FilmSystem
      {
      public:
        FilmSystem(const std::vector<double> &r, const std::vector<double> &X, double film_k2, bool linearise)
            : k2(film_k2), linearised(linearise), fe(1), dof_handler(triangulation), quadrature(4)
        {
          std::vector<std::vector<double>> steps(1);
          for (std::size_t i = 1; i < r.size(); ++i) steps[0].push_back(r[i] - r[i - 1]);
          GridGenerator::subdivided_hyper_rectangle(triangulation, steps, Point<1>(0.), Point<1>(r.back()));
          dof_handler.distribute_dofs(fe);
          // Q1 in 1-D numbers the DoFs along the vertices: map them to the node order.
          node_of_dof.resize(dof_handler.n_dofs());
          for (const auto &cell : dof_handler.active_cell_iterators())
            for (unsigned int v = 0; v < 2; ++v)
              {
                const double x = cell->vertex(v)[0];
                const auto it = std::lower_bound(r.begin(), r.end(), x - 1e-12 * r.back());
                node_of_dof[cell->vertex_dof_index(v, 0)] = it - r.begin();
              }
          driving.reinit(dof_handler.n_dofs());
          for (unsigned int i = 0; i < driving.size(); ++i) driving(i) = X[node_of_dof[i]];
          rim_dof = 0;
          for (unsigned int i = 0; i < node_of_dof.size(); ++i)
            if (node_of_dof[i] == r.size() - 1) rim_dof = i;
          DynamicSparsityPattern dsp(dof_handler.n_dofs());
          DoFTools::make_sparsity_pattern(dof_handler, dsp);
          pattern.copy_from(dsp);
          jacobian.reinit(pattern);
        }

        double diffusivity(double theta) const { return linearised ? 1. : std::exp(theta); }

        /// Residual (all DoFs, rim included) and, if asked, the Jacobian with the rim row
        /// replaced by the Dirichlet condition.
        void assemble(const Vector<double> &theta, Vector<double> &residual, double &source_integral,
                      bool with_jacobian)
        {
          FEValues<1> fv(fe, quadrature,
                         update_values | update_gradients | update_quadrature_points | update_JxW_values);
          residual.reinit(dof_handler.n_dofs());
          if (with_jacobian) jacobian = 0;
          source_integral = 0.;
          std::vector<double> th(quadrature.size()), X(quadrature.size());
          std::vector<Tensor<1, 1>> dth(quadrature.size());
          std::vector<types::global_dof_index> dofs(2);
          for (const auto &cell : dof_handler.active_cell_iterators())
            {
              fv.reinit(cell);
              cell->get_dof_indices(dofs);
              fv.get_function_values(theta, th);
              fv.get_function_gradients(theta, dth);
              fv.get_function_values(driving, X);
              for (unsigned int q = 0; q < quadrature.size(); ++q)
                {
                  const double w = fv.quadrature_point(q)[0] * fv.JxW(q);
                  const double D = diffusivity(th[q]);
                  const double source = k2 * (X[q] - th[q]);
                  source_integral += source * w;
                  for (unsigned int i = 0; i < 2; ++i)
                    {
                      residual(dofs[i]) += (D * dth[q][0] * fv.shape_grad(i, q)[0] - source * fv.shape_value(i, q)) * w;
                      if (with_jacobian)
                        for (unsigned int j = 0; j < 2; ++j)
                          jacobian.add(
                            dofs[i], dofs[j],
                            (D * fv.shape_grad(j, q)[0] * fv.shape_grad(i, q)[0] +
                             (linearised ? 0. : D * fv.shape_value(j, q) * dth[q][0] * fv.shape_grad(i, q)[0]) +
                             k2 * fv.shape_value(j, q) * fv.shape_value(i, q)) *
                              w);
                    }
                }
            }
          if (with_jacobian)
            {
              for (auto it = jacobian.begin(rim_dof); it != jacobian.end(rim_dof); ++it) it->value() = 0.;
              jacobian.set(rim_dof, rim_dof, 1.);
            }
        }

        double free_norm(const Vector<double> &residual) const
        {
          double s = 0.;
          for (unsigned int i = 0; i < residual.size(); ++i)
            if (i != rim_dof) s += residual(i) * residual(i);
          return std::sqrt(s);
        }

        const double k2;
        const bool linearised;
        Triangulation<1> triangulation;
        FE_Q<1> fe;
        DoFHandler<1> dof_handler;
        QGauss<1> quadrature;
        SparsityPattern pattern;
        SparseMatrix<double> jacobian;
        Vector<double> driving;
        std::vector<unsigned int> node_of_dof;
        unsigned int rim_dof;
      };

      /// One damped Newton update of theta along `step`: at most 2 units of theta (e^theta),
      /// then halved until the residual norm drops (Armijo).
      Vector<double> damped_update(FilmSystem &sys, const Vector<double> &theta, const Vector<double> &step,
                                   double norm, Vector<double> &trial_residual, double &source)
      {
        const double max_step = step.linfty_norm();
        double lambda = std::min(1., 2. / std::max(max_step, 1e-300));
        Vector<double> trial(theta.size());
        for (unsigned int k = 0; k < 40; ++k, lambda *= 0.5)
          {
            trial = theta;
            trial.add(lambda, step);
            sys.assemble(trial, trial_residual, source, false);
            if (sys.free_norm(trial_residual) < (1. - 1e-4 * lambda) * norm || lambda < 1e-10) break;
          }
        return trial;
      }

      /// c, J and the dissolution rates of the converged theta; scaled quantities times
      /// rho_f Z 2 pi give kg/s.
      void fill_solution(FilmSolution &sol, const FilmSystem &sys, const Vector<double> &theta,
                         const Vector<double> &residual, double source, const std::vector<double> &r,
                         const std::vector<double> &X, const ContactKinetics &kinetics, bool linearised)
      {
        const double rho_s = kinetics.solid_density, rho_f = kinetics.fluid_density;
        sol.r = r;
        sol.theta.resize(r.size());
        for (unsigned int i = 0; i < theta.size(); ++i) sol.theta[sys.node_of_dof[i]] = theta(i);
        const double c0 = kinetics.c0, Ks = kinetics.dissolution_rate_Ks;
        for (std::size_t i = 0; i < r.size(); ++i)
          {
            sol.c.push_back(linearised ? c0 * (1. + sol.theta[i]) : c0 * std::exp(sol.theta[i]));
            sol.J.push_back(rho_s * Ks * (X[i] - sol.theta[i]));
          }
        const double to_mass = 2. * M_PI * rho_f * kinetics.interface_diffusivity_Z;
        sol.dissolution_rate = to_mass * source;
        sol.rim_flux = -to_mass * residual(sys.rim_dof);
        const std::size_t m = r.size() - 1;
        const double slope = (sol.theta[m] - sol.theta[m - 1]) / (r[m] - r[m - 1]);
        sol.rim_flux_gradient = -to_mass * r[m] * sys.diffusivity(0.) * slope;
      }
    }  // namespace

    FilmSolution FilmDiffusion::solve(const std::vector<double> &r, const std::vector<double> &X,
                                      const std::vector<double> *guess) const
    {
      if (r.size() < 3 || r.front() != 0. || X.size() != r.size())
        throw std::logic_error("FilmDiffusion::solve: needs >= 3 nodes from r = 0 and X at each");
      const double rho_s = kinetics.solid_density, rho_f = kinetics.fluid_density;
      const double k2 = rho_s * kinetics.dissolution_rate_Ks / (rho_f * kinetics.interface_diffusivity_Z);
      FilmSystem sys(r, X, k2, settings.linearised);
      const unsigned int n = sys.dof_handler.n_dofs();

      Vector<double> theta(n), residual, trial_residual, step(n);
      double source = 0.;
      // Start from the guess, or from the linear (Bessel-type) solution, which bounds theta.
      if (guess && guess->size() == r.size())
        for (unsigned int i = 0; i < n; ++i) theta(i) = (*guess)[sys.node_of_dof[i]];
      theta(sys.rim_dof) = 0.;
      double X_max = 0.;
      for (const double x : X) X_max = std::max(X_max, std::abs(x));
      const double scale = std::max(k2 * X_max * r.back() * r.back() / 2., 1e-300);

      FilmSolution sol;
      SparseDirectUMFPACK lu;
      sys.assemble(theta, residual, source, true);
      double norm = sys.free_norm(residual);
      unsigned int it = 0;
      for (; it < settings.max_newton_iterations && norm > settings.newton_tolerance * scale; ++it)
        {
          Vector<double> rhs(residual);
          rhs *= -1.;
          rhs(sys.rim_dof) = 0.;
          lu.initialize(sys.jacobian);
          lu.vmult(step, rhs);
          theta = damped_update(sys, theta, step, norm, trial_residual, source);
          sys.assemble(theta, residual, source, true);
          norm = sys.free_norm(residual);
        }
      if (!(norm <= settings.newton_tolerance * scale))
        {
          std::ostringstream msg;
          msg << "film diffusion (eq. 4): Newton stopped after " << it << " iterations at relative residual "
              << norm / scale << " (max Omega sigma/kT = " << X_max
              << "); increase 'Film transport/Maximum Newton iterations' or refine the contact mesh";
          throw ConvergenceError(msg.str());
        }

      fill_solution(sol, sys, theta, residual, source, r, X, kinetics, settings.linearised);
      sol.newton_iterations = it;
      sol.residual = norm / scale;
      return sol;
    }
  }  // namespace contact_fem
}  // namespace pscreep
