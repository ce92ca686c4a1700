// SPDX-License-Identifier: GPL-3.0-or-later
// The scenes of the paper's sections III and IV: where the object is, where the camera starts, where it must go.
#ifndef sovs_scenarios_h
#define sovs_scenarios_h

#include <array>
#include <string>

#include <visp3/core/vpCameraParameters.h>
#include <visp3/core/vpColVector.h>
#include <visp3/core/vpHomogeneousMatrix.h>
#include <visp3/sovs/vpPaperScene.h>

namespace sovs::study
{
struct Scene {
  std::string name;
  vpHomogeneousMatrix bMo;   //!< object (marker) frame in the base frame
  vpHomogeneousMatrix bMc0;  //!< initial camera pose
  vpHomogeneousMatrix bMcd0; //!< desired camera pose at t = 0
  double marker_side = 0.2;  //!< in [m]: side of the square whose corners are the four points
  vpCameraParameters cam;    //!< intrinsics of the camera that sees the marker (1280 x 720)
  bool tracking = false;     //!< the desired pose follows the circle (30)-(31)
  double tf = 5.;            //!< in [s]: duration of the circle
  double lambda = 0.1;       //!< in [m]: radius of the circle
  double alpha_deg = 5., beta_deg = 20.;

  //! Desired camera pose at time t.
  vpHomogeneousMatrix bMcd(double t) const;
  //! The twist of c* in c* at time t and its classical acceleration (vpPaperScene::trackingMotion(); zero for a fixed
  //! scene), for vpServoSecondOrder::setDesiredCameraMotion().
  void desiredCameraMotion(double t, vpColVector &v_star, vpColVector &a_star) const;
  //! Desired c* t_o at time t, with its first and second time derivatives.
  void desiredObjectTranslation(double t, vpColVector &s, vpColVector &s_dot, vpColVector &s_ddot) const;
  //! The four marker corners in the object frame.
  std::array<vpColVector, 4> corners() const;
};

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
