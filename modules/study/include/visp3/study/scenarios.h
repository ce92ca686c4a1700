// SPDX-License-Identifier: GPL-3.0-or-later
// The scenario registry: the scene of each scenario name of the study, built from the paper's (vpPaperScene).
#ifndef sovs_scenarios_h
#define sovs_scenarios_h

#include <string>
#include <vector>

#include <visp3/core/vpHomogeneousMatrix.h>
#include <visp3/robot_mujoco/vpArmDescription.h>
#include <visp3/sovs/vpPaperScene.h>
#include <visp3/study/study.h>

namespace sovs::study
{
//! A scene of the study: vpPaperScene, named after its scenario by makeScene().
typedef vpPaperScene Scene;

//! The site of the arm model where the study's camera is (the Gen3's colour camera, vpArmDescription).
const char *const camera_site = vpArmDescription::gen3CameraSite();

//! The scenarios of the rotation feature study are named large-rotation-A, A the initial rotation in degrees.
const char *const large_rotation_prefix = "large-rotation-";

/*!
  The start of large-rotation-A: Table I's start position with the desired orientation turned by \e angle_deg about
  the desired camera's optical axis, \f${^{c^*}}{\bf R}_c = {\bf R}_z(A)\f$. The rotation error is then exactly A,
  about an axis that the camera keeps pointing along, so that it faces the marker at every angle; the translation
  error is Table I's (c* t_c of Table I's start).
*/
vpHomogeneousMatrix largeRotationStart(double angle_deg);

//! The scene of a scenario name (fixed-L1, fixed-L2, fixed-ibvs, tracking-L2, tracking-L1, real-L1, real-L2,
//! large-rotation-A with A in (0, 180) deg).
Scene makeScene(const std::string &scenario);

/*!
  The rigid transform of a scene placement (Options::scene_placement): x y z in [m], a translation, or x y z in [m]
  and rx ry rz in [deg], the translation after the rotation R = Rz(rz) Ry(ry) Rx(rx) (the paper's convention,
  vpPaperScene::pose()).
  \exception vpException::dimensionError : neither 3 nor 6 values.
  \exception vpException::badValue : a value not finite.
*/
vpHomogeneousMatrix scenePlacement(const std::vector<double> &placement);

/*!
  The scene of a scenario placed in the arm's workspace: makeScene() moved by scenePlacement() of
  Options::scene_placement (the arm description's \c sovs_scene_placement), or for a scene of Table I (every scenario
  but real-L1 and real-L2) of Options::scene_placement_section_iii when it is not empty (the description's
  \c sovs_scene_placement_section_iii), with vpPaperScene::placed(). The object, the start, the desired pose and the
  tracking circle (30)-(31) move as one rigid body, so the relative motions of Tables I and II and of the circle are
  kept; with no placement (all values 0) the scene is makeScene()'s, unchanged.
  \exception vpException::dimensionError, vpException::badValue : as scenePlacement().
*/
Scene placedScene(const std::string &scenario, const Options &options);

const unsigned int image_width = vpPaperScene::image_width, image_height = vpPaperScene::image_height;
//! in [m]: side of the black square of the tag36h11 marker of section IV. The paper does not give its size; at the
//! Table II start the marker centre projects 63 px above the bottom edge of the 1280x720 image (cy = 238 px), so a
//! tag wider than 0.028 m starts partly out of view. 0.025 m keeps about 11 px of margin there.
const double real_tag_size = 0.025;

//! oMtag: the frame of vpSimulatedTagCamera's tag in the paper's marker frame. The paper's marker frame has z out of
//! the marker face, towards the viewer (OpenCV's ArUco convention); the rendered tag's frame has z into the face
//! (ViSP's with setZAlignedWithCameraAxis(true)): a half turn about x.
vpHomogeneousMatrix renderedTagInMarker();
} // namespace sovs::study

#endif
