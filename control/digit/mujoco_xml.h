#pragma once
// MuJoCo 2.2's XML loader keeps the last model it parsed in a process global (for mj_saveLastXML), so two loads at
// once race. Every MuJoCo model of the process (Digit's, the render scene models) is loaded through here, one at a
// time; everything else (simulations, render contexts) runs in parallel.
#include <mujoco/mujoco.h>

namespace stride::control {

/// mj_loadXML(file, vfs, error, error_size), holding the process's loader lock.
mjModel* loadMujocoXml(const char* file, const mjVFS* vfs, char* error, int error_size);

}  // namespace stride::control
