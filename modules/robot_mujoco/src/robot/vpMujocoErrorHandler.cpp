// SPDX-License-Identifier: GPL-3.0-or-later
#include "vpMujocoErrorHandler.h"

#include <mutex>

#include <mujoco/mujoco.h>

#include <visp3/core/vpException.h>

namespace sovs_mujoco
{
namespace
{
void (*previous_warning)(const char *) = nullptr;
thread_local std::string last_warning;

[[noreturn]] void onError(const char *msg)
{
  throw vpException(vpException::fatalError, "MuJoCo engine error: %s", msg ? msg : "(no message)");
}

void onWarning(const char *msg)
{
  last_warning = msg ? msg : "";
  if (previous_warning)
    previous_warning(msg);
}
} // namespace

void installHandlers()
{
  static std::once_flag once;
  std::call_once(once, []() {
    if (mju_user_error == nullptr)
      mju_user_error = onError;
    previous_warning = mju_user_warning;
    mju_user_warning = onWarning;
  });
}

mjModel *loadXML(const std::string &file, char *error, int error_size)
{
  static std::mutex loading;
  std::lock_guard<std::mutex> guard(loading);
  return mj_loadXML(file.c_str(), nullptr, error, error_size);
}

vpMujocoModelPtr loadModel(const char *who, const std::string &file)
{
  char error[1024] = "";
  vpMujocoModelPtr m(loadXML(file, error, sizeof(error)));
  if (!m) {
    throw vpException(vpException::ioError, "%s: cannot load MJCF file \"%s\": %s", who, file.c_str(), error);
  }
  return m;
}

vpMujocoDataPtr makeData(const char *who, const mjModel *m)
{
  vpMujocoDataPtr d(mj_makeData(m));
  if (!d) {
    throw vpException(vpException::fatalError, "%s: MuJoCo could not allocate the simulation data", who);
  }
  return d;
}

std::string takeLastWarning()
{
  std::string w;
  w.swap(last_warning);
  return w;
}
} // namespace sovs_mujoco

void vpMujocoModelDeleter::operator()(mjModel *m) const
{
  mj_deleteModel(m);
}

void vpMujocoDataDeleter::operator()(mjData *d) const
{
  mj_deleteData(d);
}
