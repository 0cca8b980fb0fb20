#include "anderson_acceleration.h"

#include <Eigen/Dense>

namespace pscreep
{
  void AndersonAcceleration::reset()
  {
    dx_.clear();
    df_.clear();
    has_last_ = false;
  }

  void AndersonAcceleration::step(const Eigen::VectorXd &x, const Eigen::VectorXd &f, Eigen::VectorXd &step)
  {
    step = f;
    if (memory_ == 0) return;
    if (has_last_)
      {
        dx_.push_back(x - x_last_);
        df_.push_back(f - f_last_);
        if (dx_.size() > memory_)
          {
            dx_.pop_front();
            df_.pop_front();
          }
      }
    x_last_ = x;
    f_last_ = f;
    has_last_ = true;
    const int k = static_cast<int>(df_.size());
    if (k == 0) return;
    // gamma = argmin |f - dF gamma|, from the normal equations (dot products in a fixed
    // order: bitwise the same for any thread count), lightly regularised against collinear
    // columns.
    Eigen::MatrixXd G(k, k);
    Eigen::VectorXd b(k);
    for (int i = 0; i < k; ++i)
      {
        b[i] = df_[i].dot(f);
        for (int j = 0; j <= i; ++j) G(i, j) = G(j, i) = df_[i].dot(df_[j]);
      }
    G.diagonal().array() += 1e-10 * G.diagonal().maxCoeff() + 1e-300;
    const Eigen::VectorXd gamma = G.ldlt().solve(b);
    for (int i = 0; i < k; ++i) step -= gamma[i] * (dx_[i] + df_[i]);
  }
}  // namespace pscreep
