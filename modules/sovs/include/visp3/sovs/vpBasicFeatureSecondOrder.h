// SPDX-License-Identifier: GPL-3.0-or-later
/*!
  \file vpBasicFeatureSecondOrder.h
  \brief Base class of the visual features that also give the time derivative of their interaction matrix.
*/
#ifndef vpBasicFeatureSecondOrder_h
#define vpBasicFeatureSecondOrder_h

#include <vector>

#include <Eigen/Core>

#include <visp3/core/vpColVector.h>
#include <visp3/core/vpMatrix.h>
#include <visp3/visual_features/vpBasicFeature.h>

class vpServoSecondOrder;

/*!
  \class vpBasicFeatureSecondOrder
  \ingroup group_sovs_features

  \brief A vpBasicFeature that also knows \f$\dot{\bf L}_s\f$, the time derivative of its interaction matrix, and how
  it changes when the desired camera frame \f$c^*\f$ moves.

  First-order visual servoing only needs the interaction matrix of (2) in the paper,
  \f[ \dot{\bf s} = {\bf L}_s {\bf v}, \f]
  where \f${\bf v} = (v, \omega)\f$ is the camera twist expressed in the camera frame. Differentiating once more gives
  the second-order model (16):
  \f[ \ddot{\bf s} = {\bf L}_s \left({\bf a} + \begin{bmatrix} v \times \omega \\ 0 \end{bmatrix}\right)
      + \dot{\bf L}_s {\bf v}, \f]
  where \f${\bf a}\f$ is the classical camera acceleration (the acceleration of the camera origin and the angular
  acceleration, both in the camera frame), so that \f$\dot{\bf v} = {\bf a} + [v \times \omega;\ 0]\f$.
  \f$\dot{\bf L}_s\f$ depends on the current features and on \f$\dot{\bf s} = {\bf L}_s {\bf v}\f$ (17); this class
  adds interactionDerivative() for it. Because it is still a vpBasicFeature, ViSP's own vpServo runs first-order
  servoing with any derived feature unchanged.

  \b A \b moving \b desired \b frame. (2) assumes that only the camera moves. When the desired camera frame
  \f$c^*\f$ moves too, with the twist \f${\bf v}^* = (v^*, \omega^*)\f$ expressed in \f$c^*\f$ and the classical
  acceleration \f${\bf a}^*\f$, there are two kinds of features:
  - features \b relative \b to \f$c^*\f$ (dependsOnDesiredFrame() is true: vpFeatureTranslationSecondOrder::cdMc and
    cMcd, both vpFeatureQuaternion types) measure the camera in the desired frame, so both motions change them:
    \f[ \dot{\bf s} = {\bf L}_s {\bf v} + {\bf L}_{s,c^*} {\bf v}^*, \qquad
        \ddot{\bf s} = {\bf L}_s \dot{\bf v} + \dot{\bf L}_s {\bf v} + {\bf L}_{s,c^*} \dot{\bf v}^*
                     + \dot{\bf L}_{s,c^*} {\bf v}^*, \f]
    with \f$\dot{\bf v}^* = {\bf a}^* + [v^* \times \omega^*;\ 0]\f$ and both derivatives taken with both frames
    moving. Their desired value \f${\bf s}^*\f$ is a constant (0, the camera on \f$c^*\f$): the motion of \f$c^*\f$
    moves \f${\bf s}\f$, not \f${\bf s}^*\f$.
  - features \b of \b the \b scene (the default: vpFeatureTranslationSecondOrder::cMo, vpFeaturePointSecondOrder)
    describe the object seen from the camera and do not depend on \f$c^*\f$: \f${\bf L}_{s,c^*} = 0\f$. Their
    desired value is the same quantity seen from \f$c^*\f$ (\f${^{c^*}}{\bf t}_o\f$, the point's projection in
    \f$c^*\f$), so it moves with \f$c^*\f$ by its own interaction matrix, \f$\dot{\bf s}^* = {\bf L}_{s^*}{\bf v}^*\f$
    and \f$\ddot{\bf s}^* = {\bf L}_{s^*}\dot{\bf v}^* + \dot{\bf L}_{s^*}{\bf v}^*\f$.

  vpServoSecondOrder::setDesiredCameraMotion() uses these terms for \f$\dot{\bf e}\f$ and the feed-forward of (20).

  Derived classes implement computeInteraction(), the allocation-free kernel that vpServoSecondOrder calls on its hot
  path, and, if they depend on \f$c^*\f$, computeInteractionWithDesiredMotion() and dependsOnDesiredFrame();
  interaction(), interactionDerivative() and interactionDesiredFrame() are thin allocating wrappers around them.

  \b Lifetime. vpServoSecondOrder keeps the features it is given by reference. A feature tells the tasks that use it
  when it is destroyed, so that their next computeControlLaw() throws instead of reading freed memory; a feature
  destroyed after the last use of its task is fine.
*/
class VISP_EXPORT vpBasicFeatureSecondOrder : public vpBasicFeature
{
public:
  //! Camera twist \f$(v, \omega)\f$ in the camera frame, in m/s and rad/s.
  typedef Eigen::Matrix<double, 6, 1> Twist;
  //! Rows of an interaction matrix (6 columns) written in place by computeInteraction().
  typedef Eigen::Ref<Eigen::Matrix<double, Eigen::Dynamic, 6>, 0, Eigen::OuterStride<>> InteractionBlock;

  vpBasicFeatureSecondOrder();
  //! Copies the feature's values; the copy is used by no task.
  vpBasicFeatureSecondOrder(const vpBasicFeatureSecondOrder &f);
  //! Copies the feature's values; the tasks that use this feature keep using it.
  vpBasicFeatureSecondOrder &operator=(const vpBasicFeatureSecondOrder &f);
  //! Tells the vpServoSecondOrder tasks that still use the feature that it is gone.
  virtual ~vpBasicFeatureSecondOrder();

  //! Interaction matrix \f${\bf L}_s\f$ of the selected components, as vpBasicFeature::interaction() gives it to
  //! vpServo.
  vpMatrix interaction(unsigned int select = FEATURE_ALL) override;
  //! \f$\dot{\bf L}_s\f$ for the camera twist \e v (m/s, rad/s), the desired frame at rest.
  vpMatrix interactionDerivative(const vpColVector &v, unsigned int select = FEATURE_ALL);
  //! \f$\dot{\bf L}_s\f$ for the camera twist \e v and the desired frame's twist \e v_cd (in \f$c^*\f$).
  vpMatrix interactionDerivative(const vpColVector &v, const vpColVector &v_cd, unsigned int select = FEATURE_ALL);
  //! \f${\bf L}_{s,c^*}\f$, the interaction matrix with respect to the desired frame's twist (zero for a scene
  //! feature).
  vpMatrix interactionDesiredFrame(unsigned int select = FEATURE_ALL);
  //! \f$\dot{\bf L}_{s,c^*}\f$ for the camera twist \e v and the desired frame's twist \e v_cd.
  vpMatrix interactionDesiredFrameDerivative(const vpColVector &v, const vpColVector &v_cd,
                                             unsigned int select = FEATURE_ALL);

  /*!
    Writes the selected rows of \f${\bf L}_s\f$ into \e L and of \f$\dot{\bf L}_s\f$ into \e L_dot, for the camera
    moving with twist \e v and the desired frame at rest. Both blocks must have getDimension(select) rows. Does not
    allocate; throws vpException::notInitialized if the feature was never built and vpException::fatalError if a
    result is not finite.

    \param v [in] : Camera twist in the camera frame (m/s, rad/s).
    \param select [in] : Selection of the feature components, as for interaction().
    \param L [out] : Interaction matrix rows.
    \param L_dot [out] : Time derivative of the interaction matrix rows (1/s times the units of L).
  */
  virtual void computeInteraction(const Twist &v, unsigned int select, InteractionBlock L,
                                  InteractionBlock L_dot) const = 0;

  /*!
    The kernel of computeInteraction() when the desired frame \f$c^*\f$ moves as well. The default, right for a
    feature of the scene, is computeInteraction(v, ...) with \f${\bf L}_{s,c^*} = \dot{\bf L}_{s,c^*} = 0\f$.

    \param v [in] : Camera twist in the camera frame (m/s, rad/s).
    \param v_cd [in] : Twist of the desired camera frame, expressed in it (m/s, rad/s).
    \param select [in] : Selection of the feature components.
    \param L [out] : \f${\bf L}_s\f$ rows.
    \param L_dot [out] : \f$\dot{\bf L}_s\f$ rows, with both frames moving.
    \param L_cd [out] : \f${\bf L}_{s,c^*}\f$ rows.
    \param L_cd_dot [out] : \f$\dot{\bf L}_{s,c^*}\f$ rows, with both frames moving.
  */
  virtual void computeInteractionWithDesiredMotion(const Twist &v, const Twist &v_cd, unsigned int select,
                                                   InteractionBlock L, InteractionBlock L_dot, InteractionBlock L_cd,
                                                   InteractionBlock L_cd_dot) const;

  //! True if the feature measures the camera relative to \f$c^*\f$ (see the class documentation); false by default.
  virtual bool dependsOnDesiredFrame() const { return false; }

  /*!
    True if \e other can stand for the desired value of this feature: the same kind of feature with the same
    representation. The default compares the dynamic types; the sovs features also accept derived classes and compare
    their representation (a cdMc translation is not the desired value of a cMo one).
  */
  virtual bool hasSameTypeAs(const vpBasicFeatureSecondOrder &other) const;

  /*!
    Writes the selected components of \f${\bf s}\f$ into \e values (getDimension(select) entries). Does not allocate.
  */
  void selectedValues(unsigned int select, double *values) const;

  //! True once buildFrom() or a setter has given every component a value.
  bool isInitialized() const;

  //! Draws nothing: a feature of a 3D pose has no image. vpFeaturePointSecondOrder draws its point.
  void display(const vpCameraParameters &cam, const vpImage<unsigned char> &I, const vpColor &color = vpColor::green,
               unsigned int thickness = 1) const override;
  //! Draws nothing: a feature of a 3D pose has no image. vpFeaturePointSecondOrder draws its point.
  void display(const vpCameraParameters &cam, const vpImage<vpRGBa> &I, const vpColor &color = vpColor::green,
               unsigned int thickness = 1) const override;

protected:
  //! A full interaction matrix (all components, 6 columns) read in place by selectRows().
  typedef Eigen::Ref<const Eigen::Matrix<double, Eigen::Dynamic, 6>> ConstInteractionBlock;

  //! Throws vpException::notInitialized naming \e where (class::method) if a component was never set.
  void checkInitialized(const char *where) const;
  //! Converts a vpColVector twist, throwing vpException::dimensionError or badValue naming \e where and \e name.
  static Twist toTwist(const vpColVector &v, const char *where, const char *name);
  /*!
    The init() of a feature: \e dim components and \e parameters flags (a point's depth is a parameter, not a
    component), the components zero and no flag set.
  */
  void resetComponents(unsigned int dim, unsigned int parameters);
  /*!
    Copies the rows of \e full (one per component) that \e select keeps into \e rows, in order.
    \param full [in] : Matrix of all the components.
    \param select [in] : Selection of the components, as for interaction().
    \param rows [out] : getDimension(select) rows.
  */
  void selectRows(const ConstInteractionBlock &full, unsigned int select, InteractionBlock rows) const;
  //! True if \e select keeps every component of the feature.
  bool keepsAll(unsigned int select) const;
  //! The end of print(): "  name = value" for each selected component, \e names[i] naming component i, then a
  //! new line, on std::cout.
  void printSelected(unsigned int select, const char *const names[]) const;

private:
  friend class vpServoSecondOrder;
  // The tasks that hold this feature, told on destruction.
  std::vector<vpServoSecondOrder *> tasks;
};

#endif
