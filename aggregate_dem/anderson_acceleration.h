// Anderson acceleration of a fixed-point iteration x <- x + f(x), here the chord steps of a
// creep stage (f = -H0^-1 g(x), H0 the reference factorisation): the next step is f minus the
// combination of the last `memory` differences of iterates and steps that best cancels f
// (least squares). For a linear map this is GMRES on H0^-1 H: the few directions where H0
// misdescribes the current Hessian H (contacts that opened or closed since the reference),
// along which the plain chord steps stall, are learned from the steps themselves.
#pragma once

#include <Eigen/Core>

#include <deque>

namespace pscreep
{
  class AndersonAcceleration
  {
  public:
    explicit AndersonAcceleration(unsigned int memory) : memory_(memory) {}
    /// The accelerated step from the iterate `x` whose fixed-point step is `f` (the plain
    /// step while there is no history, or with memory 0).
    void step(const Eigen::VectorXd &x, const Eigen::VectorXd &f, Eigen::VectorXd &step);
    /// Forgets the history (after an iterate that made the residual grow).
    void reset();

  private:
    unsigned int memory_;
    std::deque<Eigen::VectorXd> dx_, df_;
    Eigen::VectorXd x_last_, f_last_;
    bool has_last_ = false;
  };
}  // namespace pscreep
