#pragma once
/// @file intrinsic_plasticity.hpp
/// Intrinsic plasticity (IP): each neuron adapts the gain a and bias b of y = tanh(a·z + b) by
/// stochastic gradient descent on the Kullback–Leibler divergence between its output
/// distribution and a target distribution (model.md §3.2). For every rule
///
///     Δb = −η · ∂L/∂b,      Δa = η/a + Δb·z,
///
/// where L is the per-sample KL loss. The rules and their derivation are in
/// docs/derivations.md:
/// - Weibull target on y' = (1 + y)/2 with shape k and scale λ_W (derived here for the paper,
///   which cites Dasgupta et al. 2013):
///       Δb = −η · ( 2y + 2(1 − y')·(k·(y'/λ_W)^k − (k − 1)) )
///   For k = 1 (exponential target with mean λ_W) this is twice Triesch's (2005) rule for a
///   logistic neuron evaluated at y', because y' = logistic(2(a·z + b)).
/// - Gaussian target N(μ, σ²) on y (Schrauwen et al. 2008):
///       Δb = −η · ( −μ/σ² + (y/σ²)·(2σ² + 1 − y² + μ·y) )
///
/// @code
///   neurohex::reservoir::IpParams ip;   // Weibull k = 2, λ_W = 0.3
///   reservoir.step(u);
///   neurohex::reservoir::adapt_intrinsic(ip, reservoir);   // uses the last z and y
/// @endcode
#include "neurohex/reservoir/params.hpp"
#include "neurohex/reservoir/reservoir.hpp"

namespace neurohex::reservoir {

/// Δb of the derived Weibull rule for a tanh neuron with output y.
double weibull_bias_step(double eta, double y, double shape, double scale);

/// Δb of Schrauwen et al.'s Gaussian rule for a tanh neuron with output y.
double gaussian_bias_step(double eta, double y, double mean, double std_dev);

/// Δb of Triesch's exponential rule for a LOGISTIC neuron with output y ∈ (0, 1) and target
/// mean mu; the reference for testing the Weibull rule's k = 1 case.
double triesch_bias_step(double eta, double y, double mu);

/// Δb of the configured rule (0 for IpRule::Off).
double ip_bias_step(const IpParams& ip, double y);

/// One IP update of every neuron from the reservoir's last net input z and activation y;
/// a is clamped to [min_gain, max_gain] and b to ±max_abs_bias. No heap allocation.
void adapt_intrinsic(const IpParams& ip, Reservoir& reservoir);

/// Density of the configured target at y ∈ (−1, 1) (Weibull on y' with the Jacobian 1/2, or
/// Gaussian), for measuring the KL divergence. Returns 0 for IpRule::Off.
double ip_target_density(const IpParams& ip, double y);

}  // namespace neurohex::reservoir
