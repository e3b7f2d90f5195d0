// The false-alarm limit's tail fit (core/change/ChangeClusters.h) on excess volumes with a known
// distribution: exponential noise, with and without real changes mixed in.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "core/change/ChangeClusters.h"

namespace sw {
namespace {

std::vector<double> exponentialExcess(std::size_t n, double scale, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::exponential_distribution<double> draw(1.0 / scale);
  std::vector<double> out(n);
  for (double& x : out)
    x = draw(rng);
  return out;
}

TEST(ExcessTail, LimitOfExponentialNoiseIsWhereTheTailExpectsTheRate) {
  constexpr double kScale = 1e-4;  // 0.1 L
  const std::vector<double> noise = exponentialExcess(20000, kScale, 1);
  // 1000 m of shaft at 1 false change per 100 m: 10 allowed of 10,000 above the median.
  const ExcessTail tail = fitExcessTail(noise, 1000.0, 1.0);
  EXPECT_NEAR(tail.scale_m3, kTailToBody * kScale, 0.05 * kScale);
  const double expected = kScale * (std::log(2.0) + kTailToBody * std::log(0.5 * 20000 / 10.0));
  EXPECT_NEAR(tail.limit_m3, expected, 0.05 * expected);
  // The noise itself passes it less often than allowed: the far tail is taken as heavier.
  std::size_t above = 0;
  for (double x : exponentialExcess(20000, kScale, 2))
    above += x >= tail.limit_m3;
  EXPECT_LE(above, 10u);
  // Halving the rate raises the limit by one tail scale times ln 2.
  EXPECT_NEAR(fitExcessTail(noise, 1000.0, 0.5).limit_m3 - tail.limit_m3,
              tail.scale_m3 * std::log(2.0), 1e-9);
}

TEST(ExcessTail, RealChangesAmongTheClustersHardlyMoveTheLimit) {
  constexpr double kScale = 1e-4;
  std::vector<double> clusters = exponentialExcess(400, kScale, 3);
  const double clean = fitExcessTail(clusters, 25.0, 0.05).limit_m3;
  // A short shaft with many changes: a tenth of the clusters are real and large.
  for (int i = 0; i < 40; ++i)
    clusters.push_back(2e-3 + 1e-4 * i);
  const double mixed = fitExcessTail(clusters, 25.0, 0.05).limit_m3;
  EXPECT_GT(mixed, clean);
  EXPECT_LT(mixed, 1.3 * clean);
}

TEST(ExcessTail, NoLimitWithoutATailToFit) {
  const std::vector<double> few = exponentialExcess(kMinTailClusters - 1, 1e-4, 4);
  EXPECT_EQ(fitExcessTail(few, 100.0, 0.05).limit_m3, 0.0);
  const std::vector<double> enough = exponentialExcess(500, 1e-4, 5);
  EXPECT_EQ(fitExcessTail(enough, 100.0, 0.0).limit_m3, 0.0);  // switched off
  EXPECT_EQ(fitExcessTail(enough, 0.0, 0.05).limit_m3, 0.0);   // nothing compared
  EXPECT_GT(fitExcessTail(enough, 100.0, 0.05).limit_m3, 0.0);
}

}  // namespace
}  // namespace sw
