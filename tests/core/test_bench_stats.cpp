// Benchmark statistics against values computed by hand: the closed forms of Student's t for 1, 2
// and 4 degrees of freedom, printed t tables, and small samples worked on paper.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "hyposcope/bench/bench_stats.hpp"

namespace hyposcope {
namespace {

constexpr double kPi = std::numbers::pi;

// Closed forms of the t quantile (Hill 1970, and textbook derivations of the t density).
double tQuantileDf1(double p) {
  return std::tan(kPi * (p - 0.5));
}
double tQuantileDf2(double p) {
  return (2 * p - 1) / std::sqrt(2 * p * (1 - p));
}
double tQuantileDf4(double p) {  // upper half, p > 0.5
  const double a = 4 * p * (1 - p);
  const double q = std::cos(std::acos(std::sqrt(a)) / 3) / std::sqrt(a);
  return 2 * std::sqrt(q - 1);
}

TEST(StudentT, QuantileMatchesClosedForms) {
  for (double p : {0.6, 0.75, 0.9, 0.95, 0.975, 0.99, 0.999}) {
    EXPECT_NEAR(studentTQuantile(p, 1), tQuantileDf1(p), 1e-9 * tQuantileDf1(p)) << p;
    EXPECT_NEAR(studentTQuantile(p, 2), tQuantileDf2(p), 1e-9 * tQuantileDf2(p)) << p;
    EXPECT_NEAR(studentTQuantile(p, 4), tQuantileDf4(p), 1e-9 * tQuantileDf4(p)) << p;
  }
  // tan(0.475 pi) and 0.95 / sqrt(0.04875), worked by hand.
  EXPECT_NEAR(studentTQuantile(0.975, 1), 12.7062047, 1e-6);
  EXPECT_NEAR(studentTQuantile(0.975, 2), 4.3026527, 1e-6);
}

TEST(StudentT, QuantileMatchesPrintedTables) {
  // Two-sided 95% critical values as printed in statistics tables (3 decimals).
  const std::pair<double, double> table[] = {{3, 3.182},  {5, 2.571},  {7, 2.365},  {10, 2.228},
                                             {20, 2.086}, {30, 2.042}, {60, 2.000}, {120, 1.980}};
  for (auto [df, t] : table) EXPECT_NEAR(studentTQuantile(0.975, df), t, 5e-4) << "df " << df;
  EXPECT_NEAR(studentTQuantile(0.995, 10), 3.169, 5e-4);
  EXPECT_NEAR(studentTQuantile(0.95, 15), 1.753, 5e-4);
  // Many degrees of freedom: the normal quantile 1.959964.
  EXPECT_NEAR(studentTQuantile(0.975, 1e7), 1.959964, 1e-5);
}

TEST(StudentT, QuantileIsSymmetricAndInvertsTheCdf) {
  for (double df : {1.0, 2.5, 9.0, 220.0}) {
    EXPECT_EQ(studentTQuantile(0.5, df), 0.0);
    for (double p : {0.01, 0.2, 0.7, 0.975}) {
      const double t = studentTQuantile(p, df);
      EXPECT_NEAR(studentTQuantile(1 - p, df), -t, 1e-9 * (1 + std::fabs(t)));
      EXPECT_NEAR(studentTCdf(t, df), p, 1e-10);
    }
  }
}

TEST(StudentT, CdfMatchesClosedForms) {
  for (double t : {-7.0, -1.0, 0.0, 0.3, 2.0, 40.0}) {
    EXPECT_NEAR(studentTCdf(t, 1), 0.5 + std::atan(t) / kPi, 1e-12) << t;
    EXPECT_NEAR(studentTCdf(t, 2), 0.5 + t / (2 * std::sqrt(2 + t * t)), 1e-12) << t;
  }
}

TEST(StudentT, BadArgumentsGiveNaN) {
  EXPECT_TRUE(std::isnan(studentTQuantile(0.0, 3)));
  EXPECT_TRUE(std::isnan(studentTQuantile(1.0, 3)));
  EXPECT_TRUE(std::isnan(studentTQuantile(0.9, 0)));
  EXPECT_TRUE(std::isnan(studentTQuantile(NAN, 3)));
  EXPECT_TRUE(std::isnan(studentTCdf(1.0, -1)));
}

TEST(Summarize, MeanAndConfidenceIntervalByHand) {
  // 1..5: mean 3, s^2 = (4+1+0+1+4)/4 = 2.5, t(0.975, 4) = 2.776445 (closed form above),
  // half-width = 2.776445 * sqrt(2.5) / sqrt(5) = 1.963243.
  const std::vector<double> a{3, 1, 5, 2, 4};
  const SampleSummary s = summarize(a);
  EXPECT_EQ(s.n, 5u);
  EXPECT_DOUBLE_EQ(s.mean, 3.0);
  EXPECT_NEAR(s.stddev, std::sqrt(2.5), 1e-12);
  EXPECT_NEAR(s.ci95, 1.963243, 1e-6);
  EXPECT_EQ(s.min, 1.0);
  EXPECT_EQ(s.max, 5.0);
  EXPECT_EQ(s.q1, 2.0);
  EXPECT_EQ(s.median, 3.0);
  EXPECT_EQ(s.q3, 4.0);

  // 2 4 4 4 5 5 7 9: mean 5, squared deviations sum to 32, s^2 = 32/7, t(0.975, 7) = 2.364624
  // (tables), half-width = 2.364624 * sqrt(32/7) / sqrt(8) = 1.787488.
  const std::vector<double> b{2, 4, 4, 4, 5, 5, 7, 9};
  const SampleSummary t = summarize(b);
  EXPECT_DOUBLE_EQ(t.mean, 5.0);
  EXPECT_NEAR(t.ci95, 1.787488, 1e-5);
  EXPECT_EQ(t.median, 4.5);
}

TEST(Summarize, SmallSamples) {
  const SampleSummary empty = summarize(std::vector<double>{});
  EXPECT_EQ(empty.n, 0u);
  EXPECT_TRUE(std::isnan(empty.mean));
  EXPECT_TRUE(std::isnan(empty.ci95));
  const SampleSummary one = summarize(std::vector<double>{0.25});
  EXPECT_EQ(one.n, 1u);
  EXPECT_EQ(one.mean, 0.25);
  EXPECT_EQ(one.median, 0.25);
  EXPECT_TRUE(std::isnan(one.stddev));
  EXPECT_TRUE(std::isnan(one.ci95));
  // Two equal values: no spread, an interval of zero width.
  const SampleSummary same = summarize(std::vector<double>{2, 2});
  EXPECT_EQ(same.ci95, 0.0);
}

TEST(Quantile, LinearInterpolationType7) {
  const std::vector<double> s{1, 2, 3, 4};
  EXPECT_DOUBLE_EQ(quantileSorted(s, 0.25), 1.75);  // h = 3 * 0.25 = 0.75
  EXPECT_DOUBLE_EQ(quantileSorted(s, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(quantileSorted(s, 0.75), 3.25);
  EXPECT_DOUBLE_EQ(quantileSorted(s, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(quantileSorted(s, 1.0), 4.0);
  EXPECT_DOUBLE_EQ(quantileSorted(std::vector<double>{7}, 0.3), 7.0);
  EXPECT_TRUE(std::isnan(quantileSorted(std::vector<double>{}, 0.5)));
}

TEST(BoxStats, WhiskersStopAtOneAndAHalfIqr) {
  // 1..8 and 100: q1 = x[2] = 3, q3 = x[6] = 7, IQR 4, fences -3 and 13.
  const std::vector<double> v{100, 1, 2, 3, 4, 5, 6, 7, 8};
  const BoxStats b = boxStats(v);
  EXPECT_EQ(b.n, 9u);
  EXPECT_EQ(b.q1, 3.0);
  EXPECT_EQ(b.median, 5.0);
  EXPECT_EQ(b.q3, 7.0);
  EXPECT_EQ(b.whiskerLow, 1.0);
  EXPECT_EQ(b.whiskerHigh, 8.0);
  ASSERT_EQ(b.outliers.size(), 1u);
  EXPECT_EQ(b.outliers[0], 100.0);

  // -50 and 10..14: q1 = x[1] + 0.25 = 10.25, q3 = x[3] + 0.75 = 12.75, IQR 2.5, fences 6.5
  // and 16.5.
  const BoxStats low = boxStats(std::vector<double>{10, 11, -50, 12, 13, 14});
  EXPECT_DOUBLE_EQ(low.q1, 10.25);
  EXPECT_DOUBLE_EQ(low.q3, 12.75);
  EXPECT_EQ(low.whiskerLow, 10.0);
  EXPECT_EQ(low.whiskerHigh, 14.0);
  ASSERT_EQ(low.outliers.size(), 1u);
  EXPECT_EQ(low.outliers[0], -50.0);

  const BoxStats none = boxStats(std::vector<double>{});
  EXPECT_EQ(none.n, 0u);
  EXPECT_TRUE(std::isnan(none.median));
  EXPECT_TRUE(none.outliers.empty());
}

}  // namespace
}  // namespace hyposcope
