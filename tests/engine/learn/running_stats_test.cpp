#include <catch2/catch.hpp>

#include <cmath>

#include "engine/learn/running_stats.h"

using namespace squama;

TEST_CASE("running stats: merged batches equal the statistics of all samples") {
  Eigen::MatrixXd all(2, 7);
  all << 1, 2, 3, 4, 5, 6, 7, -1, 0, 4, 4, 9, 2, 2;
  RunningMeanStd s(2);
  s.count = 0;  // no prior: compare against the exact moments
  s.update(all.leftCols(3));
  s.update(all.rightCols(4));
  Eigen::VectorXd mean = all.rowwise().mean();
  Eigen::VectorXd var = (all.colwise() - mean).array().square().rowwise().mean();
  CHECK((s.mean - mean).norm() < 1e-12);
  CHECK((s.var - var).norm() < 1e-12);
  CHECK(s.count == 7);
}

TEST_CASE("running stats: the observation normalizer standardizes then clips") {
  ObsNormalizer n;
  n.stats = RunningMeanStd(2);
  n.stats.mean << 1.0, 0.0;
  n.stats.var << 4.0, 1e-6;
  n.clip = 5.0;
  const double x[2] = {3.0, 1.0};
  double out[2];
  n.apply(x, out);
  CHECK(out[0] == Approx(1.0).epsilon(1e-6));
  CHECK(out[1] == 5.0);
}

TEST_CASE("running stats: the normalizer leaves design entries untouched whatever the data") {
  // Rows 0-1: design inputs cos d, sin d, constant on one design (their
  // running variance would collapse to ~0); row 2: an ordinary input.
  Eigen::MatrixXd batch(3, 50);
  for (int c = 0; c < 50; ++c) batch.col(c) << std::cos(0.3), std::sin(0.3), 10.0 + (c % 7);
  ObsNormalizer n;
  n.stats = RunningMeanStd(3);
  n.fix_leading(2);
  for (int k = 0; k < 5; ++k) n.update(batch);
  CHECK(n.stats.mean[0] == 0.0);
  CHECK(n.stats.var[0] == 1.0);
  CHECK(n.stats.mean[2] == Approx(13.0).epsilon(0.02));
  // A design 10 deg away passes through exactly; the ordinary input is standardized.
  const double x[3] = {std::cos(0.3 + 0.1745), std::sin(0.3 + 0.1745), 13.0};
  double out[3];
  n.apply(x, out);
  CHECK(out[0] == x[0]);
  CHECK(out[1] == x[1]);
  CHECK(std::abs(out[2]) < 0.1);
  // Without the fixed scaling the same data send the nearby design to the clip.
  ObsNormalizer plain;
  plain.stats = RunningMeanStd(3);
  for (int k = 0; k < 5; ++k) plain.update(batch);
  plain.apply(x, out);
  CHECK(std::abs(out[0]) == plain.clip);
}
