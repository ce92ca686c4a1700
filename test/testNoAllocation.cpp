// The hot path of vpServoSecondOrder (feature updates from a pose, then the non-allocating control law, with every
// e-dot estimator and the desired camera motion) and of vpPoseFilter must not touch the heap: count every operator
// new while they run.
#include <atomic>
#include <cstdlib>
#include <new>

#include <gtest/gtest.h>

#include <visp3/core/vpExponentialMap.h>
#include <visp3/core/vpMath.h>
#include <visp3/sovs/vpCameraVelocityIntegrator.h>
#include <visp3/sovs/vpFeaturePointSecondOrder.h>
#include <visp3/sovs/vpFeatureQuaternion.h>
#include <visp3/sovs/vpFeatureTranslationSecondOrder.h>
#include <visp3/sovs/vpPoseFilter.h>
#include <visp3/sovs/vpServoSecondOrder.h>

namespace
{
std::atomic<long> allocations{0};
}

void *operator new(std::size_t n)
{
  ++allocations;
  if (void *p = std::malloc(n ? n : 1))
    return p;
  throw std::bad_alloc();
}
void *operator new[](std::size_t n)
{
  return operator new(n);
}
void operator delete(void *p) noexcept
{
  std::free(p);
}
void operator delete[](void *p) noexcept
{
  std::free(p);
}
void operator delete(void *p, std::size_t) noexcept
{
  std::free(p);
}
void operator delete[](void *p, std::size_t) noexcept
{
  std::free(p);
}

namespace
{
vpHomogeneousMatrix poseAt(int k)
{
  return vpHomogeneousMatrix(-0.3 + 0.001 * k, 0.3, -0.4, vpMath::rad(-5. + 0.1 * k), 0.1, vpMath::rad(-60.));
}
} // namespace

TEST(NoAllocation, PBVSStep)
{
  const vpHomogeneousMatrix cdMo(-0.486, 0.030, 1.422, M_PI, 0., 0.);
  vpColVector v_star(6, 0.), a_star(6, 0.);
  v_star[0] = 0.05;
  v_star[5] = 0.1;
  a_star[2] = 0.2;
  for (vpFeatureTranslationSecondOrder::vpFeatureTranslationRepresentationType type :
       {vpFeatureTranslationSecondOrder::cdMc, vpFeatureTranslationSecondOrder::cMo})
    for (vpServoSecondOrder::vpErrorDerivativeType edot :
         {vpServoSecondOrder::ERROR_DERIVATIVE_FINITE_DIFFERENCE, vpServoSecondOrder::ERROR_DERIVATIVE_FROM_MOTION,
          vpServoSecondOrder::ERROR_DERIVATIVE_OBSERVER}) {
      vpFeatureTranslationSecondOrder t(type), td(type);
      vpFeatureQuaternion q(vpFeatureQuaternion::cdRc);
      td.buildFrom(type == vpFeatureTranslationSecondOrder::cMo ? cdMo : vpHomogeneousMatrix());
      vpServoSecondOrder task;
      task.addFeature(t, td);
      task.addFeature(q);
      task.setGains(11.56, 6.8);
      task.setErrorDerivative(edot, 0.05);
      vpCameraVelocityIntegrator integrator;
      vpColVector a(6);
      // Closed loop at 20 Hz on a kinematic camera, whose pose update (which allocates) is left out of the count.
      vpHomogeneousMatrix cdMc = poseAt(0);
      long counted = 0;
      for (int k = 0; k < 100; ++k) {
        const vpHomogeneousMatrix cMo = cdMc.inverse() * cdMo;
        const long before = allocations.load();
        t.buildFrom(type == vpFeatureTranslationSecondOrder::cMo ? cMo : cdMc);
        q.buildFrom(cdMc);
        if (edot == vpServoSecondOrder::ERROR_DERIVATIVE_FROM_MOTION)
          task.setDesiredCameraMotion(v_star, a_star);
        task.computeControlLaw(integrator.getVelocity(), a);
        integrator.integrate(a, 0.05);
        counted += allocations.load() - before;
        cdMc = cdMc * vpExponentialMap::direct(integrator.getVelocity(), 0.05);
      }
      EXPECT_EQ(counted, 0) << "translation type " << type << ", e-dot estimator " << edot;
      EXPECT_TRUE(std::isfinite(a.frobeniusNorm()));
    }
}

TEST(NoAllocation, PoseFilterStep)
{
  for (vpPoseFilter::vpObjectMotionModel model :
       {vpPoseFilter::STATIC_OBJECT, vpPoseFilter::CONSTANT_VELOCITY_OBJECT}) {
    vpPoseFilter filter(model);
    vpColVector v(6, 0.), a(6, 0.);
    v[0] = 0.1;
    v[4] = -0.2;
    a[2] = 0.3;
    std::vector<vpHomogeneousMatrix> cMo;
    for (int k = 0; k < 100; ++k)
      cMo.push_back(poseAt(k).inverse());
    const long before = allocations.load();
    double sum = 0.;
    for (int k = 0; k < 100; ++k) {
      sum += filter.correct(cMo[k])[2][3];
      filter.predict(v, a, 0.05);
      if (k == 50)
        filter.reset();
    }
    EXPECT_EQ(allocations.load() - before, 0) << "model " << model;
    EXPECT_TRUE(std::isfinite(sum));
  }
}

TEST(NoAllocation, IBVSStep)
{
  vpFeaturePointSecondOrder p[4], pd[4];
  vpServoSecondOrder task;
  for (int j = 0; j < 4; ++j) {
    pd[j].buildFrom(0.1 * (j % 2) - 0.05, 0.1 * (j / 2) - 0.05, 1.);
    p[j].buildFrom(0.12 * (j % 2) - 0.04, 0.12 * (j / 2) - 0.07, 1.2);
    task.addFeature(p[j], pd[j]);
  }
  task.setGains(11.56, 6.8);
  for (vpServo::vpServoIteractionMatrixType type : {vpServo::CURRENT, vpServo::DESIRED, vpServo::MEAN}) {
    task.setInteractionMatrixType(type);
    vpColVector v(6, 0.01), a(6);
    const long before = allocations.load();
    for (int k = 0; k < 100; ++k) {
      for (int j = 0; j < 4; ++j)
        p[j].buildFrom(0.12 * (j % 2) - 0.04 + 1e-4 * k, 0.12 * (j / 2) - 0.07, 1.2 - 1e-3 * k);
      task.computeControlLaw(v, a);
    }
    EXPECT_EQ(allocations.load() - before, 0) << "interaction matrix type " << type;
  }
}
