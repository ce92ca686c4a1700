// SPDX-License-Identifier: GPL-3.0-or-later
//! \example tutorial-05-render-gen3-run.cpp
//! Pictures of a run, without a display: the second-order PBVS of tutorial 03 on the simulated Gen3, rendered by
//! MuJoCo offscreen (EGL) 25 times per second of simulated time, with the desired camera pose drawn as a frame.
#include <exception>
#include <iostream>

#include <visp3/io/vpVideoWriter.h>
#include <visp3/robot_mujoco/vpMujocoArmModel.h>
#include <visp3/arm_render/vpMujocoArmRenderer.h>
#include <visp3/robot_mujoco/vpSimulatorMujocoArm.h>
#include <visp3/sovs/vpComputedTorque.h>
#include <visp3/sovs/vpFeatureQuaternion.h>
#include <visp3/sovs/vpFeatureTranslationSecondOrder.h>
#include <visp3/sovs/vpPaperScene.h>
#include <visp3/sovs/vpServoSecondOrder.h>

#include "tutorialOutput.h"

int main(int argc, const char **argv)
{
  try {
    const std::string out = tutorialOutputFolder(argc, argv, "tutorial-05"); // --out DIR, else a temporary one
    const vpArmDescription gen3 = vpArmDescription::gen3(); // model file, camera site, home posture
    vpSimulatorMujocoArm robot(gen3);
    vpMujocoArmModel model(gen3);
    vpComputedTorque torque(model);
    const vpHomogeneousMatrix bMc0 = vpPaperScene::tableI_bMc0(), bMcd = vpPaperScene::tableI_bMcd(); // Table I
    robot.setCameraPose(bMc0, model.getKeyframe(gen3.home_keyframe));

    vpFeatureTranslationSecondOrder t(vpFeatureTranslationSecondOrder::cdMc);
    vpFeatureQuaternion q(vpFeatureQuaternion::cdRc);
    vpServoSecondOrder task;
    task.addFeature(t);
    task.addFeature(q);
    task.setGains(11.56, 6.8);

    //! [Renderer]
    // A fixed viewpoint from behind the robot that sees the arm at the start and at the goal.
    vpMujocoArmRenderer renderer(gen3.model_file, 640, 540);
    const vpColVector q_goal = model.inverseKinematics(bMcd, robot.getJointPositions());
    renderer.fitViewpoint({robot.getJointPositions(), q_goal}, {vpTranslationVector(0., 0., 0.)}, vpMath::rad(300),
                          vpMath::rad(-18));
    renderer.addFloor(0., vpColor(118, 120, 124));
    renderer.addFrame(bMcd, 0.15); // the desired camera pose: x red, y green, z blue
    vpImage<vpRGBa> I;
    vpVideoWriter writer;
    writer.setFileName(out + "/tutorial-05-%03d.png");
    //! [Renderer]

    vpColVector tau(7), a(6);
    for (unsigned int k = 0; k <= 4000; ++k) { // 4 s at 1 kHz
      const vpColVector q_j = robot.getJointPositions(), dq_j = robot.getJointVelocities();
      if (k % 50 == 0) { // the visual law at 20 Hz
        const vpHomogeneousMatrix cdMc = bMcd.inverse() * robot.get_fMc();
        t.buildFrom(cdMc);
        q.buildFrom(cdMc);
        task.computeControlLaw(robot.getCameraVelocity(), a);
      }
      //! [Picture]
      if (k % 40 == 0) { // a picture every 40 ms
        renderer.setJointPositions(q_j);
        renderer.render(I);
        if (k == 0)
          writer.open(I);
        writer.saveFrame(I);
      }
      //! [Picture]
      tau = torque.compute(q_j, dq_j, a);
      robot.setTorque(tau);
      robot.step();
    }
    writer.close();
    const double residual = task.getError().frobeniusNorm();
    std::cout << "final error norm: " << residual << "; pictures " << out << "/tutorial-05-000.png to -100.png"
              << std::endl
              << "as a video: ffmpeg -framerate 25 -i " << out
              << "/tutorial-05-%03d.png -pix_fmt yuv420p tutorial-05.mp4" << std::endl;
    return residual < 1e-3 ? EXIT_SUCCESS : EXIT_FAILURE;
  } catch (const vpException &e) {
    std::cerr << "Catch an exception: " << e.getMessage() << std::endl;
    return EXIT_FAILURE;
  } catch (const std::exception &e) {
    std::cerr << "Catch an exception: " << e.what() << std::endl;
    return EXIT_FAILURE;
  } catch (...) {
    std::cerr << "Catch an unknown exception" << std::endl;
    return EXIT_FAILURE;
  }
}
