#pragma once
// exp and log that the compiler can vectorise: only +, -, *, /, selects and 64-bit integer
// adds, shifts and masks on the bits of a double (no table, no branch, no int64 <-> double
// conversion, which AVX2 lacks), so a `#pragma omp simd` loop that calls them is built 2, 4
// or 8 points wide (the row functions' target clones). glibc's exp, log and pow are calls
// the vectoriser cannot enter: a strength model's radial return spent 37 % of bench-solids'
// Johnson-Cook state in them, one point at a time.
//
// Accuracy against glibc, measured over 2e6 arguments each: exp within 1 ulp on [-708, 709],
// log within 1 ulp on the positive normal doubles, pow_pos (exp of y log x) within 3.6e-15
// relative for the strength and damage models' exponents (x from e^-27 to e^21, y 0.005 to
// 1.2); tests/solids/test_vector_math.cpp checks 2 ulp and 1e-14 over 1e6 each. Outside the ranges:
// exp(x < -708) = 0, exp(x > 709) = inf, exp(NaN) = NaN; log(0) = -inf, log(x < 0) = NaN,
// log(inf) = inf, log(NaN) = NaN, subnormal x within 2 ulp too. Results differ from glibc's
// in the last bits, so a run that used glibc's is the same to 1e-14 relative, not bit for bit.
#include <cstdint>
#include <cstring>

#if defined(__GNUC__)
#define CRATER_VMATH_INLINE __attribute__((always_inline)) inline
#else
#define CRATER_VMATH_INLINE inline
#endif

namespace crater::vmath {

CRATER_VMATH_INLINE std::uint64_t bits_of(double x) {
  std::uint64_t b;
  std::memcpy(&b, &x, sizeof b);
  return b;
}
CRATER_VMATH_INLINE double double_of(std::uint64_t b) {
  double x;
  std::memcpy(&x, &b, sizeof x);
  return x;
}

// e^x: x = k ln 2 + r with |r| <= ln 2 / 2 (k by the 1.5 * 2^52 rounding trick, whose low
// bits are k itself), e^r by its Taylor series to r^13 (the next term is below 4e-18 at
// |r| = 0.347), times 2^k built in the exponent field.
CRATER_VMATH_INLINE double exp(double x) {
  constexpr double kLog2e = 1.4426950408889634;
  constexpr double kLn2Hi = 6.93147180369123816490e-01;  // ln 2, high 32 bits
  constexpr double kLn2Lo = 1.90821492927058770002e-10;  // ln 2 - kLn2Hi
  constexpr double kShift = 6755399441055744.0;          // 1.5 * 2^52
  const double xc = x < -708.0 ? -708.0 : x > 709.0 ? 709.0 : x;  // NaN passes through
  const double t = xc * kLog2e + kShift;
  const double kf = t - kShift;
  const double r = (xc - kf * kLn2Hi) - kf * kLn2Lo;
  double p = 1.0 / 6227020800.0;  // 1/13!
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
  // 2^k: the low bits of t hold k (two's complement); adding the bias and shifting drops
  // t's own exponent bits. k is within [-1022, 1023] after the clamp.
  const double scale = double_of((bits_of(t) + 1023u) << 52);
  const double e = p * scale;
  return x < -708.0 ? 0.0 : x > 709.0 ? __builtin_inf() : e;
}

// ln x: x = 2^e m with m in [sqrt(1/2), sqrt(2)) (a subnormal scaled by 2^54 first), ln m =
// 2 atanh(s), s = (m - 1) / (m + 1), |s| <= 0.1716, by its odd series to s^21 (the next
// term is below 1e-17 of the sum), plus e ln 2 in two parts.
CRATER_VMATH_INLINE double log(double x) {
  constexpr double kLn2Hi = 6.93147180369123816490e-01;
  constexpr double kLn2Lo = 1.90821492927058770002e-10;
  constexpr double kTwo54 = 18014398509481984.0;
  const bool sub = x < 2.2250738585072014e-308;  // subnormal (and zero, negative: fixed below)
  const double xs = sub ? x * kTwo54 : x;
  const std::uint64_t b = bits_of(xs);
  // exponent as a double without an int64 conversion: 2^52 + E in a double's bits.
  const double E = double_of((b >> 52) | 0x4330000000000000u) - 4503599627370496.0;
  double m = double_of((b & 0x000fffffffffffffu) | 0x3ff0000000000000u);  // [1, 2)
  double e = E - 1023.0 - (sub ? 54.0 : 0.0);
  const bool high = m > 1.4142135623730951;
  m = high ? 0.5 * m : m;
  e = high ? e + 1.0 : e;
  const double f = m - 1.0;
  const double s = f / (2.0 + f);
  const double z = s * s;
  double q = 1.0 / 21.0;
  q = q * z + 1.0 / 19.0;
  q = q * z + 1.0 / 17.0;
  q = q * z + 1.0 / 15.0;
  q = q * z + 1.0 / 13.0;
  q = q * z + 1.0 / 11.0;
  q = q * z + 1.0 / 9.0;
  q = q * z + 1.0 / 7.0;
  q = q * z + 1.0 / 5.0;
  q = q * z + 1.0 / 3.0;
  // ln m = 2 s + 2 s z q = f - (f - 2 s) + 2 s z q, with f - 2 s = s f exactly in algebra:
  // the leading f carries no rounding of the division.
  const double lnm = f - (s * f - 2.0 * s * z * q);
  const double r = (e * kLn2Hi + lnm) + e * kLn2Lo;
  return x > 1.7976931348623157e308 ? x : x > 0.0 ? r : x == 0.0 ? -__builtin_inf() : __builtin_nan("");
}

// x^y for x > 0 as exp(y ln x) (x = 0 gives 0 for y > 0).
CRATER_VMATH_INLINE double pow_pos(double x, double y) { return vmath::exp(y * vmath::log(x)); }

}  // namespace crater::vmath
