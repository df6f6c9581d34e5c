#include <catch2/catch.hpp>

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
