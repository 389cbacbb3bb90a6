// The state conventions every part of the controller shares (thesis §2.1): the state of an
// n-joint Furuta pendulum is x = [θ1, θ̇1, θ2, θ̇2, …, θn, θ̇n] (nx = 2 n), joint 0 the
// actuated arm, joint 1 the first pendulum link (θ2 = 0 upright, θ2 = π hanging), further
// links measured relative to the one before. Dependency-free C++17.
#ifndef FURUTA_FIRMWARE_CONVENTIONS_HPP_
#define FURUTA_FIRMWARE_CONVENTIONS_HPP_

namespace furuta {
namespace firmware {

/// Index of joint k's angle and rate in the state vector.
constexpr int angle_index(int joint) { return 2 * joint; }
constexpr int rate_index(int joint) { return 2 * joint + 1; }

inline constexpr int kArmJoint = 0;   ///< the actuated arm
inline constexpr int kLinkJoint = 1;  ///< the first pendulum link
inline constexpr int kArmAngle = angle_index(kArmJoint);    ///< θ1
inline constexpr int kArmRate = rate_index(kArmJoint);      ///< θ̇1
inline constexpr int kLinkAngle = angle_index(kLinkJoint);  ///< θ2
inline constexpr int kLinkRate = rate_index(kLinkJoint);    ///< θ̇2

/// π in the scalar type (the double nearest π, then rounded to S).
template <class S>
inline constexpr S kPi = static_cast<S>(3.14159265358979323846);

}  // namespace firmware
}  // namespace furuta

#endif  // FURUTA_FIRMWARE_CONVENTIONS_HPP_
