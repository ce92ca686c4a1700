// SPDX-License-Identifier: GPL-3.0-or-later
/*!
  \file vpFeatureQuaternion.h
  \brief Orientation feature: the vector part of a unit quaternion, with its interaction matrix and its derivative.
*/
#ifndef vpFeatureQuaternion_h
#define vpFeatureQuaternion_h

#include <visp3/core/vpHomogeneousMatrix.h>
#include <visp3/core/vpQuaternionVector.h>
#include <visp3/core/vpRotationMatrix.h>
#include <visp3/sovs/vpFeatureRotationSecondOrder.h>

/*!
  \class vpFeatureQuaternion
  \ingroup group_sovs_features

  \brief The camera orientation as the vector part \f${\bf q} = (q_1, q_2, q_3)\f$ of a unit quaternion
  \f$q = (q_0, {\bf q})\f$, the orientation feature of the paper's quaternion PBVS (section II-A).

  With the type vpFeatureQuaternion::cdRc the quaternion is that of \f${^{c^*}}{\bf R}_c\f$, the rotation from the
  current to the desired camera frame; with vpFeatureQuaternion::cRcd it is that of
  \f${^{c}}{\bf R}_{c^*} = {^{c^*}}{\bf R}_c^\top\f$, whose vector part is the opposite. Of the two quaternions
  \f$\pm q\f$ of a rotation, the one with \f$q_0 \geq 0\f$ (the shorter rotation, angle at most \f$\pi\f$) is kept;
  \f$q_0 = \sqrt{1 - \|{\bf q}\|^2}\f$ is readable with get_q0().

  \b Interaction \b matrix. For cdRc the desired frame is fixed, so
  \f$\dot{q} = \frac{1}{2} q \circ \omega\f$ (6) with \f$\omega\f$ in the camera frame, whose vector part is (12)-(13):
  \f[ \dot{\bf q} = {\bf B}_1(q)\, \omega, \qquad
      {\bf B}_1(q) = \frac{1}{2}\left(q_0 {\bf I}_3 + [{\bf q}]_\times\right), \qquad
      {\bf L}_{\bf q} = \begin{bmatrix} {\bf 0}_3 & {\bf B}_1(q) \end{bmatrix}, \f]
  and \f$\dot{q}_0 = -\frac{1}{2}{\bf q}^\top\omega\f$. For cRcd, \f${\bf L} = -[{\bf 0}_3\ \ {\bf B}_1(q)]\f$ with the
  quaternion \f$q\f$ of \f${^{c^*}}{\bf R}_c\f$.

  \b Derivative. By the chain rule (17),
  \f[ \dot{\bf B}_1 = \frac{1}{2}\left(\dot{q}_0 {\bf I}_3 + [\dot{\bf q}]_\times\right), \qquad
      \dot{\bf L}_{\bf q} = \begin{bmatrix} {\bf 0}_3 & \dot{\bf B}_1 \end{bmatrix} \f]
  (negated for cRcd), where \f$\dot q\f$ is the quaternion rate for the twist given to interactionDerivative().

  \b Moving \b desired \b frame (see vpBasicFeatureSecondOrder). When \f$c^*\f$ rotates too, with \f$\omega^*\f$
  expressed in \f$c^*\f$, \f${^{c^*}}\dot{\bf R}_c = {^{c^*}}{\bf R}_c [\omega]_\times - [\omega^*]_\times
  {^{c^*}}{\bf R}_c\f$, so \f$\dot q = \frac12 q \circ \omega - \frac12 \omega^* \circ q\f$. The left product has the
  matrix that the paper notes below (12) for a rate in the fixed frame, \f$q_0{\bf I}_3 - [{\bf q}]_\times\f$:
  \f[ \dot{\bf q} = {\bf B}_1(q)\,\omega - {\bf C}_1(q)\,\omega^*, \qquad
      {\bf C}_1(q) = \frac{1}{2}\left(q_0 {\bf I}_3 - [{\bf q}]_\times\right), \qquad
      \dot q_0 = -\frac{1}{2}{\bf q}^\top(\omega - \omega^*), \f]
  \f[ {\bf L}_{s,c^*} = \begin{bmatrix} {\bf 0}_3 & -{\bf C}_1(q) \end{bmatrix}, \qquad
      \dot{\bf L}_{s,c^*} = \begin{bmatrix} {\bf 0}_3 & -\dot{\bf C}_1 \end{bmatrix}, \qquad
      \dot{\bf C}_1 = \frac{1}{2}\left(\dot q_0 {\bf I}_3 - [\dot{\bf q}]_\times\right), \f]
  and \f$\dot{\bf L}_{\bf q}\f$ as above with the \f$\dot q\f$ of both motions. cRcd negates all four matrices.
  Both types depend on \f$c^*\f$ (dependsOnDesiredFrame()); the desired value stays the identity, \f${\bf q}^* = 0\f$,
  and the error \f${\bf e} = {\bf q}\f$ is the camera's orientation in the moving desired frame.

  \b Singularity. \f$\det {\bf B}_1 = q_0 / 8\f$: at a rotation of \f$\pi\f$ (\f$q_0 = 0\f$) the interaction matrix
  loses rank along \f${\bf q}\f$. vpServoSecondOrder then truncates that singular value, so the command stays finite;
  close to it the command along the rotation axis grows like \f$1/q_0\f$.

  \code
#include <visp3/sovs/vpFeatureQuaternion.h>

int main()
{
  vpHomogeneousMatrix cdMc(0.1, 0.0, 0.2, vpMath::rad(10), vpMath::rad(-20), vpMath::rad(30));
  vpFeatureQuaternion q(vpFeatureQuaternion::cdRc);
  q.buildFrom(cdMc);
  vpColVector v(6, 0.);
  v[4] = 0.1; // rotate about the camera y axis at 0.1 rad/s
  vpMatrix L = q.interaction();                // 3 x 6
  vpMatrix L_dot = q.interactionDerivative(v); // 3 x 6
  vpMatrix L_cd = q.interactionDesiredFrame(); // 3 x 6, for a moving desired frame
  std::cout << "q0 = " << q.get_q0() << "\nL =\n" << L << "\nL_dot =\n" << L_dot << "\nL_cd =\n" << L_cd << std::endl;
}
  \endcode
*/
class VISP_EXPORT vpFeatureQuaternion : public vpFeatureRotationBuilder<vpFeatureQuaternion>
{
public:
  //! Which rotation the quaternion represents.
  typedef enum {
    cdRc, //!< \f${^{c^*}}{\bf R}_c\f$: rotation from the current to the desired camera frame (the paper's choice).
    cRcd  //!< \f${^{c}}{\bf R}_{c^*}\f$: its inverse.
  } vpFeatureQuaternionRotationRepresentationType;

  //! Feature of \f${^{c^*}}{\bf R}_c\f$ (cdRc), at the identity until buildFrom().
  vpFeatureQuaternion();
  //! Feature of the rotation type \e r, at the identity until buildFrom() (vpException::badValue if \e r is neither
  //! cdRc nor cRcd).
  explicit vpFeatureQuaternion(vpFeatureQuaternionRotationRepresentationType r);

  // From a rotation matrix, a pose or a vpQuaternionVector, turned to q0 >= 0.
  using vpFeatureRotationBuilder<vpFeatureQuaternion>::buildFrom;
  //! From a unit quaternion \f$(q_0, q_1, q_2, q_3)\f$ (badValue otherwise), turned to \f$q_0 \geq 0\f$.
  vpFeatureQuaternion &buildFrom(double q0, double q1, double q2, double q3);

  //! True if \e other is a vpFeatureQuaternion (or derived) of the same rotation type.
  bool hasSameTypeAs(const vpBasicFeatureSecondOrder &other) const override;
  //! A new feature of the same type and rotation type, at the identity (as vpBasicFeature::duplicate()).
  vpFeatureQuaternion *duplicate() const override;
  //! Three components, at the identity.
  void init() override;
  //! Prints the selected components on std::cout.
  void print(unsigned int select = FEATURE_ALL) const override;

  //! Scalar part \f$q_0 \geq 0\f$ of the represented quaternion.
  double get_q0() const { return q0; }
  //! Vector part \f$q_1\f$, the first component of \e s.
  double get_q1() const { return s[0]; }
  //! Vector part \f$q_2\f$.
  double get_q2() const { return s[1]; }
  //! Vector part \f$q_3\f$.
  double get_q3() const { return s[2]; }
  //! The rotation the feature represents.
  vpFeatureQuaternionRotationRepresentationType getFeatureQuaternionType() const { return rotation; }
  //! Changes the rotation the feature represents (vpException::badValue, the feature unchanged, if \e r is neither
  //! cdRc nor cRcd); rebuild it afterwards.
  void setFeatureQuaternionType(vpFeatureQuaternionRotationRepresentationType r);

  //! Selector of \f$q_1\f$ for vpServo::addFeature() and interaction().
  static unsigned int selectQ1() { return FEATURE_LINE[0]; }
  //! Selector of \f$q_2\f$.
  static unsigned int selectQ2() { return FEATURE_LINE[1]; }
  //! Selector of \f$q_3\f$.
  static unsigned int selectQ3() { return FEATURE_LINE[2]; }

protected:
  void computeAngular(const Eigen::Vector3d &w, const Eigen::Vector3d &w_cd, Eigen::Matrix3d &Lw,
                      Eigen::Matrix3d &Lw_dot, Eigen::Matrix3d &Lw_cd, Eigen::Matrix3d &Lw_cd_dot) const override;
  //! Stores the quaternion of the represented rotation, its scalar part made non-negative, once validated.
  void setFromQuaternion(double w, double x, double y, double z) override;

private:
  vpFeatureQuaternionRotationRepresentationType rotation;
  double q0;
};

#endif
