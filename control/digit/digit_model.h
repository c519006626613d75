#pragma once
// The project's Digit model (assets/digit/digit.xml, described in assets/digit/README.md) loaded into MuJoCo:
// an owning wrapper around mjModel with its name index (digit_index.h) resolved once at load time.
#include <mujoco/mujoco.h>

#include <memory>
#include <string>

#include "control/digit/digit_index.h"

namespace stride::control {

struct MjModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct MjDataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using MjModelPtr = std::unique_ptr<mjModel, MjModelDeleter>;  ///< owns an mjModel
using MjDataPtr = std::unique_ptr<mjData, MjDataDeleter>;     ///< owns an mjData

/// A loaded Digit model: owns the mjModel (move-only) and its DigitIndex. An mjData made from it must not
/// outlive it.
class DigitModel {
 public:
  /// Takes ownership of `model` and resolves its index; throws InputError(source, ...) if a name is missing.
  DigitModel(MjModelPtr model, std::string source);

  const mjModel* model() const { return model_.get(); }
  /// Mutable access, e.g. to change mjModel::opt; do not change sizes or names (the index would go stale).
  mjModel* mutableModel() { return model_.get(); }
  const DigitIndex& index() const { return index_; }
  const std::string& source() const { return source_; }  ///< the file it was loaded from

  /// A fresh mjData at qpos0 (the model's reference configuration: torso at z = 1.01, all joints at 0).
  MjDataPtr makeData() const;
  /// A fresh mjData in the standing pose (setStandingPose at the origin, heading +x).
  MjDataPtr makeStandingData() const;

 private:
  MjModelPtr model_;
  std::string source_;
  DigitIndex index_;
};

/// Loads a Digit MJCF. Throws InputError(path, "", MuJoCo's error text) if MuJoCo cannot load it, and
/// InputError(path, "<kind> '<name>'", problem) if it lacks an element DigitIndex needs.
DigitModel loadDigitModel(const std::string& path);

/// The directory holding the project's assets: $STRIDE_ASSETS if set and non-empty, else the source tree's
/// assets/ folder compiled in as STRIDE_ASSETS_DIR.
std::string defaultAssetsDir();

/// defaultAssetsDir() + "/digit/digit.xml".
std::string defaultDigitModelPath();

}  // namespace stride::control
