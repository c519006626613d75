#pragma once
// The MuJoCo model of a scene, for pictures: ground, the static obstacles as prisms of their true polygons, the
// moving obstacles as mocap bodies of their elliptic shape, the robot marker (a mocap body), and, when a corridor
// is given, its polytopes as thin translucent prisms (each at its own height, so overlaps never z-fight), its
// waypoints and the seed path.
#include <mujoco/mujoco.h>

#include <string>
#include <vector>

#include "planner/corridor/corridor.h"
#include "planner/scene/scene.h"

namespace stride::render {

/// Geom group of the robot marker (the LIP's sphere and disc): hidden when a robot model is drawn instead.
inline constexpr int kRobotMarkerGroup = 3;

/// The colour (rgb in 0..1) of corridor polytope H_index, as the model draws it (overlays use the same hues).
void polytopeColor(int index, double& r, double& g, double& b);

struct SceneModelOptions {
  double obstacle_height = 0.8;   ///< m, height of the static obstacle prisms
  double moving_height = 1.2;     ///< m, height of the moving obstacle cylinders
  double com_height = 0.95;       ///< m, the LIP's COM height H (Digit's standing COM, reference/digit README)
  int offscreen_width = 1920;     ///< MuJoCo offscreen buffer size (the largest frame rendered)
  int offscreen_height = 1080;
  /// Multisample anti-aliasing of the offscreen buffer (MuJoCo's default is 4; software rendering pays per sample).
  int offscreen_samples = 0;
  /// Shadow map size; 0 disables shadows (they cost most of a software-rendered frame).
  int shadow_size = 0;
};

class SceneModel {
 public:
  SceneModel(const Scene& scene, const Corridor* corridor, const SceneModelOptions& options = {});
  ~SceneModel();
  SceneModel(const SceneModel&) = delete;
  SceneModel& operator=(const SceneModel&) = delete;

  /// Moves the moving obstacles to their poses at time t and the robot marker to `com`; updates kinematics.
  void update(double t, const Vec2& com);

  mjModel* model() const { return model_; }
  mjData* data() const { return data_; }
  const Scene& scene() const { return scene_; }
  /// Highlights polytope `index` (-1: none).
  void highlightPolytope(int index);
  const std::string& xml() const { return xml_; }

 private:
  Scene scene_;
  SceneModelOptions options_;
  std::string xml_;
  mjModel* model_ = nullptr;
  mjData* data_ = nullptr;
  int robot_mocap_ = -1;
  std::vector<int> moving_mocap_;
  std::vector<int> polytope_geoms_;
};

}  // namespace stride::render
