#include "eq7_fit.h"

#include "../common/input_error.h"
#include "../laws/eq7_rate_law.h"

#include <gsl/gsl_blas.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_matrix.h>
#include <gsl/gsl_multifit_nlinear.h>
#include <gsl/gsl_vector.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <sstream>

namespace pscreep
{
  namespace
  {
    struct FitData
    {
      const std::vector<RateSample> *samples;
      bool with_q;
    };

    // ln(rate) = ln(F X) - ln R_total, with ln R_total = ln R_d + (1/q) ln(1 + t),
    // t = (R_f/R_d)^q, R_d = alpha/K_s, R_f = beta rho_s a^2/(rho_f Z).
    void model(const RateSample &s, double ln_alpha, double ln_beta, double q, double &ln_rate,
               double d[3])
    {
      const ContactKinetics &k = s.kinetics;
      const double X = k.stress_to_driving_force() * s.force / (pi * s.radius * s.radius);
      const double ln_Rd = ln_alpha - std::log(k.dissolution_rate_Ks);
      const double ln_Rf = ln_beta + std::log(k.solid_density * s.radius * s.radius /
                                              (k.fluid_density * k.interface_diffusivity_Z));
      const double ln_rho = ln_Rf - ln_Rd;
      // ln(1 + t) and t/(1 + t) without overflow for large q ln rho
      const double x = q * ln_rho;
      const double log1pt = x > 0. ? x + std::log1p(std::exp(-x)) : std::log1p(std::exp(x));
      const double w = x > 0. ? 1. / (1. + std::exp(-x)) : std::exp(x) / (1. + std::exp(x));  // t/(1+t)
      ln_rate = std::log(s.multiplier_F * X) - ln_Rd - log1pt / q;
      d[0] = -(1. - w);                         // d ln_rate / d ln alpha
      d[1] = -w;                                // d ln_rate / d ln beta
      d[2] = -(-log1pt / q + w * ln_rho);       // d ln_rate / d ln q
    }

    int residual_f(const gsl_vector *x, void *p, gsl_vector *f)
    {
      const auto *data = static_cast<FitData *>(p);
      const double q = data->with_q ? std::exp(gsl_vector_get(x, 2)) : 1.;
      double d[3];
      for (std::size_t i = 0; i < data->samples->size(); ++i)
        {
          const RateSample &s = (*data->samples)[i];
          double ln_rate;
          model(s, gsl_vector_get(x, 0), gsl_vector_get(x, 1), q, ln_rate, d);
          gsl_vector_set(f, i, ln_rate - std::log(s.rate));
        }
      return GSL_SUCCESS;
    }

    int residual_df(const gsl_vector *x, void *p, gsl_matrix *J)
    {
      const auto *data = static_cast<FitData *>(p);
      const double q = data->with_q ? std::exp(gsl_vector_get(x, 2)) : 1.;
      double d[3];
      for (std::size_t i = 0; i < data->samples->size(); ++i)
        {
          double ln_rate;
          model((*data->samples)[i], gsl_vector_get(x, 0), gsl_vector_get(x, 1), q, ln_rate, d);
          for (std::size_t j = 0; j < J->size2; ++j) gsl_matrix_set(J, i, j, d[j]);
        }
      return GSL_SUCCESS;
    }
  }  // namespace

  Eq7FitResult fit_eq7(const std::vector<RateSample> &samples, const Eq7FitSettings &settings)
  {
    const std::size_t p = settings.fit_transition_exponent ? 3 : 2, n = samples.size();
    if (n <= p)
      throw InputError("eq. 7 fit: " + std::to_string(n) + " samples for " + std::to_string(p) +
                       " coefficients; add cases or samples per case");
    for (const RateSample &s : samples)
      if (!(s.rate > 0.) || !(s.radius > 0.) || !(s.force > 0.))
        throw InputError("eq. 7 fit: a sample has a non-positive rate, radius or force");

    FitData data{&samples, settings.fit_transition_exponent};
    gsl_multifit_nlinear_fdf fdf;
    fdf.f = residual_f;
    fdf.df = residual_df;
    fdf.fvv = nullptr;
    fdf.n = n;
    fdf.p = p;
    fdf.params = &data;

    gsl_multifit_nlinear_parameters params = gsl_multifit_nlinear_default_parameters();
    std::unique_ptr<gsl_multifit_nlinear_workspace, void (*)(gsl_multifit_nlinear_workspace *)> w(
      gsl_multifit_nlinear_alloc(gsl_multifit_nlinear_trust, &params, n, p), gsl_multifit_nlinear_free);
    std::unique_ptr<gsl_vector, void (*)(gsl_vector *)> x0(gsl_vector_alloc(p), gsl_vector_free);
    gsl_vector_set(x0.get(), 0, std::log(settings.alpha_start));
    gsl_vector_set(x0.get(), 1, std::log(settings.beta_start));
    if (p == 3) gsl_vector_set(x0.get(), 2, std::log(settings.transition_exponent_start));
    gsl_multifit_nlinear_init(x0.get(), &fdf, w.get());

    gsl_error_handler_t *old_handler = gsl_set_error_handler_off();
    int info = 0;
    const int status = gsl_multifit_nlinear_driver(settings.max_iterations, 1e-14, 1e-14, 0.,
                                                   nullptr, nullptr, &info, w.get());
    gsl_set_error_handler(old_handler);
    if (status != GSL_SUCCESS)
      throw ConvergenceError(std::string("eq. 7 least squares did not converge (GSL: ") +
                             gsl_strerror(status) + "); check the FEM rates, or fit without the transition exponent");

    Eq7FitResult r;
    r.n_parameters = p;
    r.iterations = gsl_multifit_nlinear_niter(w.get());
    r.stop_criterion = info == 1 ? "small step" : info == 2 ? "small gradient" : "small residual change";
    const gsl_vector *x = gsl_multifit_nlinear_position(w.get());
    const gsl_vector *f = gsl_multifit_nlinear_residual(w.get());
    r.alpha = std::exp(gsl_vector_get(x, 0));
    r.beta = std::exp(gsl_vector_get(x, 1));
    if (p == 3) r.transition_exponent = std::exp(gsl_vector_get(x, 2));

    double chi2 = 0.;
    r.residuals.resize(n);
    for (std::size_t i = 0; i < n; ++i)
      {
        r.residuals[i] = gsl_vector_get(f, i);
        chi2 += r.residuals[i] * r.residuals[i];
        r.max_abs_residual = std::max(r.max_abs_residual, std::abs(r.residuals[i]));
      }
    r.rms_residual = std::sqrt(chi2 / n);
    std::vector<double> absr(n);
    for (std::size_t i = 0; i < n; ++i) absr[i] = std::abs(r.residuals[i]);
    std::nth_element(absr.begin(), absr.begin() + n / 2, absr.end());
    r.median_abs_residual = absr[n / 2];

    std::unique_ptr<gsl_matrix, void (*)(gsl_matrix *)> covar(gsl_matrix_alloc(p, p), gsl_matrix_free);
    gsl_multifit_nlinear_covar(gsl_multifit_nlinear_jac(w.get()), 0., covar.get());
    const double s2 = chi2 / double(n - p);
    r.log_covariance.resize(p * p);
    for (std::size_t i = 0; i < p; ++i)
      for (std::size_t j = 0; j < p; ++j)
        r.log_covariance[i * p + j] = s2 * gsl_matrix_get(covar.get(), i, j);
    r.alpha_error = r.alpha * std::sqrt(r.log_covariance[0]);
    r.beta_error = r.beta * std::sqrt(r.log_covariance[p + 1]);
    if (p == 3) r.transition_exponent_error = r.transition_exponent * std::sqrt(r.log_covariance[8]);
    return r;
  }
}  // namespace pscreep
