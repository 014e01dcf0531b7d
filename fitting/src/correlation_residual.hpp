#pragma once
// Internal: the one cost functor. It predicts a term's quantity from the coefficient blocks
// through the correlation templates of roughsphere/model/correlations.hpp (the same code the
// compact model runs with double), and returns the weighted relative difference.
#include <cmath>

#include "residual_terms.hpp"
#include "roughsphere/model/correlations.hpp"

namespace roughsphere::fitting::detail {

class CorrelationResidual {
 public:
  CorrelationResidual(const ResidualTerm& term, const PredictionModel& model)
      : term_(term), model_(model) {}

  /// The predicted value of the term's quantity (T = double or ceres::Jet).
  template <class T>
  T predict(const T* c17, const T* c18, const T* c20, const T* calt) const {
    const T alpha(term_.alpha), tau(term_.tau);
    // P0': observed (paper's procedure on the full-model sweep) or Eq. 17 (measurement sets).
    const T p0 = term_.P0_known ? T(*term_.P0_known) : correlation::p0_ratio_eq17(alpha, tau, c17);
    switch (term_.quantity) {
      case Quantity::P0_ratio: return correlation::p0_ratio_eq17(alpha, tau, c17);
      case Quantity::a_L_ratio: return radius(p0, alpha, tau, c18, calt);
      case Quantity::omega_b_edge_ratio:  // Eq. 20: w_b'(1) = 1 / D
        return T(1.0) / edge_denominator(p0, c20);
      case Quantity::kappa_ratio: {
        const T a_L = radius(p0, alpha, tau, c18, calt);
        return correlation::kappa_ratio_eq24(p0, a_L, edge_denominator(p0, c20));
      }
    }
    return T(0.0);
  }

  template <class T>
  bool operator()(const T* c17, const T* c18, const T* c20, const T* calt, T* residual) const {
    residual[0] = (predict(c17, c18, c20, calt) / T(term_.observed) - T(1.0)) * T(term_.weight);
    // A trial step can leave a correlation's domain (a power of a negative base): report the
    // evaluation as failed, so that Ceres shrinks the step quietly instead of logging a NaN block.
    using std::isfinite;
    return isfinite(residual[0]);
  }

 private:
  template <class T>
  T radius(const T& p0, const T& alpha, const T& tau, const T* c18, const T* calt) const {
    if (model_.radius == RadiusModel::alt) return correlation::a_L_ratio_alt(alpha, tau, calt);
    return model_.eq18_continuous
               ? correlation::a_L_ratio_eq18_continuous(p0, c18, model_.branch_point)
               : correlation::a_L_ratio_eq18(p0, c18, model_.branch_point);
  }

  template <class T>
  T edge_denominator(const T& p0, const T* c20) const {
    if (!model_.eq20_hertz_limit) return correlation::edge_denominator_eq20(p0, c20);
    const T pinned[3] = {c20[0], correlation::eq20_hertz_factor(c20), c20[2]};
    return correlation::edge_denominator_eq20(p0, pinned);
  }

  ResidualTerm term_;
  PredictionModel model_;
};

}  // namespace roughsphere::fitting::detail
