// SPDX-License-Identifier: GPL-3.0-or-later
/*!
  \file vpFeatureThetaUSecondOrder.h
  \brief Orientation feature: the rotation vector \f$\theta{\bf u}\f$, with its interaction matrix and its derivative.
*/
#ifndef vpFeatureThetaUSecondOrder_h
#define vpFeatureThetaUSecondOrder_h

#include <visp3/core/vpHomogeneousMatrix.h>
#include <visp3/core/vpQuaternionVector.h>
#include <visp3/core/vpRotationMatrix.h>
#include <visp3/core/vpThetaUVector.h>
#include <visp3/sovs/vpFeatureRotationSecondOrder.h>

/*!
  \class vpFeatureThetaUSecondOrder
  \ingroup group_sovs_features

  \brief The camera orientation as the rotation vector \f$\theta{\bf u}\f$ (angle \f$\theta\f$ in rad, unit axis
  \f${\bf u}\f$), ViSP's vpFeatureThetaU with the time derivative of its interaction matrix, for second-order servoing.

  With the type vpFeatureThetaUSecondOrder::cdRc the rotation is \f${^{c^*}}{\bf R}_c\f$, from the current to the
  desired camera frame; with vpFeatureThetaUSecondOrder::cRcd it is \f${^{c}}{\bf R}_{c^*}\f$, whose rotation vector
  is the opposite. Of the rotation vectors of a rotation, the one with \f$0 \leq \theta \leq \pi\f$ is kept, as
  vpFeatureQuaternion keeps \f$q_0 \geq 0\f$; the angle is readable with getTheta().

  \b Interaction \b matrix. Write \f$\phi = \theta{\bf u}\f$ and \f${\bf S} = [\phi]_\times\f$. For cdRc the desired
  frame is fixed and \f${^{c^*}}\dot{\bf R}_c = {^{c^*}}{\bf R}_c [\omega]_\times\f$ with \f$\omega\f$ in the camera
  frame; differentiating \f${\bf R} = \exp([\phi]_\times)\f$ gives \f$\omega = {\bf J}_r(\phi)\dot\phi\f$, the right
  Jacobian of SO(3), whose inverse is
  \f[ \dot\phi = {\bf A}(\phi)\,\omega, \qquad
      {\bf A}(\phi) = {\bf J}_r^{-1}(\phi) = {\bf I}_3 + \frac{1}{2}{\bf S} + \beta(\theta)\,{\bf S}^2, \qquad
      \beta(\theta) = \frac{1}{\theta^2}\left(1 - \frac{\mathrm{sinc}\,\theta}{\mathrm{sinc}^2(\theta/2)}\right)
                    = \frac{1}{\theta^2} - \frac{\cot(\theta/2)}{2\theta}, \f]
  that is ViSP's \f${\bf L}_{\theta u} = {\bf I}_3 + \frac{\theta}{2}[{\bf u}]_\times + (1 -
  \frac{\mathrm{sinc}\,\theta}{\mathrm{sinc}^2(\theta/2)})[{\bf u}]_\times^2\f$ and \f${\bf L} = [{\bf 0}_3\ \
  {\bf A}(\phi)]\f$. For cRcd, \f${^{c}}\dot{\bf R}_{c^*} = -[\omega]_\times {^{c}}{\bf R}_{c^*}\f$ is a left product,
  whose matrix is \f${\bf J}_l^{-1}(\phi) = {\bf A}(-\phi)\f$: \f${\bf L} = [{\bf 0}_3\ \ -{\bf A}(-\phi)]\f$, ViSP's
  \f$-{\bf I}_3 + \frac{\theta}{2}[{\bf u}]_\times - (\dots)[{\bf u}]_\times^2\f$ with \f$\phi\f$ of cRcd.

  \b Derivative. \f$\beta\f$ depends on \f$\theta^2 = \phi^\top\phi\f$, so with \f$\gamma(\theta) =
  \beta'(\theta)/\theta\f$, \f$\dot\beta = \gamma\,\phi^\top\dot\phi\f$ and, for \f$\dot\phi = {\bf L}{\bf v}\f$ of
  the twist given to interactionDerivative() and \f$\dot{\bf S} = [\dot\phi]_\times\f$,
  \f[ \dot{\bf A} = \frac{1}{2}\dot{\bf S} + \gamma\,(\phi^\top\dot\phi)\,{\bf S}^2
                  + \beta\,(\dot{\bf S}{\bf S} + {\bf S}\dot{\bf S}), \qquad
      \gamma(\theta) = -\frac{2}{\theta^4} + \frac{\cot(\theta/2)}{2\theta^3} + \frac{1}{4\theta^2\sin^2(\theta/2)},
  \f]
  the derivative of \f${\bf A}(-\phi)\f$ being the same with \f$-\phi, -\dot\phi\f$. Both closed forms cancel
  near \f$\theta = 0\f$; below \f$\theta = 0.1\f$ rad their series are used,
  \f[ \beta = \frac{1}{12} + \frac{\theta^2}{720} + \frac{\theta^4}{30240} + \frac{\theta^6}{1209600}
            + \frac{\theta^8}{47900160}, \qquad
      \gamma = \frac{1}{360} + \frac{\theta^2}{7560} + \frac{\theta^4}{201600} + \frac{\theta^6}{5987520}, \f]
  (the coefficients are those of \f$x\cot x\f$, Bernoulli numbers), whose truncation there is below
  \f$10^{-16}\f$.

  \b Moving \b desired \b frame (see vpBasicFeatureSecondOrder). When \f$c^*\f$ rotates too, with \f$\omega^*\f$
  in \f$c^*\f$, \f${^{c^*}}\dot{\bf R}_c = {^{c^*}}{\bf R}_c[\omega]_\times - [\omega^*]_\times{^{c^*}}{\bf R}_c\f$:
  the right product gives \f${\bf A}(\phi)\f$, the left one \f$-{\bf A}(-\phi)\f$,
  \f[ \dot\phi = {\bf A}(\phi)\,\omega - {\bf A}(-\phi)\,\omega^*, \qquad
      {\bf L}_{s,c^*} = \begin{bmatrix} {\bf 0}_3 & -{\bf A}(-\phi) \end{bmatrix}, \f]
  and for cRcd the roles swap: \f${\bf L}_{s,c^*} = [{\bf 0}_3\ \ {\bf A}(\phi)]\f$. \f$\dot{\bf L}\f$ and
  \f$\dot{\bf L}_{s,c^*}\f$ follow from \f$\dot{\bf A}\f$ with the \f$\dot\phi\f$ of both motions. Both types depend on
  \f$c^*\f$ (dependsOnDesiredFrame()); the desired value stays \f$\theta{\bf u}^* = 0\f$.

  \b Regular \b range. \f$\det {\bf A}(\phi) = 1/\mathrm{sinc}^2(\theta/2)\f$, from 1 at rest to
  \f$\pi^2/4\f$ at \f$\theta = \pi\f$: \f$\beta\f$ and \f$\gamma\f$ have their first poles at \f$\theta = 2\pi\f$
  (the "\f$\theta = 2n\pi\f$" singularity the paper cites), which a rotation vector with \f$\theta \leq \pi\f$ never
  reaches. Over the whole range of rotations between two frames the interaction matrix is regular and its condition
  number at most \f$\pi/2\f$ (the singular values are 1 along \f${\bf u}\f$ and
  \f$(\theta/2)/\sin(\theta/2)\f$ across it). Only the choice of the vector is discontinuous, at exactly
  \f$\theta = \pi\f$, where \f$\pi{\bf u}\f$ and \f$-\pi{\bf u}\f$ are the same rotation.

  \b Against \b the \b quaternion. vpFeatureQuaternion's \f${\bf B}_1\f$ has \f$\det {\bf B}_1 = q_0/8\f$ and
  loses rank along the axis at \f$\theta = \pi\f$. At rest, the second-order law of vpServoSecondOrder asks for the
  angular acceleration \f$k_p {\bf L}^{-1}{\bf e}\f$ along the axis: since \f${\bf L}_\omega{\bf u} = {\bf u}\f$
  here and \f${\bf B}_1{\bf u} = \frac{q_0}{2}{\bf u}\f$ there, that is \f$k_p\theta\f$ for \f$\theta{\bf u}\f$ and
  \f$k_p \sin(\theta/2) / (q_0/2) = 2k_p\tan(\theta/2)\f$ for the quaternion, which grows without bound as the
  rotation nears \f$\pi\f$. With \f$\theta{\bf u}\f$ the error follows the PD dynamics in the angle itself, so the
  commanded accelerations scale with the rotation to be made.

  \code
#include <visp3/sovs/vpFeatureThetaUSecondOrder.h>

int main()
{
  vpHomogeneousMatrix cdMc(0.1, 0.0, 0.2, vpMath::rad(10), vpMath::rad(-20), vpMath::rad(170));
  vpFeatureThetaUSecondOrder tu(vpFeatureThetaUSecondOrder::cdRc);
  tu.buildFrom(cdMc);
  vpColVector v(6, 0.);
  v[4] = 0.1; // rotate about the camera y axis at 0.1 rad/s
  vpMatrix L = tu.interaction();                // 3 x 6
  vpMatrix L_dot = tu.interactionDerivative(v); // 3 x 6
  vpMatrix L_cd = tu.interactionDesiredFrame(); // 3 x 6, for a moving desired frame
  std::cout << "theta = " << tu.getTheta() << "\nL =\n" << L << "\nL_dot =\n" << L_dot << "\nL_cd =\n" << L_cd
            << std::endl;
}
  \endcode
*/
class VISP_EXPORT vpFeatureThetaUSecondOrder : public vpFeatureRotationBuilder<vpFeatureThetaUSecondOrder>
{
public:
  //! Which rotation the rotation vector represents.
  typedef enum {
    cdRc, //!< \f${^{c^*}}{\bf R}_c\f$: rotation from the current to the desired camera frame.
    cRcd  //!< \f${^{c}}{\bf R}_{c^*}\f$: its inverse.
  } vpFeatureThetaUSecondOrderRotationRepresentationType;

  //! Feature of \f${^{c^*}}{\bf R}_c\f$ (cdRc), at the identity until buildFrom().
  vpFeatureThetaUSecondOrder();
  //! Feature of the rotation type \e r (vpException::badValue if \e r is neither cdRc nor cRcd), at the identity
  //! until buildFrom().
  explicit vpFeatureThetaUSecondOrder(vpFeatureThetaUSecondOrderRotationRepresentationType r);

  // From a rotation matrix, a pose or a unit quaternion, the rotation vector with theta <= pi.
  using vpFeatureRotationBuilder<vpFeatureThetaUSecondOrder>::buildFrom;
  //! From a rotation vector (badValue if not finite), turned to the equivalent one with \f$\theta \leq \pi\f$.
  vpFeatureThetaUSecondOrder &buildFrom(const vpThetaUVector &tu);

  //! True if \e other is a vpFeatureThetaUSecondOrder (or derived) of the same rotation type.
  bool hasSameTypeAs(const vpBasicFeatureSecondOrder &other) const override;
  //! A new feature of the same type and rotation type, at the identity (as vpBasicFeature::duplicate()).
  vpFeatureThetaUSecondOrder *duplicate() const override;
  //! Three components, at the identity, not built.
  void init() override;
  //! Prints the selected components on std::cout.
  void print(unsigned int select = FEATURE_ALL) const override;

  //! \f$\theta u_x\f$ (rad), the first component of \e s.
  double get_TUx() const { return s[0]; }
  //! \f$\theta u_y\f$ (rad).
  double get_TUy() const { return s[1]; }
  //! \f$\theta u_z\f$ (rad).
  double get_TUz() const { return s[2]; }
  //! The angle \f$\theta \in [0, \pi]\f$ (rad).
  double getTheta() const;
  //! The rotation the feature represents.
  vpFeatureThetaUSecondOrderRotationRepresentationType getFeatureThetaUType() const { return rotation; }
  //! Changes the rotation the feature represents (vpException::badValue, the feature unchanged, if \e r is neither
  //! cdRc nor cRcd); rebuild it afterwards.
  void setFeatureThetaUType(vpFeatureThetaUSecondOrderRotationRepresentationType r);

  //! Selector of \f$\theta u_x\f$ for vpServo::addFeature() and interaction().
  static unsigned int selectTUx() { return FEATURE_LINE[0]; }
  //! Selector of \f$\theta u_y\f$.
  static unsigned int selectTUy() { return FEATURE_LINE[1]; }
  //! Selector of \f$\theta u_z\f$.
  static unsigned int selectTUz() { return FEATURE_LINE[2]; }

protected:
  void computeAngular(const Eigen::Vector3d &w, const Eigen::Vector3d &w_cd, Eigen::Matrix3d &Lw,
                      Eigen::Matrix3d &Lw_dot, Eigen::Matrix3d &Lw_cd, Eigen::Matrix3d &Lw_cd_dot) const override;
  //! Stores the rotation vector of the unit quaternion (w, x, y, z), validated first; the one with
  //! \f$\theta \leq \pi\f$. Computed through the quaternion, it stays accurate near \f$\pi\f$, where the skew part
  //! of \f${\bf R}\f$ that vpThetaUVector reads vanishes.
  void setFromQuaternion(double w, double x, double y, double z) override;

private:
  vpFeatureThetaUSecondOrderRotationRepresentationType rotation;
};

#endif
