// Statistics for the benchmark: sample mean with a 95% confidence interval from Student's t,
// quartiles and box-plot whiskers. Written here (no statistics library) and tested against values
// computed by hand and closed forms of the t distribution.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

namespace hyposcope {

// P(T <= t) for Student's t with df > 0 degrees of freedom (df may be fractional).
[[nodiscard]] double studentTCdf(double t, double df);
// The p-quantile of Student's t (0 < p < 1, df > 0): the t with studentTCdf(t, df) == p, to about
// 1e-12 relative. NaN for arguments outside those ranges.
[[nodiscard]] double studentTQuantile(double p, double df);

// The sample quantile at p in [0, 1] of an ascending-sorted sample, by linear interpolation
// between order statistics (Hyndman-Fan type 7, as numpy.percentile and R's default). NaN when
// the sample is empty.
[[nodiscard]] double quantileSorted(std::span<const double> sorted, double p);

// Summary of one sample. Every field is NaN when it is undefined (n == 0; stddev and ci95 need
// n >= 2).
struct SampleSummary {
  std::size_t n = 0;
  double mean = 0.0;
  double stddev = 0.0;  // sample standard deviation (n - 1 in the denominator)
  double ci95 = 0.0;    // half-width of the 95% interval of the mean: t(0.975, n-1) * s / sqrt(n)
  double min = 0.0;
  double q1 = 0.0;  // 25th percentile (type 7)
  double median = 0.0;
  double q3 = 0.0;  // 75th percentile
  double max = 0.0;
};
[[nodiscard]] SampleSummary summarize(std::span<const double> values);

// A box of a box plot: quartiles, whiskers at the most extreme data points within 1.5 IQR of the
// box (Tukey), and the points beyond them as outliers (ascending).
struct BoxStats {
  std::size_t n = 0;
  double q1 = 0.0;
  double median = 0.0;
  double q3 = 0.0;
  double whiskerLow = 0.0;
  double whiskerHigh = 0.0;
  std::vector<double> outliers;
};
// Empty sample: n == 0 and the other fields NaN.
[[nodiscard]] BoxStats boxStats(std::span<const double> values);

}  // namespace hyposcope
