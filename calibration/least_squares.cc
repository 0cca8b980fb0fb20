#include "least_squares.h"

#include "../common/input_error.h"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_matrix.h>
#include <gsl/gsl_multifit_nlinear.h>
#include <gsl/gsl_vector.h>

#include <algorithm>
#include <cmath>
#include <memory>

namespace pscreep::calibration
{
  namespace
  {
    std::vector<double> to_vector(const gsl_vector *x)
    {
      std::vector<double> v(x->size);
      for (std::size_t i = 0; i < x->size; ++i) v[i] = gsl_vector_get(x, i);
      return v;
    }

    int residual_f(const gsl_vector *x, void *p, gsl_vector *f)
    {
      const auto *problem = static_cast<const LeastSquaresProblem *>(p);
      std::vector<double> r(problem->n_residuals);
      problem->residuals(to_vector(x), r);
      for (std::size_t i = 0; i < r.size(); ++i) gsl_vector_set(f, i, r[i]);
      return GSL_SUCCESS;
    }

    int residual_df(const gsl_vector *x, void *p, gsl_matrix *J)
    {
      const auto *problem = static_cast<const LeastSquaresProblem *>(p);
      std::vector<double> j(J->size1 * J->size2);
      problem->jacobian(to_vector(x), j);
      for (std::size_t i = 0; i < J->size1; ++i)
        for (std::size_t k = 0; k < J->size2; ++k) gsl_matrix_set(J, i, k, j[i * J->size2 + k]);
      return GSL_SUCCESS;
    }
  }  // namespace

  LeastSquaresResult solve_least_squares(const LeastSquaresProblem &problem, const std::vector<double> &x0,
                                         unsigned int max_iterations, const std::string &what)
  {
    const std::size_t n = problem.n_residuals, p = x0.size();
    gsl_multifit_nlinear_fdf fdf;
    fdf.f = residual_f;
    fdf.df = problem.jacobian ? residual_df : nullptr;
    fdf.fvv = nullptr;
    fdf.n = n;
    fdf.p = p;
    fdf.params = const_cast<LeastSquaresProblem *>(&problem);

    gsl_multifit_nlinear_parameters params = gsl_multifit_nlinear_default_parameters();
    std::unique_ptr<gsl_multifit_nlinear_workspace, void (*)(gsl_multifit_nlinear_workspace *)> w(
      gsl_multifit_nlinear_alloc(gsl_multifit_nlinear_trust, &params, n, p), gsl_multifit_nlinear_free);
    std::unique_ptr<gsl_vector, void (*)(gsl_vector *)> start(gsl_vector_alloc(p), gsl_vector_free);
    for (std::size_t i = 0; i < p; ++i) gsl_vector_set(start.get(), i, x0[i]);
    gsl_multifit_nlinear_init(start.get(), &fdf, w.get());

    gsl_error_handler_t *old_handler = gsl_set_error_handler_off();
    int info = 0;
    const int status = gsl_multifit_nlinear_driver(max_iterations, 1e-14, 1e-14, 0., nullptr, nullptr, &info, w.get());
    gsl_set_error_handler(old_handler);
    if (status != GSL_SUCCESS) throw ConvergenceError(what + " did not converge (GSL: " + gsl_strerror(status) + ")");

    LeastSquaresResult r;
    r.iterations = gsl_multifit_nlinear_niter(w.get());
    r.stop_criterion = info == 1 ? "small step" : info == 2 ? "small gradient" : "small residual change";
    r.x = to_vector(gsl_multifit_nlinear_position(w.get()));
    r.residuals = to_vector(gsl_multifit_nlinear_residual(w.get()));
    double chi2 = 0.;
    std::vector<double> absr(n);
    for (std::size_t i = 0; i < n; ++i)
      {
        chi2 += r.residuals[i] * r.residuals[i];
        absr[i] = std::abs(r.residuals[i]);
        r.max_abs_residual = std::max(r.max_abs_residual, absr[i]);
      }
    r.rms_residual = std::sqrt(chi2 / n);
    std::nth_element(absr.begin(), absr.begin() + n / 2, absr.end());
    r.median_abs_residual = absr[n / 2];

    std::unique_ptr<gsl_matrix, void (*)(gsl_matrix *)> covar(gsl_matrix_alloc(p, p), gsl_matrix_free);
    gsl_multifit_nlinear_covar(gsl_multifit_nlinear_jac(w.get()), 0., covar.get());
    const double s2 = chi2 / double(n - p);
    r.covariance.resize(p * p);
    for (std::size_t i = 0; i < p; ++i)
      for (std::size_t k = 0; k < p; ++k) r.covariance[i * p + k] = s2 * gsl_matrix_get(covar.get(), i, k);
    return r;
  }
}  // namespace pscreep::calibration
