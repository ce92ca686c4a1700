// SPDX-License-Identifier: GPL-3.0-or-later
// MuJoCo's error and warning callbacks, turned into ViSP exceptions (internal header of robot_mujoco).
#ifndef vpMujocoErrorHandler_h
#define vpMujocoErrorHandler_h

#include <string>

#include <mujoco/mujoco.h>

#include <visp3/robot_mujoco/vpMujocoPtr.h>

namespace sovs_mujoco
{
/*
  Installs, once per process, handlers for MuJoCo's global mju_user_error and mju_user_warning callbacks:
  - an engine error (mju_error) throws vpException::fatalError with MuJoCo's message, instead of MuJoCo's default,
    which prints "Press Enter to exit", waits on standard input and calls exit(1). MuJoCo is C code built with unwind
    tables, so the exception crosses its frames; the mjData it was working on is in an unspecified state afterwards;
  - a warning (mju_warning) is recorded for the calling thread (see lastWarning()) and passed on.
  A handler the application installed before the first sovs object keeps its place: sovs chains to a previous
  warning handler and leaves a previous error handler alone.
*/
void installHandlers();

//! mj_loadXML(), one call at a time in the process: MuJoCo's documentation does not make its parser and compiler
//! thread-safe (MuJoCo 2.x keeps the last loaded XML in a global), and sovs-experiments --jobs loads models from
//! several threads.
mjModel *loadXML(const std::string &file, char *error, int error_size);

//! loadXML() into an owning pointer, or vpException::ioError "<who>: cannot load MJCF file "<file>": <MuJoCo's
//! message>".
vpMujocoModelPtr loadModel(const char *who, const std::string &file);

//! mj_makeData(), owned; vpException::fatalError naming \e who when MuJoCo cannot allocate it.
vpMujocoDataPtr makeData(const char *who, const mjModel *m);

//! The text of the last MuJoCo warning issued on this thread ("" if none), and forgets it.
std::string takeLastWarning();
} // namespace sovs_mujoco

#endif
