#include "control/digit/mujoco_xml.h"

#include <mutex>

namespace stride::control {

mjModel* loadMujocoXml(const char* file, const mjVFS* vfs, char* error, int error_size) {
  static std::mutex loader;
  std::lock_guard<std::mutex> lock(loader);
  return mj_loadXML(file, vfs, error, error_size);
}

}  // namespace stride::control
