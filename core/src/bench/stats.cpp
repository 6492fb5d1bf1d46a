// Student's t distribution through the regularized incomplete beta function, sample summaries
// and box-plot statistics (bench_stats.hpp).
#include <algorithm>
#include <cmath>
#include <limits>

#include "hyposcope/bench/bench_stats.hpp"

namespace hyposcope {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The continued fraction of I_x(a, b) (its even and odd terms d_2m, d_2m+1), evaluated by the
// modified Lentz method. Converges quickly for x < (a + 1) / (a + b + 2).
double betaContinuedFraction(double a, double b, double x) {
  constexpr double kTiny = 1e-300;
  constexpr double kEps = 1e-15;
  double c = 1.0;
  double d = 1.0 - (a + b) * x / (a + 1.0);
  if (std::fabs(d) < kTiny) d = kTiny;
  d = 1.0 / d;
  double h = d;
  for (int m = 1; m <= 1000; ++m) {
    const double m2 = 2.0 * m;
    // d_2m = m (b - m) x / ((a + 2m - 1)(a + 2m))
    double term = m * (b - m) * x / ((a + m2 - 1.0) * (a + m2));
    d = 1.0 + term * d;
    if (std::fabs(d) < kTiny) d = kTiny;
    c = 1.0 + term / c;
    if (std::fabs(c) < kTiny) c = kTiny;
    d = 1.0 / d;
    h *= d * c;
    // d_2m+1 = -(a + m)(a + b + m) x / ((a + 2m)(a + 2m + 1))
    term = -(a + m) * (a + b + m) * x / ((a + m2) * (a + m2 + 1.0));
    d = 1.0 + term * d;
    if (std::fabs(d) < kTiny) d = kTiny;
    c = 1.0 + term / c;
    if (std::fabs(c) < kTiny) c = kTiny;
    d = 1.0 / d;
    const double step = d * c;
    h *= step;
    if (std::fabs(step - 1.0) < kEps) break;
  }
  return h;
}

// The regularized incomplete beta function I_x(a, b), 0 <= x <= 1.
double incompleteBeta(double a, double b, double x) {
  if (x <= 0.0) return 0.0;
  if (x >= 1.0) return 1.0;
  const double logFront =
      std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) + a * std::log(x) + b * std::log1p(-x);
  const double front = std::exp(logFront);
  if (x < (a + 1.0) / (a + b + 2.0)) return front * betaContinuedFraction(a, b, x) / a;
  return 1.0 - front * betaContinuedFraction(b, a, 1.0 - x) / b;
}

// P(T > t) for t >= 0, computed directly (not as 1 - cdf) so small tails keep their precision.
double upperTail(double t, double df) {
  const double x = df / (df + t * t);
  return 0.5 * incompleteBeta(df / 2.0, 0.5, x);
}

}  // namespace

double studentTCdf(double t, double df) {
  if (!(df > 0.0) || std::isnan(t)) return kNaN;
  if (std::isinf(t)) return t > 0 ? 1.0 : 0.0;
  const double tail = upperTail(std::fabs(t), df);
  return t >= 0.0 ? 1.0 - tail : tail;
}

double studentTQuantile(double p, double df) {
  if (!(df > 0.0) || !(p > 0.0) || !(p < 1.0)) return kNaN;
  if (p == 0.5) return 0.0;
  if (p < 0.5) return -studentTQuantile(1.0 - p, df);
  // Solve upperTail(t) == 1 - p for t > 0; the tail falls monotonically in t.
  const double target = 1.0 - p;
  double lo = 0.0;
  double hi = 1.0;
  while (upperTail(hi, df) > target) {
    lo = hi;
    hi *= 2.0;
    if (hi > 1e300) return std::numeric_limits<double>::infinity();
  }
  for (int i = 0; i < 2000 && hi - lo > 1e-14 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (upperTail(mid, df) > target) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  return 0.5 * (lo + hi);
}

double quantileSorted(std::span<const double> sorted, double p) {
  if (sorted.empty() || std::isnan(p)) return kNaN;
  p = std::clamp(p, 0.0, 1.0);
  const double h = static_cast<double>(sorted.size() - 1) * p;
  const auto lo = static_cast<std::size_t>(std::floor(h));
  if (lo + 1 >= sorted.size()) return sorted.back();
  return sorted[lo] + (h - static_cast<double>(lo)) * (sorted[lo + 1] - sorted[lo]);
}

SampleSummary summarize(std::span<const double> values) {
  SampleSummary s;
  s.n = values.size();
  if (s.n == 0) {
    s.mean = s.stddev = s.ci95 = s.min = s.q1 = s.median = s.q3 = s.max = kNaN;
    return s;
  }
  std::vector<double> sorted(values.begin(), values.end());
  std::sort(sorted.begin(), sorted.end());
  double sum = 0.0;
  for (double v : sorted) sum += v;
  s.mean = sum / static_cast<double>(s.n);
  if (s.n >= 2) {
    double ss = 0.0;
    for (double v : sorted) ss += (v - s.mean) * (v - s.mean);
    s.stddev = std::sqrt(ss / static_cast<double>(s.n - 1));
    s.ci95 = studentTQuantile(0.975, static_cast<double>(s.n - 1)) * s.stddev /
             std::sqrt(static_cast<double>(s.n));
  } else {
    s.stddev = s.ci95 = kNaN;
  }
  s.min = sorted.front();
  s.max = sorted.back();
  s.q1 = quantileSorted(sorted, 0.25);
  s.median = quantileSorted(sorted, 0.5);
  s.q3 = quantileSorted(sorted, 0.75);
  return s;
}

BoxStats boxStats(std::span<const double> values) {
  BoxStats b;
  b.n = values.size();
  if (b.n == 0) {
    b.q1 = b.median = b.q3 = b.whiskerLow = b.whiskerHigh = kNaN;
    return b;
  }
  std::vector<double> sorted(values.begin(), values.end());
  std::sort(sorted.begin(), sorted.end());
  b.q1 = quantileSorted(sorted, 0.25);
  b.median = quantileSorted(sorted, 0.5);
  b.q3 = quantileSorted(sorted, 0.75);
  const double iqr = b.q3 - b.q1;
  const double lowFence = b.q1 - 1.5 * iqr;
  const double highFence = b.q3 + 1.5 * iqr;
  b.whiskerLow = b.q1;
  b.whiskerHigh = b.q3;
  for (double v : sorted) {
    if (v < lowFence || v > highFence) {
      b.outliers.push_back(v);
    } else {
      b.whiskerLow = std::min(b.whiskerLow, v);
      b.whiskerHigh = std::max(b.whiskerHigh, v);
    }
  }
  return b;
}

}  // namespace hyposcope
