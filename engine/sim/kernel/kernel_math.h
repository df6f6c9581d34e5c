// The planar kernel's own exp and sincos: plain IEEE double arithmetic (the
// kernel is built with -ffp-contract=off), so a step gives the same bits on
// every machine, whatever libm or CPU dispatch it has. Both are within a few
// ulp of the correctly rounded result on the ranges the kernel uses.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>

namespace squama::kernel {

// 2^(j/32), j = 0..31, correctly rounded.
inline constexpr double kExp2Table[32] = {
    0x1.0000000000000p+0, 0x1.059b0d3158574p+0, 0x1.0b5586cf9890fp+0, 0x1.11301d0125b51p+0,
    0x1.172b83c7d517bp+0, 0x1.1d4873168b9aap+0, 0x1.2387a6e756238p+0, 0x1.29e9df51fdee1p+0,
    0x1.306fe0a31b715p+0, 0x1.371a7373aa9cbp+0, 0x1.3dea64c123422p+0, 0x1.44e086061892dp+0,
    0x1.4bfdad5362a27p+0, 0x1.5342b569d4f82p+0, 0x1.5ab07dd485429p+0, 0x1.6247eb03a5585p+0,
    0x1.6a09e667f3bcdp+0, 0x1.71f75e8ec5f74p+0, 0x1.7a11473eb0187p+0, 0x1.82589994cce13p+0,
    0x1.8ace5422aa0dbp+0, 0x1.93737b0cdc5e5p+0, 0x1.9c49182a3f090p+0, 0x1.a5503b23e255dp+0,
    0x1.ae89f995ad3adp+0, 0x1.b7f76f2fb5e47p+0, 0x1.c199bdd85529cp+0, 0x1.cb720dcef9069p+0,
    0x1.d5818dcfba487p+0, 0x1.dfc97337b9b5fp+0, 0x1.ea4afa2a490dap+0, 0x1.f50765b6e4540p+0};

// e^x for x in [-708, 0] (the softmax weights use [-40, 0]); below -708
// returns 0. x = k ln2/32 + r with |r| <= ln2/64 (Cody-Waite: k ln2/32 in two
// parts), e^x = 2^(k/32) e^r with 2^(j/32) from the table and e^r - 1 a
// degree-6 Taylor polynomial (truncation < 4e-18) in Estrin's form.
inline double exp_neg(double x) {
  if (x < -708.0) return 0.0;
  constexpr double kInvStep = 0x1.71547652b82fep+5;  // 32 / ln2
  constexpr double kStepHi =
      0x1.62e42fefa3800p-6;  // ln2 / 32, 42 significant bits: k * hi is exact
  constexpr double kStepLo = 0x1.ef35793c76730p-50;
  const double k = std::floor(x * kInvStep + 0.5);
  const double r = (x - k * kStepHi) - k * kStepLo;
  const int64_t ki = static_cast<int64_t>(k);  // in [-32687, 0]
  const double t = kExp2Table[ki & 31];
  const double r2 = r * r;
  const double p = (r + r2 * (0.5 + r * (1.0 / 6.0))) +
                   (r2 * r2) * ((1.0 / 24.0 + r * (1.0 / 120.0)) + r2 * (1.0 / 720.0));
  // t (1 + p) 2^(ki >> 5): the power of two from its exponent bits (ki >> 5 >= -1022, a normal
  // number).
  const uint64_t bits = static_cast<uint64_t>((ki >> 5) + 1023) << 52;
  double scale;
  std::memcpy(&scale, &bits, sizeof scale);
  return (t + t * p) * scale;
}

struct SinCos {
  double s = 0.0;
  double c = 1.0;
};

// The largest |x| sincos() reduces exactly: k * kPio2Hi is exact for |k| < 2^20.
constexpr double kSinCosRange = 1.0e6;

// sin and cos of x, |x| <= kSinCosRange (a larger angle, which only a
// diverged state has, returns NaN). Reduction by pi/2 in three parts
// (Cody-Waite), then the Taylor series on |r| <= pi/4 to degree 17 / 18.
inline SinCos sincos(double x) {
  if (!(std::abs(x) <= kSinCosRange)) return {std::nan(""), std::nan("")};
  constexpr double kTwoOverPi = 6.36619772367581382433e-01;
  constexpr double kPio2Hi = 1.57079632673412561417e+00;  // first 33 bits of pi/2
  constexpr double kPio2Mid = 6.07710050630396597660e-11;
  constexpr double kPio2Lo = 2.02226624871116645580e-21;
  const double k = std::floor(x * kTwoOverPi + 0.5);
  const double r = ((x - k * kPio2Hi) - k * kPio2Mid) - k * kPio2Lo;
  const double r2 = r * r;
  // sin r = r - r^3 ps(r^2), ps = 1/3! - r^2/5! + ...; cos r = 1 - r^2 pc(r^2),
  // pc = 1/2! - r^2/4! + ...; coefficients highest degree first.
  constexpr double sc[] = {
      -1.0 / 355687428096000.0, 1.0 / 1307674368000.0, -1.0 / 6227020800.0, 1.0 / 39916800.0,
      -1.0 / 362880.0,          1.0 / 5040.0,          -1.0 / 120.0,        1.0 / 6.0};
  constexpr double cc[] = {1.0 / 6402373705728000.0,
                           -1.0 / 20922789888000.0,
                           1.0 / 87178291200.0,
                           -1.0 / 479001600.0,
                           1.0 / 3628800.0,
                           -1.0 / 40320.0,
                           1.0 / 720.0,
                           -1.0 / 24.0,
                           0.5};
  double ps = sc[0];
  for (int i = 1; i < 8; ++i) ps = ps * r2 + sc[i];
  double pc = cc[0];
  for (int i = 1; i < 9; ++i) pc = pc * r2 + cc[i];
  const double sin_r = r - r * r2 * ps;
  const double cos_r = 1.0 - r2 * pc;
  switch (static_cast<int64_t>(k) & 3) {
    case 0:
      return {sin_r, cos_r};
    case 1:
      return {cos_r, -sin_r};
    case 2:
      return {-sin_r, -cos_r};
    default:
      return {-cos_r, sin_r};
  }
}

}  // namespace squama::kernel
