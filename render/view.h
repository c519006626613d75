#pragma once
// Renders frames of a SceneModel with overlays from a FrameSnapshot, through MuJoCo's renderer into its offscreen
// buffer. Needs a current OpenGL context (OffscreenContext headless; the GUI's window otherwise): one render path
// for both.
#include <mujoco/mujoco.h>

#include <string>

#include "render/image.h"
#include "render/scene_model.h"
#include "render/snapshot.h"

namespace stride {

enum class CameraPreset { Top, Follow };
CameraPreset cameraFromString(const std::string& s);  ///< "top" | "follow"; throws std::invalid_argument

struct ViewOptions {
  CameraPreset camera = CameraPreset::Top;
  bool hud = true;           ///< text overlay (mjr_overlay)
  bool chart = false;        ///< tracking-error strip chart (mjr_figure)
  double follow_distance = 5.0;  ///< m
};

class FrameRenderer {
 public:
  FrameRenderer(SceneModel& model, int width, int height);
  ~FrameRenderer();
  FrameRenderer(const FrameRenderer&) = delete;
  FrameRenderer& operator=(const FrameRenderer&) = delete;

  /// Renders one frame into the offscreen buffer and reads it back.
  Image render(const FrameSnapshot& snapshot, const ViewOptions& options);
  /// Draws this robot model (Digit), posed by FrameSnapshot::robot_qpos, in place of the scene's robot marker.
  /// `robot` must outlive the renderer; its moving bodies' geoms are added to each frame (mjv_addGeoms).
  void setRobotModel(const mjModel* robot);
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  void setCamera(const FrameSnapshot& snap, const ViewOptions& options);
  void addOverlays(const FrameSnapshot& snap);
  SceneModel& model_;
  int width_, height_;
  mjvScene scn_;
  mjvCamera cam_;
  mjvOption opt_;
  mjrContext con_;
  const mjModel* robot_ = nullptr;
  mjData* robot_data_ = nullptr;  // the renderer's own copy, posed from the snapshot
};

}  // namespace stride
