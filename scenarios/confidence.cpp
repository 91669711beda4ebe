#include "scenarios/confidence.h"

#include <cmath>
#include <stdexcept>

namespace plume::scenarios {

namespace {

// Two-sided standard normal quantile for kConfidenceLevel (Φ⁻¹(0.975)).
constexpr double kZ95 = 1.959963984540054;

// Continued fraction of the regularized incomplete beta function, modified
// Lentz method (Press et al., Numerical Recipes, 3rd ed., eq. 6.4.5).
double beta_continued_fraction(double a, double b, double x) {
  constexpr double kTiny = 1e-300;
  constexpr double kEps = 1e-15;
  const double qab = a + b, qap = a + 1.0, qam = a - 1.0;
  double c = 1.0;
  double d = 1.0 - qab * x / qap;
  if (std::fabs(d) < kTiny) d = kTiny;
  d = 1.0 / d;
  double h = d;
  for (int m = 1; m <= 500; ++m) {
    const double m2 = 2.0 * m;
    double aa = m * (b - m) * x / ((qam + m2) * (a + m2));
    d = 1.0 + aa * d;
    if (std::fabs(d) < kTiny) d = kTiny;
    c = 1.0 + aa / c;
    if (std::fabs(c) < kTiny) c = kTiny;
    d = 1.0 / d;
    h *= d * c;
    aa = -(a + m) * (qab + m) * x / ((a + m2) * (qap + m2));
    d = 1.0 + aa * d;
    if (std::fabs(d) < kTiny) d = kTiny;
    c = 1.0 + aa / c;
    if (std::fabs(c) < kTiny) c = kTiny;
    d = 1.0 / d;
    const double del = d * c;
    h *= del;
    if (std::fabs(del - 1.0) < kEps) break;
  }
  return h;
}

// I_x(a, b), the regularized incomplete beta function.
double incomplete_beta(double a, double b, double x) {
  if (x <= 0.0) return 0.0;
  if (x >= 1.0) return 1.0;
  const double front =
      std::exp(std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) + a * std::log(x) + b * std::log1p(-x));
  // The fraction converges fast for x < (a + 1) / (a + b + 2); use the
  // symmetry I_x(a, b) = 1 − I_{1−x}(b, a) elsewhere.
  if (x < (a + 1.0) / (a + b + 2.0)) return front * beta_continued_fraction(a, b, x) / a;
  return 1.0 - front * beta_continued_fraction(b, a, 1.0 - x) / b;
}

// Student t cumulative distribution: F(t) = 1 − ½ I_{ν/(ν+t²)}(ν/2, ½) for t ≥ 0.
double student_t_cdf(double t, double dof) {
  const double tail = 0.5 * incomplete_beta(0.5 * dof, 0.5, dof / (dof + t * t));
  return t >= 0.0 ? 1.0 - tail : tail;
}

}  // namespace

std::optional<Interval> wilson_interval(std::uint32_t k, std::uint32_t n) {
  if (n == 0) return std::nullopt;
  if (k > n) throw std::invalid_argument("wilson_interval: more successes than trials");
  const double nn = static_cast<double>(n);
  const double p = static_cast<double>(k) / nn;
  const double z2 = kZ95 * kZ95;
  const double denom = 1.0 + z2 / nn;
  const double centre = (p + z2 / (2.0 * nn)) / denom;
  const double half = kZ95 * std::sqrt(p * (1.0 - p) / nn + z2 / (4.0 * nn * nn)) / denom;
  // At k = 0 or k = n one bound is exactly 0 or 1; clamp the rounding.
  return Interval{k == 0 ? 0.0 : std::fmax(0.0, centre - half), k == n ? 1.0 : std::fmin(1.0, centre + half)};
}

double student_t_quantile(double p, double dof) {
  if (!(p > 0.0 && p < 1.0)) throw std::invalid_argument("student_t_quantile: p must be in (0, 1)");
  if (!(dof >= 1.0)) throw std::invalid_argument("student_t_quantile: at least one degree of freedom");
  if (p < 0.5) return -student_t_quantile(1.0 - p, dof);
  // Bisection on the monotone CDF; the 0.975 quantile is 12.7 at one degree of
  // freedom, so the bracket [0, 1e4] holds every p this project asks for.
  double lo = 0.0, hi = 1e4;
  for (int i = 0; i < 200 && hi - lo > 1e-12 * (1.0 + lo); ++i) {
    const double mid = 0.5 * (lo + hi);
    (student_t_cdf(mid, dof) < p ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

std::optional<Interval> MeanAccumulator::interval() const {
  if (n_ < 2) return std::nullopt;
  const double nn = static_cast<double>(n_);
  const double sd = std::sqrt(m2_ / (nn - 1.0));
  const double half = student_t_quantile(0.5 + 0.5 * kConfidenceLevel, nn - 1.0) * sd / std::sqrt(nn);
  const double m = sum_ / nn;
  return Interval{m - half, m + half};
}

std::optional<double> RatioAccumulator::ratio() const {
  double y = 0.0, x = 0.0;
  for (std::size_t i = 0; i < ys_.size(); ++i) y += ys_[i], x += xs_[i];
  return x > 0.0 ? std::optional<double>(y / x) : std::nullopt;
}

std::optional<Interval> RatioAccumulator::interval() const {
  const std::size_t n = ys_.size();
  if (n < 2) return std::nullopt;
  const double r = *ratio();
  double x_sum = 0.0, residual2 = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    x_sum += xs_[i];
    const double e = ys_[i] - r * xs_[i];
    residual2 += e * e;
  }
  const double nn = static_cast<double>(n);
  const double x_mean = x_sum / nn;
  const double se = std::sqrt(residual2 / (nn * (nn - 1.0))) / x_mean;
  const double half = student_t_quantile(0.5 + 0.5 * kConfidenceLevel, nn - 1.0) * se;
  return Interval{r - half, r + half};
}

}  // namespace plume::scenarios
