#pragma once
// 95 % confidence intervals for the figures a batch reports (pure: the
// standard library only).
//   rates — Wilson score interval (Wilson 1927; Agresti & Coull 1998 show it
//           keeps close to its nominal coverage even at rates near 0 or 1,
//           where Table I's success rates sit and the normal interval fails);
//   means — Student t interval, x̄ ± t_{0.975, n−1} · s / √n, from a running
//           mean and variance (Welford 1962). Error and time distributions are
//           skewed, but with tens to thousands of runs the t interval of the
//           mean is close to nominal (central limit), and it is reproducible
//           without resampling.

#include <cstdint>
#include <optional>
#include <vector>

namespace plume::scenarios {

inline constexpr double kConfidenceLevel = 0.95;

struct Interval {
  double lo = 0.0;
  double hi = 0.0;
};

// Wilson score interval of k successes in n trials at kConfidenceLevel;
// nullopt when n = 0.
std::optional<Interval> wilson_interval(std::uint32_t k, std::uint32_t n);

// Quantile of Student's t distribution with `dof` degrees of freedom (dof ≥ 1)
// at probability p in (0, 1), from the regularized incomplete beta function.
double student_t_quantile(double p, double dof);

// Mean and sample variance of a stream of values, one pass (Welford).
class MeanAccumulator {
 public:
  void add(double x) {
    ++n_;
    sum_ += x;
    const double d = x - mean_;
    mean_ += d / static_cast<double>(n_);
    m2_ += d * (x - mean_);
  }
  std::uint32_t count() const { return n_; }
  // Σx / n: the plain sum, so a reported mean does not depend on the order of
  // the runs in the last bits beyond what summation already does.
  std::optional<double> mean() const { return n_ ? std::optional<double>(sum_ / n_) : std::nullopt; }
  // t interval of the mean at kConfidenceLevel; nullopt for fewer than 2 values.
  std::optional<Interval> interval() const;

 private:
  std::uint32_t n_ = 0;
  double sum_ = 0.0;
  double mean_ = 0.0;  // Welford's running mean, for m2_
  double m2_ = 0.0;  // sum of squared deviations from the running mean
};

// A ratio of sums over clusters, Σy / Σx (e.g. the mean time between LCDPs:
// summed intervals over counted intervals, one cluster per run), with the
// delta-method interval that treats the clusters, not the items, as the
// independent draws (Cochran, Sampling Techniques, 3rd ed., eq. 6.13):
// var(r) ≈ Σ(y_i − r x_i)² / (n (n − 1) x̄²), over the n clusters with x > 0,
// with Student t at n − 1 degrees of freedom.
class RatioAccumulator {
 public:
  void add(double y, double x) {
    if (!(x > 0.0)) return;
    ys_.push_back(y);
    xs_.push_back(x);
  }
  std::optional<double> ratio() const;
  std::optional<Interval> interval() const;  // nullopt for fewer than 2 clusters

 private:
  std::vector<double> ys_, xs_;
};

}  // namespace plume::scenarios
