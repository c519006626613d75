#pragma once
// Renders frames of a SceneModel with overlays from a FrameSnapshot, through MuJoCo's renderer: into its offscreen
// buffer with read-back (headless, `render`), or into the current window's framebuffer (the GUI,
// `renderToWindow`). Needs a current OpenGL context (OffscreenContext headless; the GUI's GLFW window otherwise): one
// render path for both.
#include <mujoco/mujoco.h>

#include <optional>
#include <string>

#include "render/image.h"
#include "render/scene_model.h"
#include "render/snapshot.h"

namespace stride::render {

/// Top: the whole workspace from above. Follow: behind the robot, looking towards the goal. Track: from above,
/// centred on the robot, ViewOptions::track_window m high (for maps too big for one frame).
enum class CameraPreset { Top, Follow, Track };
CameraPreset cameraFromString(const std::string& s);  ///< "top" | "follow" | "track"; throws std::invalid_argument

/// MuJoCo's free camera: it looks at `lookat` from `distance` m, along the horizontal direction `azimuth` (deg,
/// from +x) tilted by `elevation` (deg, negative looks down). The GUI's mouse orbit/pan/zoom moves it.
struct OrbitCamera {
  double lookat[3] = {0, 0, 0};
  double distance = 10;
  double azimuth = 90;
  double elevation = -90;
};

struct ViewOptions {
  CameraPreset camera = CameraPreset::Top;
  std::optional<OrbitCamera> orbit;  ///< when set, replaces the `camera` preset (none by default)
  bool hud = true;           ///< text overlay (mjr_overlay)
  bool chart = false;        ///< tracking-error strip chart (mjr_figure)
  double follow_distance = 5.0;  ///< m
  double track_window = 20.0;    ///< m of ground the Track camera shows from the frame's bottom to its top
};

class FrameRenderer {
 public:
  FrameRenderer(SceneModel& model, int width, int height);
  ~FrameRenderer();
  FrameRenderer(const FrameRenderer&) = delete;
  FrameRenderer& operator=(const FrameRenderer&) = delete;

  /// Renders one frame into the offscreen buffer and reads it back.
  Image render(const FrameSnapshot& snapshot, const ViewOptions& options);
  /// Renders one frame into the current window's framebuffer (mjFB_WINDOW) inside `viewport` (pixels, origin at
  /// the bottom left), without read-back: the GUI's view. The viewport may be larger than the offscreen buffer.
  void renderToWindow(const FrameSnapshot& snapshot, const ViewOptions& options, const mjrRect& viewport);
  /// Reads `rect` of the window's framebuffer back (top row first), e.g. for a screenshot of the whole GUI.
  Image readWindow(const mjrRect& rect);
  /// The camera of the last frame rendered (the start of a mouse orbit, and for turning pixels into ground points).
  OrbitCamera lastCamera() const;
  /// Draws this robot model (Digit), posed by FrameSnapshot::robot_qpos, in place of the scene's robot marker.
  /// `robot` must outlive the renderer; its moving bodies' geoms are added to each frame (mjv_addGeoms).
  void setRobotModel(const mjModel* robot);
  int width() const { return width_; }
  int height() const { return height_; }
  /// Geoms a frame may add beyond the model's own (obstacles, polytopes, moving obstacles) and the robot's, which
  /// always fit: paths, footsteps, predictions, discs. 4000, the renderer's whole budget when the model's geoms
  /// counted in it too (a map of more than 4000 obstacles then lost every overlay); overlays beyond it are counted
  /// in droppedGeoms() and reported once on stderr, not dropped silently.
  static constexpr int kOverlayGeoms = 4000;
  /// Overlay geoms of the last frame that did not fit (0: all drawn).
  int droppedGeoms() const { return dropped_; }

 private:
  void setCamera(const FrameSnapshot& snap, const ViewOptions& options, double aspect);
  void draw(const FrameSnapshot& snap, const ViewOptions& options, const mjrRect& viewport, int buffer);
  void addOverlays(const FrameSnapshot& snap);
  SceneModel& model_;
  int width_, height_;
  mjvScene scn_;
  int dropped_ = 0;
  bool warned_ = false;
  mjvCamera cam_;
  mjvOption opt_;
  mjrContext con_;
  const mjModel* robot_ = nullptr;
  mjData* robot_data_ = nullptr;  // the renderer's own copy, posed from the snapshot
};

}  // namespace stride::render
