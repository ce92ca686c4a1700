// SPDX-License-Identifier: GPL-3.0-or-later
/*!
  \file vpPaperScene.h
  \brief A scene of Ribeiro et al.'s study, and the poses of Tables I and II, the cameras and the tracking circle.
*/
#ifndef vpPaperScene_h
#define vpPaperScene_h

#include <array>
#include <random>
#include <string>

#include <visp3/core/vpCameraParameters.h>
#include <visp3/core/vpColVector.h>
#include <visp3/core/vpConfig.h>
#include <visp3/core/vpHomogeneousMatrix.h>

/*!
  \class vpPaperScene
  \ingroup group_sovs_scene

  \brief The one place where the scenes of the paper live, as the paper prints them, so that the study, the tests,
  the benchmarks and the tutorials all start from the same figures.

  An object of the class is one scene: where the marker is, where the camera starts and where it must go, the camera
  that sees the marker and, for a tracking scene, the circle (30)-(31) that the desired pose follows. tableI() and
  tableII() make the scenes of the paper's sections III and IV; the study's registry (sovs::study::makeScene())
  names them and derives its other scenarios from them. The static members give the printed poses, the camera, the
  circle and the pose noise on their own.

  \b Pose \b convention. The paper gives poses as \f$(x, y, z, \theta_x, \theta_y, \theta_z)\f$ in the robot base
  frame, metres and degrees, with \f${\bf R} = {\bf R}_z(\theta_z){\bf R}_y(\theta_y){\bf R}_x(\theta_x)\f$ (ViSP's
  vpRzyxVector). With this convention the feature values of Tables I and II follow from the printed poses to the
  printed digits (the tables truncate to three decimals).

  \b Section \b III (Table I). The object is four coplanar points (a marker) whose frame is 2.5 m above the base,
  turned by 180 degrees about x; the camera starts at tableI_bMc0() and must reach tableI_bMcd(). The simulated camera
  is the Gen3's OV5640 at 1280 x 720 (simulationCamera()).

  \b Section \b IV (Table II). The ArUco marker of the real experiment lies at (0.39, 0.10, -0.01) m,
  (0, 0, 180) degrees; its frame has z out of the marker face (OpenCV's convention). The camera starts at
  tableII_bMc0() and must reach tableII_bMcd().

  \b Tracking, (30)-(31). The desired camera pose moves on a circle of radius \f$\lambda\f$ = 0.1 m in the base frame
  while its angles swing, with a quintic phase \f$p(t)\f$ from 0 to \f$2\pi\f$ over \f$t_f\f$ = 5 s (zero rate and
  acceleration at both ends):
  \f[ {^b}{\bf t}_{c^*}(t) = {^b}{\bf t}_{c^*}(0) + \lambda [\sin p,\ \cos p - 1,\ \sin p]^\top, \qquad
      {^b}\theta_{c^*}(t) = {^b}\theta_{c^*}(0) + \sin p\, [\alpha,\ \alpha,\ \beta]^\top \f]
  with \f$\alpha\f$ = 5 deg, \f$\beta\f$ = 20 deg.

  \code
#include <visp3/sovs/vpPaperScene.h>

int main()
{
  const vpHomogeneousMatrix cdMc = vpPaperScene::tableI_bMcd().inverse() * vpPaperScene::tableI_bMc0();
  std::cout << "Table I, c*t_c = " << cdMc.getTranslationVector().t() << std::endl; // -0.321 0.363 -0.396
}
  \endcode
*/
class VISP_EXPORT vpPaperScene
{
public:
  std::string name;          //!< Name of the scene (the study's scenario, e.g. "fixed-L1"); empty unless set.
  vpHomogeneousMatrix bMo;   //!< Object (marker) frame in the base frame.
  vpHomogeneousMatrix bMc0;  //!< Initial camera pose in the base frame.
  vpHomogeneousMatrix bMcd0; //!< Desired camera pose in the base frame at \f$t = 0\f$.
  double marker_side = 0.2;  //!< Side in [m] of the square whose corners are the four points of the marker.
  vpCameraParameters cam;    //!< Intrinsics of the camera that sees the marker (image_width x image_height).
  bool tracking = false;     //!< When true, the desired pose follows the circle (30)-(31) of trackingPose().
  double tf = 5.;            //!< Duration in [s] of the circle.
  double lambda = 0.1;       //!< Radius in [m] of the circle.
  double alpha_deg = 5.;     //!< Swing in [deg] of the first two angles on the circle.
  double beta_deg = 20.;     //!< Swing in [deg] of the third angle on the circle.
  /*!
    The placement of the scene: the frame in which the paper gives its poses (the paper's base frame \f$p\f$) in the
    base frame, \f${^b}{\bf M}_p\f$; the identity unless placed() moved the scene. The circle (30)-(31) is the
    paper's in \f$p\f$.
  */
  vpHomogeneousMatrix bMp;

  /*!
    The scene of section III: the marker of side 0.2 m at tableI_bMo(), the camera from tableI_bMc0() to
    tableI_bMcd(), simulationCamera(); fixed, or when \e tracking_scene the circle (30)-(31) from tableI_bMcd() with
    the camera starting on it, at rest, so that the error measures tracking alone.
  */
  static vpPaperScene tableI(bool tracking_scene = false);
  /*!
    The scene of section IV: the marker at tableII_bMo(), the camera from tableII_bMc0() to tableII_bMcd().
    \param camera [in] : The camera that sees the marker.
    \param side [in] : Side of the marker in [m] (the paper does not give it).
    \exception vpException::badValue : \e side not finite and positive.
  */
  static vpPaperScene tableII(const vpCameraParameters &camera, double side);

  /*!
    The scene moved rigidly by \e M: the object, the start and the desired pose premultiplied by \e M, and
    \f${^b}{\bf M}_p\f$ = \e M bMp, so that the circle (30)-(31) turns and moves with the rest. Every relative pose
    (\f${^c}{\bf M}_o\f$ at the start and at every desired pose, \f${^{c^*}}{\bf M}_c\f$ at the start, the twist
    and acceleration of desiredCameraMotion(), desiredObjectTranslation()) is the unmoved scene's: they are products
    in which \e M and its inverse meet.
    \exception vpException::badValue : \e M not a rigid transform (a non-finite entry, a rotation part more than
    1e-9 from orthonormal with determinant 1, or a last row other than 0 0 0 1).
  */
  vpPaperScene placed(const vpHomogeneousMatrix &M) const;

  //! Desired camera pose in the base frame at time \e t ([s]): bMcd0, or trackingPose() for a tracking scene, in the
  //! frame \f$p\f$ of bMp.
  vpHomogeneousMatrix bMcd(double t) const;
  /*!
    The twist \e v_star of \f$c^*\f$ in \f$c^*\f$ at time \e t ([s]) and its classical acceleration \e a_star, for
    vpServoSecondOrder::setDesiredCameraMotion(): trackingMotion() for a tracking scene, zero for a fixed one.
  */
  void desiredCameraMotion(double t, vpColVector &v_star, vpColVector &a_star) const;
  /*!
    The desired \f${^{c^*}}{\bf t}_o\f$ at time \e t ([s]) in \e s, with its first and second time derivatives in
    \e s_dot and \e s_ddot: zero for a fixed scene, five-point central differences of the analytic trajectory
    (truncation \f$O(h^4)\f$ with \f$h\f$ = 1 ms) for a tracking one.
  */
  void desiredObjectTranslation(double t, vpColVector &s, vpColVector &s_dot, vpColVector &s_ddot) const;
  //! The four marker corners in the object frame, homogeneous (x, y, 0, 1), counter-clockwise from (-side/2, -side/2).
  std::array<vpColVector, 4> corners() const;

  //! Pose from the paper's convention: (x, y, z) in [m], angles in [deg], R = Rz(tz) Ry(ty) Rx(tx).
  static vpHomogeneousMatrix pose(double x, double y, double z, double tx_deg, double ty_deg, double tz_deg);
  //! The inverse of pose(): \e p = (x, y, z) in [m] and (tx, ty, tz) in [deg].
  static void toPose(const vpHomogeneousMatrix &M, double p[6]);

  //! Section III: the object frame in the base frame, 2.5 m above it, turned 180 deg about x.
  static vpHomogeneousMatrix tableI_bMo();
  //! Table I: initial camera pose in the base frame.
  static vpHomogeneousMatrix tableI_bMc0();
  //! Table I: desired (final) camera pose in the base frame.
  static vpHomogeneousMatrix tableI_bMcd();
  //! The simulated camera of section III: OV5640, 1280 x 720, principal point (620.9, 238.2) px, focal (1297, 1298) px.
  static vpCameraParameters simulationCamera();

  //! Section IV: the marker frame in the base frame (z out of the marker face).
  static vpHomogeneousMatrix tableII_bMo();
  //! Table II: initial camera pose in the base frame.
  static vpHomogeneousMatrix tableII_bMc0();
  //! Table II: desired (final) camera pose in the base frame.
  static vpHomogeneousMatrix tableII_bMcd();

  //! Image width of the cameras of both sections, in [px].
  static const unsigned int image_width = 1280;
  //! Image height of the cameras of both sections, in [px].
  static const unsigned int image_height = 720;

  //! The quintic phase \f$p(t)\f$ of (30)-(31), from 0 to \f$2\pi\f$ over [0, \e tf] ([s]), constant outside.
  static double quinticPhase(double t, double tf = 5.);
  /*!
    The desired camera pose of (30)-(31) at time \e t ([s]), starting from \e bMcd0.
    \param bMcd0 [in] : Desired camera pose in the base frame at \f$t = 0\f$.
    \param t [in] : Time, in [s].
    \param tf [in] : Duration of the motion, in [s]; the pose is constant after it.
    \param lambda [in] : Radius of the circle, in [m].
    \param alpha_deg [in] : Swing of the first angle, in [deg].
    \param beta_deg [in] : Swing of the second angle, in [deg].
  */
  static vpHomogeneousMatrix trackingPose(const vpHomogeneousMatrix &bMcd0, double t, double tf = 5.,
                                          double lambda = 0.1, double alpha_deg = 5., double beta_deg = 20.);
  /*!
    The motion of the desired camera frame \f$c^*\f$ of trackingPose() at time \e t, for
    vpServoSecondOrder::setDesiredCameraMotion().
    \param bMcd0, t, tf, lambda, alpha_deg, beta_deg [in] : As for trackingPose().
    \param v_star [out] : Twist of \f$c^*\f$ in \f$c^*\f$ (m/s, rad/s).
    \param a_star [out] : Its classical acceleration in \f$c^*\f$ (m/s², rad/s²): the acceleration of the origin
    of \f$c^*\f$ and its angular acceleration, \f${\bf a}^* = \dot{\bf v}^* - [v^* \times \omega^*;\ 0]\f$.
    Both are analytic: with \f${\bf R} = {\bf R}_z(\theta_z){\bf R}_y(\theta_y){\bf R}_x(\theta_x)\f$,
    \f$v^* = {\bf R}^\top\dot{\bf p}\f$, \f$\omega^* = {\bf E}(\theta)\dot\theta\f$ with the columns
    \f${\bf x}\f$, \f${\bf R}_x^\top{\bf y}\f$, \f${\bf R}_x^\top{\bf R}_y^\top{\bf z}\f$, and
    \f${\bf a}^* = ({\bf R}^\top\ddot{\bf p},\ \dot{\bf E}\dot\theta + {\bf E}\ddot\theta)\f$.
  */
  static void trackingMotion(const vpHomogeneousMatrix &bMcd0, double t, vpColVector &v_star, vpColVector &a_star,
                             double tf = 5., double lambda = 0.1, double alpha_deg = 5., double beta_deg = 20.);
  /*!
    The pose noise of section III: \e bMc with Gaussian noise of standard deviation \e sigma_t ([m]) on each axis of
    the position, in the base frame, and \e sigma_r ([rad]) on each component of a rotation vector, in the camera
    frame: \f${}^b\widetilde{\bf M}_c = {}^b{\bf M}_c\,\exp([\delta\theta]_\times)\f$, then \f$\delta t\f$ added to the
    position. The three rotation draws come first, then the three translation draws, from \e rng.
    Throws vpException::badValue for a negative or non-finite sigma.
  */
  static vpHomogeneousMatrix noisyPose(const vpHomogeneousMatrix &bMc, double sigma_t, double sigma_r,
                                       std::mt19937 &rng);
};

#endif
