// SPDX-License-Identifier: GPL-3.0-or-later
/*!
  \file vpMujocoPtr.h
  \brief Owning pointers to MuJoCo's model and data, with MuJoCo's deleters, without MuJoCo's headers.
*/
#ifndef vpMujocoPtr_h
#define vpMujocoPtr_h

#include <memory>

#include <visp3/core/vpConfig.h>

// MuJoCo's own declarations (mujoco/mjmodel.h, mujoco/mjdata.h), repeated so that a header can name the types
// without including MuJoCo.
struct mjModel_;
struct mjData_;
//! MuJoCo's compiled model (mujoco/mjmodel.h).
typedef struct mjModel_ mjModel;
//! MuJoCo's simulation state (mujoco/mjdata.h).
typedef struct mjData_ mjData;

//! Frees an mjModel with mj_deleteModel().
struct VISP_EXPORT vpMujocoModelDeleter {
  //! Calls mj_deleteModel(\e m).
  void operator()(mjModel *m) const;
};
//! Frees an mjData with mj_deleteData().
struct VISP_EXPORT vpMujocoDataDeleter {
  //! Calls mj_deleteData(\e d).
  void operator()(mjData *d) const;
};
//! An mjModel owned alone, freed by mj_deleteModel().
typedef std::unique_ptr<mjModel, vpMujocoModelDeleter> vpMujocoModelPtr;
//! An mjData owned alone, freed by mj_deleteData().
typedef std::unique_ptr<mjData, vpMujocoDataDeleter> vpMujocoDataPtr;

#endif
