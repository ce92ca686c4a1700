// SPDX-License-Identifier: GPL-3.0-or-later
// The view of the tag that the vision tests sweep: its centre on the image centre, at a depth and a tilt.
#ifndef tagViewSupport_h
#define tagViewSupport_h

#include <visp3/core/vpHomogeneousMatrix.h>
#include <visp3/core/vpMath.h>
#include <visp3/core/vpRxyzVector.h>
#include <visp3/vision_sim/vpSimulatedTagCamera.h>

// Pose of a tag at depth z (m) whose centre projects on the image centre (the principal point of the Gen3's colour
// camera is 122 px above it, and a near tag centred there would leave the image), tilted by (rx, ry, rz) in degrees.
inline vpHomogeneousMatrix viewFromImageCentre(const vpSimulatedTagCamera &camera, double z, double rx, double ry,
                                               double rz)
{
  const vpCameraParameters &cam = camera.getCameraParameters();
  const double x = (0.5 * (camera.getWidth() - 1) - cam.get_u0()) / cam.get_px();
  const double y = (0.5 * (camera.getHeight() - 1) - cam.get_v0()) / cam.get_py();
  return vpHomogeneousMatrix(vpTranslationVector(x * z, y * z, z),
                             vpRotationMatrix(vpRxyzVector(vpMath::rad(rx), vpMath::rad(ry), vpMath::rad(rz))));
}

#endif
