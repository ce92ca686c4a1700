// SPDX-License-Identifier: GPL-3.0-or-later
/*!
  \file vpFeatureRotationSecondOrder.h
  \brief Base class of the orientation features: three components of the rotation between the current and the
  desired camera frames.
*/
#ifndef vpFeatureRotationSecondOrder_h
#define vpFeatureRotationSecondOrder_h

#include <Eigen/Core>

#include <visp3/core/vpHomogeneousMatrix.h>
#include <visp3/core/vpQuaternionVector.h>
#include <visp3/core/vpRotationMatrix.h>
#include <visp3/sovs/vpBasicFeatureSecondOrder.h>

/*!
  \class vpFeatureRotationSecondOrder
  \ingroup group_sovs_features

  \brief What the orientation features vpFeatureQuaternion and vpFeatureThetaUSecondOrder share: three components
  \f${\bf s}\f$ of the rotation \f${^{c^*}}{\bf R}_c\f$ (or of its inverse) that only rotations change.

  A rotation does not depend on where the camera origin is, so the linear blocks of all four matrices are zero:
  \f[ {\bf L}_s = \begin{bmatrix} {\bf 0}_3 & {\bf L}_\omega \end{bmatrix}, \quad
      \dot{\bf L}_s = \begin{bmatrix} {\bf 0}_3 & \dot{\bf L}_\omega \end{bmatrix}, \quad
      {\bf L}_{s,c^*} = \begin{bmatrix} {\bf 0}_3 & {\bf L}_{\omega^*} \end{bmatrix}, \quad
      \dot{\bf L}_{s,c^*} = \begin{bmatrix} {\bf 0}_3 & \dot{\bf L}_{\omega^*} \end{bmatrix}. \f]
  A derived class gives the angular blocks (computeAngular()) for the angular velocities \f$\omega\f$ of the camera
  and \f$\omega^*\f$ of \f$c^*\f$; this class writes the selected rows. Both frames enter the relative rotation, so
  dependsOnDesiredFrame() is true, and the desired value is the identity.

  A derived class is also built from a rotation matrix through its unit quaternion, computed by Shepperd's method
  (division by the largest of the four candidates, accurate at any angle, the half turn included): setFromRotation()
  validates the matrix, then hands the quaternion to the derived class's setFromQuaternion(). The derived classes
  take their buildFrom() from a rotation matrix, a pose and a unit quaternion from vpFeatureRotationBuilder.
*/
class VISP_EXPORT vpFeatureRotationSecondOrder : public vpBasicFeatureSecondOrder
{
public:
  void computeInteraction(const Twist &v, unsigned int select, InteractionBlock L,
                          InteractionBlock L_dot) const override;
  void computeInteractionWithDesiredMotion(const Twist &v, const Twist &v_cd, unsigned int select, InteractionBlock L,
                                           InteractionBlock L_dot, InteractionBlock L_cd,
                                           InteractionBlock L_cd_dot) const override;
  //! Both frames enter the relative rotation: true.
  bool dependsOnDesiredFrame() const override { return true; }

protected:
  //! \param build_name_ [in] : "Class::buildFrom" of the derived class, which the messages of setFromRotation() name.
  explicit vpFeatureRotationSecondOrder(const char *build_name_) : build_name(build_name_) {}

  /*!
    The angular blocks of \f${\bf L}_s\f$, \f$\dot{\bf L}_s\f$, \f${\bf L}_{s,c^*}\f$ and \f$\dot{\bf L}_{s,c^*}\f$
    for all three components.
    \param w [in] : Angular velocity of the camera, in the camera frame (rad/s).
    \param w_cd [in] : Angular velocity of \f$c^*\f$, in \f$c^*\f$ (rad/s).
    \param Lw, Lw_dot, Lw_cd, Lw_cd_dot [out] : The four 3x3 blocks.
  */
  virtual void computeAngular(const Eigen::Vector3d &w, const Eigen::Vector3d &w_cd, Eigen::Matrix3d &Lw,
                              Eigen::Matrix3d &Lw_dot, Eigen::Matrix3d &Lw_cd, Eigen::Matrix3d &Lw_cd_dot) const = 0;
  /*!
    Sets the feature from the quaternion \f$(w, x, y, z)\f$ of the represented rotation; throws vpException::badValue
    naming the class's buildFrom() unless it is a finite unit quaternion.
  */
  virtual void setFromQuaternion(double w, double x, double y, double z) = 0;
  //! setFromQuaternion() with the unit quaternion of \e R; vpException::badValue naming the derived class's
  //! buildFrom() unless \e R is a finite rotation.
  void setFromRotation(const vpRotationMatrix &R);
  //! setFromRotation() with the rotation part of \e M.
  void setFromRotation(const vpHomogeneousMatrix &M);

private:
  const char *build_name;
};

/*!
  \class vpFeatureRotationBuilder
  \ingroup group_sovs_features

  \brief The buildFrom() of the orientation features from a rotation matrix, a pose and a unit quaternion, declared
  once for vpFeatureQuaternion and vpFeatureThetaUSecondOrder.

  Each goes through vpFeatureRotationSecondOrder::setFromRotation() or straight to the derived class's
  setFromQuaternion(), which validates the quaternion and keeps its own representative of the rotation (\f$q_0 \geq
  0\f$, \f$\theta \leq \pi\f$), and returns the feature as its own class, so that calls chain as on ViSP's features.
  A derived class that adds buildFrom() overloads brings these back into scope with a using-declaration.

  \tparam Derived The feature class that derives from this one.
*/
template <typename Derived> class vpFeatureRotationBuilder : public vpFeatureRotationSecondOrder
{
public:
  //! From the rotation matrix of the feature's type (\f${^{c^*}}{\bf R}_c\f$ or \f${^{c}}{\bf R}_{c^*}\f$);
  //! vpException::badValue, the feature unchanged, unless it is a finite rotation.
  Derived &buildFrom(const vpRotationMatrix &R)
  {
    setFromRotation(R);
    return static_cast<Derived &>(*this);
  }
  //! From the rotation part of \e M (\f${^{c^*}}{\bf M}_c\f$ or \f${^{c}}{\bf M}_{c^*}\f$), as buildFrom(const
  //! vpRotationMatrix &).
  Derived &buildFrom(const vpHomogeneousMatrix &M)
  {
    setFromRotation(M);
    return static_cast<Derived &>(*this);
  }
  //! From a unit quaternion (vpException::badValue, the feature unchanged, otherwise).
  Derived &buildFrom(const vpQuaternionVector &q)
  {
    setFromQuaternion(q.w(), q.x(), q.y(), q.z());
    return static_cast<Derived &>(*this);
  }

protected:
  //! \param build_name_ [in] : "Class::buildFrom" of \e Derived.
  explicit vpFeatureRotationBuilder(const char *build_name_) : vpFeatureRotationSecondOrder(build_name_) {}
};

#endif
