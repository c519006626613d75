#pragma once
// Parameters of the 3-D linear inverted pendulum (paper Sec. II), chosen to match Digit.
namespace stride {

struct LipParams {
  /// m, constant COM height. Digit's whole-robot COM stands at 0.955 m in the reference model
  /// (assets/digit/README.md, "standing COM"); walking is slightly crouched.
  double H = 0.95;
  /// s, step duration. Public Digit LIP/ALIP controllers use T = 0.3-0.4 s; we take the middle.
  double T = 0.35;
  /// m/s^2, the gravity of the Digit MuJoCo reference model (README: "gravity 9.80665").
  double g = 9.80665;

  double omega() const;  ///< sqrt(g / H), rad/s
};

/// The stance (or placed) foot of a step.
enum class Foot { Left, Right };
inline Foot other(Foot f) { return f == Foot::Left ? Foot::Right : Foot::Left; }
inline const char* toString(Foot f) { return f == Foot::Left ? "left" : "right"; }

/// Throws std::invalid_argument naming the field unless H, T, g are finite and positive.
void validate(const LipParams& p);

}  // namespace stride
