// Shared by the robot_mujoco tests: a Gen3 joint posture to start inverse kinematics from.
#ifndef gen3TestSupport_h
#define gen3TestSupport_h

#include <visp3/core/vpColVector.h>

namespace gen3_test
{
// Menagerie's "home" posture (0, 15, 180, -130, 0, 55, 90 deg), a natural first guess for poses in front of the robot.
inline vpColVector homePosture()
{
  const double home[7] = {0.0, 0.26179939, 3.14159265, -2.26892803, 0.0, 0.95993109, 1.57079633};
  vpColVector q(7);
  for (unsigned int i = 0; i < 7; ++i)
    q[i] = home[i];
  return q;
}
} // namespace gen3_test

#endif
