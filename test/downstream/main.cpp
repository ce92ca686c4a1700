// Second-order PBVS step through the installed headers and library: prints the first acceleration command.
#include <iostream>

#include <visp3/sovs/vpFeatureQuaternion.h>
#include <visp3/sovs/vpFeatureTranslationSecondOrder.h>
#include <visp3/sovs/vpServoSecondOrder.h>

int main()
{
  vpHomogeneousMatrix cdMc(0.1, -0.2, 0.3, 0.2, -0.1, 0.4);
  vpFeatureTranslationSecondOrder t(vpFeatureTranslationSecondOrder::cdMc);
  vpFeatureQuaternion q(vpFeatureQuaternion::cdRc);
  t.buildFrom(cdMc);
  q.buildFrom(cdMc);
  vpServoSecondOrder task;
  task.addFeature(t);
  task.addFeature(q);
  task.setGains(11.56, 6.8);
  const vpColVector a = task.computeControlLaw(vpColVector(6, 0.));
  std::cout << "a = " << a.t() << std::endl;
  // At rest, a = -kp L^-1 e: its linear part is -kp c*Rc^T c*t_c.
  const vpColVector expected = -11.56 * (cdMc.getRotationMatrix().t() * vpColVector(cdMc.getTranslationVector()));
  for (unsigned int i = 0; i < 3; ++i)
    if (std::fabs(a[i] - expected[i]) > 1e-9) {
      std::cerr << "unexpected acceleration component " << i << ": " << a[i] << " instead of " << expected[i]
                << std::endl;
      return 1;
    }
  return 0;
}
