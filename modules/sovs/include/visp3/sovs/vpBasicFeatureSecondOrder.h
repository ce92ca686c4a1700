/*!
  \file vpBasicFeatureSecondOrder.h
  \brief Base class of the visual features that also give the time derivative of their interaction matrix.
*/
#ifndef vpBasicFeatureSecondOrder_h
#define vpBasicFeatureSecondOrder_h

#include <Eigen/Core>

#include <visp3/core/vpColVector.h>
#include <visp3/core/vpMatrix.h>
#include <visp3/visual_features/vpBasicFeature.h>

/*!
  \class vpBasicFeatureSecondOrder
  \ingroup group_sovs_features

  \brief A vpBasicFeature that also knows \f$\dot{\bf L}_s\f$, the time derivative of its interaction matrix.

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

  Derived classes implement computeInteraction(), the allocation-free kernel that vpServoSecondOrder calls on its hot
  path; interaction() and interactionDerivative() are thin allocating wrappers around it.
*/
class VISP_EXPORT vpBasicFeatureSecondOrder : public vpBasicFeature
{
public:
  //! Camera twist \f$(v, \omega)\f$ in the camera frame, in m/s and rad/s.
  typedef Eigen::Matrix<double, 6, 1> Twist;
  //! Rows of an interaction matrix (6 columns) written in place by computeInteraction().
  typedef Eigen::Ref<Eigen::Matrix<double, Eigen::Dynamic, 6>, 0, Eigen::OuterStride<>> InteractionBlock;

  vpBasicFeatureSecondOrder();
  virtual ~vpBasicFeatureSecondOrder() = default;

  vpMatrix interaction(unsigned int select = FEATURE_ALL) override;
  vpMatrix interactionDerivative(const vpColVector &v, unsigned int select = FEATURE_ALL);

  /*!
    Writes the selected rows of \f${\bf L}_s\f$ into \e L and of \f$\dot{\bf L}_s\f$ into \e L_dot, for the camera
    moving with twist \e v. Both blocks must have getDimension(select) rows. Does not allocate.

    \param v [in] : Camera twist in the camera frame (m/s, rad/s).
    \param select [in] : Selection of the feature components, as for interaction().
    \param L [out] : Interaction matrix rows.
    \param L_dot [out] : Time derivative of the interaction matrix rows (1/s times the units of L).
  */
  virtual void computeInteraction(const Twist &v, unsigned int select, InteractionBlock L,
                                  InteractionBlock L_dot) const = 0;

  /*!
    Writes the selected components of \f${\bf s}\f$ into \e values (getDimension(select) entries). Does not allocate.
  */
  void selectedValues(unsigned int select, double *values) const;

  //! True once buildFrom() or a setter has given every component a value.
  bool isInitialized() const;

protected:
  //! Throws vpFeatureException::notInitializedError naming the feature if a component was never set.
  void checkInitialized(const char *feature_name) const;
  //! Converts a vpColVector twist, throwing vpFeatureException::sizeMismatchError or badInitializationError.
  static Twist toTwist(const vpColVector &v);
};

#endif
