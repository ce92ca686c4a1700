// SPDX-License-Identifier: GPL-3.0-or-later
// Fuzz target: vpTagPoseEstimator on a small image and intrinsics from arbitrary bytes, tracked twice (the second
// call runs the jump test against the first pose). A vpException is an accepted outcome. A crash, a sanitizer
// report, another exception, or an accepted pose that is not a finite rigid transform with the tag in front of
// the camera, is a defect. Input layout: see makeSeedCorpus.cpp.
#include <cmath>
#include <string>

#include <visp3/tag_pose/vpTagPoseEstimator.h>

#include "fuzzInput.h"

namespace
{
// Largest side of the fuzzed images (px): apriltag takes about 1 ms on such an image under the sanitizers.
const unsigned int maxSide = 128;

void requireRigidInFront(const vpHomogeneousMatrix &cMo)
{
  for (unsigned int i = 0; i < 3; ++i)
    for (unsigned int j = 0; j < 4; ++j)
      if (!std::isfinite(cMo[i][j]))
        fuzzDefect("accepted pose has a non-finite entry (" + std::to_string(i) + ", " + std::to_string(j) + ")");
  if (!cMo.isAnHomogeneousMatrix(1e-6))
    fuzzDefect("accepted pose is not a rigid transform");
  if (!(cMo[2][3] > 0.))
    fuzzDefect("accepted pose puts the tag behind the camera, z = " + std::to_string(cMo[2][3]));
}
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
  FuzzInput in(data, size);
  const unsigned int width = in.byte() % (maxSide + 1), height = in.byte() % (maxSide + 1);
  const float decimate = in.take<float>();
  const uint8_t method = in.byte() % 8; // the six methods and two past them, inside the enumeration's range
  const uint8_t flags = in.byte();
  const double tagSize = in.number();
  const double px = in.number(), py = in.number(), u0 = in.number(), v0 = in.number();
  vpImage<unsigned char> I(height, width, 0);
  for (unsigned int k = 0; k < width * height && in.remaining() > 0; ++k)
    I.bitmap[k] = in.byte();

  try {
    // Building an estimator takes about 0.2 s (apriltag's tag family tables): one serves every input.
    static vpTagPoseEstimator estimator(0.06, 0, vpCameraParameters(600., 600., 320., 240.));
    estimator.setTagSize(tagSize);
    estimator.setCameraParameters(vpCameraParameters(px, py, u0, v0));
    estimator.setQuadDecimate(decimate);
    estimator.setPoseEstimationMethod(static_cast<vpDetectorAprilTag::vpPoseEstimationMethod>(method));
    estimator.setHalfPixelCorrection(flags & 1);
    estimator.setEdgeRefinement(flags & 2);
    for (int k = 0; k < 2; ++k)
      if (estimator.track(I) == vpTagPoseEstimator::TAG_DETECTED) {
        requireRigidInFront(estimator.get_cMo());
        for (const vpImagePoint &c : estimator.getCorners())
          if (!std::isfinite(c.get_u()) || !std::isfinite(c.get_v()))
            fuzzDefect("non-finite corner of an accepted detection");
      }
  } catch (const vpException &) {
  }
  return 0;
}
