// Internal to src/ocean: the complex exponential e^(re + i im) and the
// exponential e^x for four wave components at once, written with GCC/Clang
// vector extensions so that the same code runs on SSE2 and AVX.
//
// Accuracy: Taylor polynomials after Cody-Waite range reduction, within a
// few ulp of libm for |im| < 1e8 rad and re in [-700, 700] (clamped
// outside). Not for use outside src/ocean.
#pragma once

#include <cstdint>
#include <cstring>

#include "src/ocean/wave_field.h"

// The kernels are always inlined, so the ABI note GCC gives for 32-byte
// vectors passed by value on SSE2 never applies.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpsabi"

namespace auvdive::ocean::kernels {

inline constexpr int kLanes = 8;  // components per vector

typedef double Vd __attribute__((vector_size(8 * kLanes)));
typedef std::int64_t Vi __attribute__((vector_size(8 * kLanes)));

#define AUVDIVE_KERNEL_INLINE inline __attribute__((always_inline))

AUVDIVE_KERNEL_INLINE Vd splat(double v) {
  return v - Vd{};
}

AUVDIVE_KERNEL_INLINE Vd load(const double* p) {
  Vd v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

AUVDIVE_KERNEL_INLINE void store(double* p, Vd v) {
  std::memcpy(p, &v, sizeof v);
}

AUVDIVE_KERNEL_INLINE double hsum(Vd v) {
  static_assert(kLanes == 8);
  return ((v[0] + v[1]) + (v[2] + v[3])) + ((v[4] + v[5]) + (v[6] + v[7]));
}

AUVDIVE_KERNEL_INLINE Vd vmin(Vd a, Vd b) {
  return a < b ? a : b;
}
AUVDIVE_KERNEL_INLINE Vd vmax(Vd a, Vd b) {
  return a > b ? a : b;
}

// Adding 1.5 * 2^52 rounds to the nearest integer; the low bits of the sum
// then hold that integer (|x| < 2^51).
inline constexpr double kRoundMagic = 6755399441055744.0;
inline constexpr std::int64_t kRoundMagicBits = 0x4338000000000000LL;

// e^x, x clamped to [-700, 700].
AUVDIVE_KERNEL_INLINE Vd exp4(Vd x) {
  constexpr double kLog2e = 1.4426950408889634;
  constexpr double kLn2Hi = 6.93147180369123816490e-01;  // high bits of ln 2
  constexpr double kLn2Lo = 1.90821492927058770002e-10;  // ln 2 - kLn2Hi
  x = vmax(vmin(x, splat(700.0)), splat(-700.0));
  // x = n ln2 + r, |r| <= ln2 / 2
  const Vd t = x * kLog2e + kRoundMagic;
  const Vd n = t - kRoundMagic;
  const Vd r = (x - n * kLn2Hi) - n * kLn2Lo;
  // e^r by Taylor to r^13 (truncation < 1e-17 on |r| <= 0.347)
  Vd p = splat(1.0 / 6227020800.0);
  p = p * r + 1.0 / 479001600.0;
  p = p * r + 1.0 / 39916800.0;
  p = p * r + 1.0 / 3628800.0;
  p = p * r + 1.0 / 362880.0;
  p = p * r + 1.0 / 40320.0;
  p = p * r + 1.0 / 5040.0;
  p = p * r + 1.0 / 720.0;
  p = p * r + 1.0 / 120.0;
  p = p * r + 1.0 / 24.0;
  p = p * r + 1.0 / 6.0;
  p = p * r + 0.5;
  p = p * r + 1.0;
  p = p * r + 1.0;
  // times 2^n, built in the exponent bits
  const Vi ni = (Vi)t - kRoundMagicBits;
  const Vi scale_bits = (ni + 1023) << 52;
  return p * (Vd)scale_bits;
}

// (cos x, sin x).
AUVDIVE_KERNEL_INLINE void sincos4(Vd x, Vd* c_out, Vd* s_out) {
  constexpr double kTwoOverPi = 0.63661977236758134308;
  // pi/2 in three parts (Cody-Waite), the first two exact in products
  // with quadrant numbers below 2^29.
  constexpr double kPio2A = 1.57079625129699707031e+00;
  constexpr double kPio2B = 7.54978941586159635336e-08;
  constexpr double kPio2C = 5.39030285815811905290e-15;
  const Vd t = x * kTwoOverPi + kRoundMagic;
  const Vd q = t - kRoundMagic;
  const Vd r = ((x - q * kPio2A) - q * kPio2B) - q * kPio2C;
  const Vd r2 = r * r;
  // sin r to r^15, cos r to r^16 (truncation < 1e-16 on |r| <= pi/4)
  Vd sp = splat(-1.0 / 1307674368000.0);
  sp = sp * r2 + 1.0 / 6227020800.0;
  sp = sp * r2 - 1.0 / 39916800.0;
  sp = sp * r2 + 1.0 / 362880.0;
  sp = sp * r2 - 1.0 / 5040.0;
  sp = sp * r2 + 1.0 / 120.0;
  sp = sp * r2 - 1.0 / 6.0;
  const Vd s = r + r * r2 * sp;
  Vd cp = splat(1.0 / 20922789888000.0);
  cp = cp * r2 - 1.0 / 87178291200.0;
  cp = cp * r2 + 1.0 / 479001600.0;
  cp = cp * r2 - 1.0 / 3628800.0;
  cp = cp * r2 + 1.0 / 40320.0;
  cp = cp * r2 - 1.0 / 720.0;
  cp = cp * r2 + 1.0 / 24.0;
  cp = cp * r2 - 0.5;
  const Vd c = 1.0 + r2 * cp;
  // quadrant: q = 0 (c, s), 1 (-s, c), 2 (-c, -s), 3 (s, -c)
  const Vi qi = (Vi)t - kRoundMagicBits;
  const Vi swap = -(qi & 1);  // all ones in odd quadrants
  const Vi cb = (Vi)c, sb = (Vi)s;
  Vi cos_bits = (sb & swap) | (cb & ~swap);
  Vi sin_bits = (cb & swap) | (sb & ~swap);
  cos_bits ^= ((qi + 1) & 2) << 62;
  sin_bits ^= (qi & 2) << 62;
  *c_out = (Vd)cos_bits;
  *s_out = (Vd)sin_bits;
}

// Sums one point's kinematics over the components, given the undecayed
// phasors Q = a e^{i psi} and the decays D = omega e^{-k d}.
struct Sums {
  Vd eta = splat(0), u = splat(0), w = splat(0), du = splat(0), dw = splat(0);
  AUVDIVE_KERNEL_INLINE void add(Vd qr, Vd qi, Vd d, Vd om) {
    const Vd c = d * qr, s = d * qi;
    eta += qr;
    u += c;
    w += s;
    dw += om * c;
    du += om * s;
  }
  AUVDIVE_KERNEL_INLINE PointKinematics result(double cos_heading, double sin_heading) const {
    PointKinematics k;
    k.eta = hsum(eta);
    const double uh = hsum(u), duh = -hsum(du);
    k.u = cos_heading * uh;
    k.w = hsum(w);
    k.du = cos_heading * duh;
    k.dw = hsum(dw);
    k.v = sin_heading * uh;
    k.dv = sin_heading * duh;
    return k;
  }
};

}  // namespace auvdive::ocean::kernels

#pragma GCC diagnostic pop

// Clones the hot loops for AVX-512 and AVX2 + FMA where GCC can dispatch
// at load time; elsewhere they build once for the default target.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__linux__)
#define AUVDIVE_OCEAN_CLONES \
  __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#else
#define AUVDIVE_OCEAN_CLONES
#endif
