#include "control/digit/digit_model.h"

#include <cctype>
#include <cstdlib>
#include <new>
#include <utility>

#include "control/digit/mujoco_xml.h"
#include "planner/core/input_error.h"

#ifndef STRIDE_ASSETS_DIR
#error "STRIDE_ASSETS_DIR must be defined (control/digit/CMakeLists.txt)"
#endif

namespace stride::control {

DigitModel::DigitModel(MjModelPtr model, std::string source)
    : model_(std::move(model)), source_(std::move(source)) {
  if (!model_) throw InputError(source_, "", "no model");
  index_ = resolveDigitIndex(*model_, source_);
}

MjDataPtr DigitModel::makeData() const {
  MjDataPtr d(mj_makeData(model_.get()));
  if (!d) throw std::bad_alloc();
  mj_forward(model_.get(), d.get());
  return d;
}

MjDataPtr DigitModel::makeStandingData() const {
  MjDataPtr d = makeData();
  setStandingPose(*model_, index_, d.get());
  return d;
}

DigitModel loadDigitModel(const std::string& path) {
  char error[1024] = "";
  MjModelPtr m(loadMujocoXml(path.c_str(), nullptr, error, sizeof error));
  if (!m) {
    std::string text = error;
    while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back()))) text.pop_back();
    throw InputError(path, "", "MuJoCo could not load the model: " + text);
  }
  return DigitModel(std::move(m), path);
}

std::string defaultAssetsDir() {
  const char* env = std::getenv("STRIDE_ASSETS");
  if (env && *env) return env;
  return STRIDE_ASSETS_DIR;
}

std::string defaultDigitModelPath() { return defaultAssetsDir() + "/digit/digit.xml"; }

}  // namespace stride::control
