// The box row of the enthalpy against central differences: d(U + p V)/dc and the Hessian's
// column of the box unknown c (the common length of `axes`) at `pack`, from differences of the
// energy and of the gradient in c.
#pragma once

#include "../../aggregate_dem/pack_energy.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace pscreep_test
{
  inline void expect_box_row_matches_differences(pscreep::aggregate_dem::PackEnergy &energy,
                                                 const pscreep::aggregate_dem::SpherePack &pack, double p,
                                                 const std::string &what)
  {
    using pscreep::aggregate_dem::SpherePack;
    const auto &axes = energy.box_axes();
    auto H_of = [&](const SpherePack &q) {
      energy.evaluate(q, true);
      return energy.energy(q, true, p);
    };
    energy.evaluate(pack, true);
    Eigen::VectorXd g;
    energy.gradient(pack, true, p, g);
    const Eigen::SparseMatrix<double> K = energy.hessian(pack, true, p, true);
    const unsigned int c_dof = 3 * pack.size();
    const double c = pack.box_coordinate(axes), h = 1e-6 * pack.mean_radius();
    SpherePack plus = pack, minus = pack;
    plus.set_box_coordinate(axes, c + h);
    minus.set_box_coordinate(axes, c - h);
    const double dH = (H_of(plus) - H_of(minus)) / (2. * h);
    EXPECT_NEAR(g[c_dof], dH, 1e-6 * std::abs(dH)) << what;
    Eigen::VectorXd g_plus, g_minus;
    energy.evaluate(plus, false);
    energy.gradient(plus, true, p, g_plus);
    energy.evaluate(minus, false);
    energy.gradient(minus, true, p, g_minus);
    const Eigen::VectorXd column = (g_plus - g_minus) / (2. * h);
    const Eigen::MatrixXd dense = Eigen::MatrixXd(K).selfadjointView<Eigen::Lower>();
    const double scale = column.cwiseAbs().maxCoeff();
    for (unsigned int d = 0; d <= c_dof; ++d)
      EXPECT_NEAR(dense(d, c_dof), column[d], 1e-5 * scale + 1e-9 * energy.stiffness_scale()) << what << " dof " << d;
  }
}  // namespace pscreep_test
