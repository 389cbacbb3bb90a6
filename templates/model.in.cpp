{{BANNER}}

#include "{{HEADER}}"

#include <cmath>

namespace {{NAMESPACE}} {
{{#FUSED_TRIG}}
namespace {

// sin x and cos x together. x = k·π/2 + r with |r| ≤ π/4: k rounded by adding and
// subtracting 1.5·2^p (round to nearest), r by Cody–Waite reduction with π/2 split in
// three parts (k·P1 and k·P2 exact for |x| ≤ the range below); sin r and cos r by their
// Taylor series to below half an ulp; the quadrant k mod 4 picks signs and order. Outside
// the range, or under -ffast-math (which may fold the rounding step away), std::sin and
// std::cos.
inline void sin_cos(Scalar x, Scalar& s, Scalar& c) noexcept {
#ifndef __FAST_MATH__
{{#FLOAT}}
  if (std::fabs(x) <= 8000.0f) {
    const Scalar k = (x * 0x1.45f306p-1f + 0x1.8p23f) - 0x1.8p23f;
    const Scalar r = ((x - k * 0x1.92p+0f) - k * 0x1.fb4p-12f) - k * 0x1.4442d2p-24f;
    const Scalar r2 = r * r;
    const Scalar z = r2, z2 = z * z;
    const Scalar sp = (-1.0f / 6 + z * (1.0f / 120)) + z2 * (-1.0f / 5040 +
                      z * (1.0f / 362880 + z * (-1.0f / 39916800)));
    const Scalar cp = (1.0f / 24 + z * (-1.0f / 720)) + z2 * ((1.0f / 40320 + z * (-1.0f / 3628800)) +
                      z2 * (1.0f / 479001600));
    const Scalar sr = r + (r * z) * sp;
    const Scalar cr = (1.0f - 0.5f * z) + z2 * cp;
{{/FLOAT}}
{{^FLOAT}}
  if (std::fabs(x) <= 1.0e5) {
    const Scalar k = (x * 0x1.45f306dc9c883p-1 + 0x1.8p52) - 0x1.8p52;
    const Scalar r = ((x - k * 0x1.921fb54p+0) - k * 0x1.10b46118p-30) - k * 0x1.313198a2e0370p-61;
    const Scalar r2 = r * r;
    // Estrin's scheme in z = r², z², z⁴: short dependency chains.
    const Scalar z = r2, z2 = z * z, z4 = z2 * z2;
    const Scalar sp = ((-1.0 / 6 + z * (1.0 / 120)) + z2 * (-1.0 / 5040 + z * (1.0 / 362880))) +
                      z4 * ((-1.0 / 39916800 + z * (1.0 / 6227020800)) +
                            z2 * (-1.0 / 1307674368000 + z * (1.0 / 355687428096000)));
    const Scalar cp = ((1.0 / 24 + z * (-1.0 / 720)) + z2 * (1.0 / 40320 + z * (-1.0 / 3628800))) +
                      z4 * ((1.0 / 479001600 + z * (-1.0 / 87178291200)) +
                            z2 * (1.0 / 20922789888000 + z * (-1.0 / 6402373705728000)));
    const Scalar sr = r + (r * z) * sp;
    const Scalar cr = (1.0 - 0.5 * z) + z2 * cp;
{{/FLOAT}}
    const int q = static_cast<int>(k) & 3;
    const Scalar ss = (q & 1) ? cr : sr, cc = (q & 1) ? sr : cr;
    s = (q & 2) ? -ss : ss;
    c = ((q + 1) & 2) ? -cc : cc;
    return;
  }
#endif
  s = std::sin(x);
  c = std::cos(x);
}

}  // namespace
{{/FUSED_TRIG}}

const char* const kModelName = "{{NAME}}";
const char* const kJointNames[kNumJoints] = { {{JOINT_NAMES}} };
const char* const kStateNames[kNumStates] = { {{STATE_NAMES}} };
{{#HAS_PARAMETERS}}
const char* const kParameterNames[kNumParameters] = { {{PARAMETER_NAMES}} };
{{/HAS_PARAMETERS}}

{{KERNEL_DEFINITIONS}}

}  // namespace {{NAMESPACE}}
