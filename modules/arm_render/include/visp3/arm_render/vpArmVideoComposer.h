// SPDX-License-Identifier: GPL-3.0-or-later
/*!
  \file vpArmVideoComposer.h
  \brief The frames of a video of an arm that servoes a camera: the arm, the camera's view and plots of the errors.
*/
#ifndef vpArmVideoComposer_h
#define vpArmVideoComposer_h

#include <array>
#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <visp3/core/vpCameraParameters.h>
#include <visp3/core/vpColVector.h>
#include <visp3/core/vpConfig.h>
#include <visp3/core/vpHomogeneousMatrix.h>
#include <visp3/core/vpImage.h>
#include <visp3/core/vpImagePoint.h>
#include <visp3/core/vpRGBa.h>

/*!
  \brief What stays the same over a video: the object that the camera looks at, the camera and the viewpoint.
  \ingroup group_arm_render
*/
struct vpArmVideoScene {
  std::string title;       //!< The header's first line (the run's name).
  std::string description; //!< The header's second line (what the run is).
  std::string arm;         //!< The arm's name, the title over its picture (vpArmDescription::display_name).
  vpHomogeneousMatrix bMo; //!< The object (marker) frame in the base frame.
  //! The four object points (the marker's corners) in the object frame, homogeneous: (X, Y, Z, 1).
  std::array<vpColVector, 4> o_P;
  double marker_side = 0.2;  //!< in [m]: the side of the square drawn at the object.
  vpCameraParameters cam;    //!< The intrinsics of the 1280x720 camera whose pixel coordinates the track holds.
  bool rendered_tag = false; //!< The camera's view shows a rendered marker (setCameraView()), not only the points.
  double view_azimuth = 0.;  //!< in [rad]: the azimuth of the arm's viewpoint (vpMujocoArmRenderer::setViewpoint()).
};

/*!
  \brief What a video shows of a run: the logged series, sampled at the frames.
  \ingroup group_arm_render

  The plotted series have one value per logged row; the others one value per frame, frame k showing the row
  frame_rows[k].
*/
struct vpArmVideoTrack {
  std::vector<double> time;              //!< in [s]: the time of every row, from the first to the last.
  std::vector<double> position_error;    //!< in [m]: \f$\|{^{c^*}}{\bf t}_c\|\f$ at every row.
  std::vector<double> rotation_error;    //!< in [deg]: the angle of \f${^{c^*}}{\bf R}_c\f$ at every row.
  std::vector<double> torque_norm;       //!< in [N m]: \f$\|\boldsymbol{\tau}\|\f$ at every row.
  std::vector<size_t> frame_rows;        //!< The row shown by each frame, not decreasing.
  std::vector<vpColVector> q;            //!< in [rad]: the joint positions at each frame.
  std::vector<vpHomogeneousMatrix> bMc;  //!< The camera pose at each frame.
  std::vector<vpHomogeneousMatrix> bMcd; //!< The desired camera pose at each frame.
  //! The pixel coordinates of the four object points in the 1280x720 image at each frame.
  std::vector<std::array<vpImagePoint, 4>> points;
};

/*!
  \class vpArmVideoComposer
  \ingroup group_arm_render

  \brief Composes the 1280x720 frames of a video of a run: on the left (640x540) the arm rendered by
  vpMujocoArmRenderer at the logged joint positions, with the desired and current camera frames, the camera's path so
  far and its lines of sight to the object; on the right the run's name, the time and the camera's view (640x360,
  the 1280x720 camera at half size) with the object points now, their paths in the image and where the desired pose
  sees them; below (1280x180) the position error, the rotation error and the torque norm up to the current time.

  The arm's viewpoint is fixed for the whole video, fitted (vpMujocoArmRenderer::fitViewpoint()) to every posture of
  the track, to the tips of the desired camera frames and, for a rendered marker, to its corners, so that the whole
  motion stays in the picture; what does not change from frame to frame (panels, legends, the plots' axes) is drawn
  once by setTrack().

  A frame at half size takes the half-size intrinsics \f$(p_x/2, p_y/2, (u_0 + 1/2)/2 - 1/2, (v_0 + 1/2)/2 - 1/2)\f$
  (cameraViewParameters()): pixel centres map onto pixel centres.
*/
class VISP_EXPORT vpArmVideoComposer
{
public:
  /*!
    Renders the camera's view for a pose \f${^c}{\bf M}_o\f$ of the object in the camera frame into a
    cameraViewWidth() x cameraViewHeight() image; returns false when there is nothing to render (the object behind
    the camera).
  */
  typedef std::function<bool(const vpHomogeneousMatrix &cMo, vpImage<vpRGBa> &view)> CameraView;

  /*!
    \param mjcf_file [in] : The arm's MJCF file.
    \param scene [in] : The object, the camera and the viewpoint.
    \exception vpException : As vpMujocoArmRenderer (an unreadable model, no EGL display).
  */
  vpArmVideoComposer(const std::string &mjcf_file, const vpArmVideoScene &scene);
  ~vpArmVideoComposer();
  vpArmVideoComposer(const vpArmVideoComposer &) = delete;
  vpArmVideoComposer &operator=(const vpArmVideoComposer &) = delete;

  //! The number of joint positions of the arm, the size of each of vpArmVideoTrack::q.
  unsigned int nq() const;
  //! The width of a frame (1280).
  static unsigned int getWidth();
  //! The height of a frame (720).
  static unsigned int getHeight();
  //! The width of the camera's view (640).
  static unsigned int cameraViewWidth();
  //! The height of the camera's view (360).
  static unsigned int cameraViewHeight();
  //! The intrinsics of the camera's view: the scene's camera at half size.
  vpCameraParameters cameraViewParameters() const;

  //! The renderer of the camera's view, for a scene with a rendered marker (vpArmVideoScene::rendered_tag).
  void setCameraView(const CameraView &view);

  /*!
    The run to show, copied: fits the viewpoint and draws the background. On an error the composer keeps the track
    it had.
    \exception vpException::dimensionError : A plotted series whose size is not that of time, a per-frame series whose
    size is not that of frame_rows, a joint vector whose size is not nq().
    \exception vpException::badValue : No row or no frame, a frame row past the last row or before the previous
    frame's, a time that decreases, or a value that is not finite (the message names the series and the index).
  */
  void setTrack(const vpArmVideoTrack &track);

  //! The number of frames of the track (0 before setTrack()).
  unsigned int frames() const;

  /*!
    Frame \e k of the track, 0 <= k < frames().
    \exception vpException::notInitialized : No track yet.
    \exception vpException::badValue : \e k out of range.
    \exception vpException::dimensionError : The camera's view was not cameraViewWidth() x cameraViewHeight().
  */
  void compose(unsigned int k, vpImage<vpRGBa> &frame);

private:
  class Impl;
  std::unique_ptr<Impl> impl;
};

#endif
