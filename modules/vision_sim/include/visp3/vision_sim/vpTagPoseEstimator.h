/*!
  \file vpTagPoseEstimator.h
  \brief AprilTag detection and pose with a guard against lost tags and pose flips.
*/
#ifndef vpTagPoseEstimator_h
#define vpTagPoseEstimator_h

#include <vector>

#include <visp3/core/vpCameraParameters.h>
#include <visp3/core/vpHomogeneousMatrix.h>
#include <visp3/core/vpImage.h>
#include <visp3/core/vpImagePoint.h>
#include <visp3/detection/vpDetectorAprilTag.h>

/*!
  \class vpTagPoseEstimator
  \ingroup group_vision_sim

  \brief Measures \f$ {}^c\mathbf{M}_o \f$ of one tag36h11 tag per image and only lets plausible poses through.

  Each call to track() detects the tag of the configured id with vpDetectorAprilTag (z aligned with the camera
  axis, the frame of vpSimulatedTagCamera), estimates its pose and classifies the frame:
  - #TAG_DETECTED: the pose is accepted and becomes get_cMo();
  - #TAG_LOST: no tag of that id in the image (out of view, too small, occluded);
  - #TAG_REJECTED_JUMP: the tag is seen but its pose moved more than a frame can allow from the last accepted one,
    typically the planar-pose ambiguity flipping the tilt sign. The measurement is kept in getMeasured_cMo() for
    inspection only.

  In the last two cases get_cMo() still holds the last accepted pose, so a controller never receives a wild value;
  it reads getStatus() to decide whether to hold or extrapolate.

  <b>Jump test.</b> With \f$ n \f$ one plus the frames lost since the last accepted pose (the camera may have moved
  while the tag was out of sight; rejected frames do not widen the test), the measurement is rejected when
  \f[ \theta\left({}^c\mathbf{R}_{o,\mathrm{last}}^{\top}\, {}^c\mathbf{R}_o\right) > n\,\theta_{\max}
      \quad\text{or}\quad \|{}^ct_o - {}^ct_{o,\mathrm{last}}\| > n\, t_{\max}. \f]
  Defaults: \f$ \theta_{\max} = 10^\circ \f$ and \f$ t_{\max} = 0.05 \f$ m per frame, i.e. 200 deg/s and 1 m/s at
  the paper's 20 Hz, several times what the Gen3 reaches in the Table II motions, while a tilt flip of a 20 deg tilted
  tag already moves the rotation by about 40 deg. After setMaxConsecutiveRejections() rejections in a row (default
  10, 0.5 s at 20 Hz; 0 never gives in) the next measurement is accepted anyway: a stable pose that the guard keeps
  refusing means the reference itself was wrong, and holding it forever would be worse.

  <b>Pose method.</b> Measured by testTagPoseAccuracy over 0.2 to 0.8 m, tilts 0 to 40 deg, 0.06 m tag, Gen3
  1280x720 (max / mean over the sweep):

  | method                                 | t max [mm] | t mean [mm] | rot max [deg] | rot mean [deg] |
  |----------------------------------------|-----------:|------------:|--------------:|---------------:|
  | HOMOGRAPHY                             |    17.683 |       1.198 |         4.537 |          0.553 |
  | HOMOGRAPHY_VIRTUAL_VS                  |     1.301 |       0.332 |         0.863 |          0.098 |
  | HOMOGRAPHY_ORTHOGONAL_ITERATION        |     1.521 |       0.343 |         4.226 |          0.154 |
  | BEST_RESIDUAL_VIRTUAL_VS               |     1.300 |       0.332 |         0.863 |          0.098 |
  | HOMOGRAPHY_VIRTUAL_VS + half-pixel fix |      1.256 |       0.148 |         0.865 |          0.092 |
  | the same + sub-pixel edges (default)   |      0.211 |       0.033 |         0.074 |          0.005 |

  apriltag 3 reports corners with pixel centres at half-integer coordinates, ViSP (and its camera calibration) at
  integers; the detector's pose is therefore computed from corners shifted by (0.5, 0.5) px, measured as a constant
  +0.5 px offset on both axes. The "half-pixel fix" shifts them back and refines the pose by virtual visual servoing
  (vpPose::VIRTUAL_VS) from the detector's estimate. Every method's worst rotation error comes from the
  fronto-parallel views, where tilt is a second-order effect on the image: at 0.8 m a 0.5 deg tilt of the 0.06 m
  tag moves its corners by 0.03 px, below apriltag's 0.1 to 0.3 px corner error. The orthogonal iteration and the
  bare homography are worst there (4 to 4.5 deg); virtual visual servoing from the homography stays under 0.9 deg.
  Re-locating each black-border edge to sub-pixel precision (grey level halfway between border and margin along the
  normal, every pixel, then a line fit) brings the corners to 0.02 px of the true projection and the error to
  0.074 deg, so the default is HOMOGRAPHY_VIRTUAL_VS, then the half-pixel fix, edge refinement and VVS.

  <b>Detector settings.</b> Quad decimation 2 (quads are found on a half-resolution image; decoding and edges use
  the full one) with 1 thread. Measured by benchmarkVisionStep at 0.35 m (render + detect + pose, CPU time per
  step on the 2-core machine while other builds were running): decimate 1: 7.8 ms, decimate 2: 5.1 ms (2 threads) /
  6.4 ms (1 thread), decimate 3: 5.0 ms; decimation 2 and 3 give the same accuracy as 1 over the sweep above.
  2 threads save about 1 ms of CPU but, with the simulator and controller sharing the 2 cores, gave worst steps
  of 18 to 40 ms against 7 to 18 ms with 1 thread, so 1 thread is the default.

  \code
  #include <iostream>
  #include <visp3/vision_sim/vpSimulatedTagCamera.h>
  #include <visp3/vision_sim/vpTagPoseEstimator.h>

  int main()
  {
    vpSimulatedTagCamera camera;
    vpTagPoseEstimator estimator(camera.getTagSize(), camera.getTagId(), camera.getCameraParameters());
    vpImage<unsigned char> I;
    camera.acquire(I, vpHomogeneousMatrix(0.0, 0.0, 0.35, 0.0, 0.0, 0.0));
    if (estimator.track(I) == vpTagPoseEstimator::TAG_DETECTED) {
      std::cout << estimator.get_cMo() << std::endl;
    }
    return 0;
  }
  \endcode
*/
class VISP_EXPORT vpTagPoseEstimator
{
public:
  //! Outcome of the last track() call.
  enum vpTagStatus {
    TAG_DETECTED,     //!< Tag found and its pose accepted.
    TAG_LOST,         //!< No tag of the configured id in the image; get_cMo() holds the last accepted pose.
    TAG_REJECTED_JUMP //!< Tag found but its pose jumped; get_cMo() holds the last accepted pose.
  };

  vpTagPoseEstimator(double tagSize, int tagId, const vpCameraParameters &cam);

  vpTagStatus track(const vpImage<unsigned char> &I);
  void reset();

  //! Last accepted pose of the tag in the camera frame; meaningful once hasPose() is true.
  const vpHomogeneousMatrix &get_cMo() const { return m_cMo; }
  //! Pose measured in the last frame where the tag was seen, accepted or not.
  const vpHomogeneousMatrix &getMeasured_cMo() const { return m_cMo_measured; }
  //! Black-border corners of the last frame where the tag was seen, ViSP pixel convention, detector order.
  const std::vector<vpImagePoint> &getCorners() const { return m_corners; }
  vpTagStatus getStatus() const { return m_status; }
  bool hasPose() const { return m_hasPose; }
  unsigned int getNbConsecutiveRejections() const { return m_nbRejections; }
  vpDetectorAprilTag &getDetector() { return m_detector; }

  //! Recompute the pose from corners in ViSP's pixel convention (default on); getCorners() always uses it.
  void setHalfPixelCorrection(bool correct) { m_halfPixelCorrection = correct; }
  //! Re-locate the black-border edges to sub-pixel precision before the pose refinement (default on).
  void setEdgeRefinement(bool refine) { m_edgeRefinement = refine; }
  void setCameraParameters(const vpCameraParameters &cam);
  void setTagSize(double tagSize);
  void setJumpThresholds(double maxRotationPerFrame, double maxTranslationPerFrame);
  void setMaxConsecutiveRejections(unsigned int n) { m_maxRejections = n; }
  void setPoseEstimationMethod(vpDetectorAprilTag::vpPoseEstimationMethod method);
  void setQuadDecimate(float quadDecimate);
  void setNbThreads(int nbThreads);
  unsigned int getMinImageSide() const;

private:
  bool measure(const vpImage<unsigned char> &I);
  void refineCorners(const vpImage<unsigned char> &I);

  double m_tagSize;
  int m_tagId;
  vpCameraParameters m_cam; // checked, with the tag size and id, before m_detector is built
  vpDetectorAprilTag m_detector;
  float m_quadDecimate;
  bool m_halfPixelCorrection;
  bool m_edgeRefinement;
  double m_maxRotation;    // rad per frame
  double m_maxTranslation; // m per frame
  unsigned int m_maxRejections;

  vpTagStatus m_status;
  bool m_hasPose;
  unsigned int m_nbLostSinceAccepted;
  unsigned int m_nbRejections;
  vpHomogeneousMatrix m_cMo;
  vpHomogeneousMatrix m_cMo_measured;
  std::vector<vpImagePoint> m_corners;
};

#endif
