// SPDX-License-Identifier: GPL-3.0-or-later
/*!
  \file vpFeaturePointSecondOrder.h
  \brief Normalized image point with its interaction matrix and its time derivative (SO-IBVS).
*/
#ifndef vpFeaturePointSecondOrder_h
#define vpFeaturePointSecondOrder_h

#include <visp3/sovs/vpBasicFeatureSecondOrder.h>

/*!
  \class vpFeaturePointSecondOrder
  \ingroup group_sovs_features

  \brief A normalized image point \f${\bf s} = (x, y)\f$ of a scene point at depth \f$Z\f$ in the camera frame, as in
  the paper's SO-IBVS (section III-A-2).

  The interaction matrix is (29):
  \f[ {\bf L} = \begin{bmatrix} -1/Z & 0 & x/Z & xy & -(1+x^2) & y \\
                                0 & -1/Z & y/Z & 1+y^2 & -xy & -x \end{bmatrix}. \f]
  Its derivative follows by the chain rule from \f$(\dot x, \dot y) = {\bf L}{\bf v}\f$ and the depth rate of a point
  fixed in the scene, \f$\dot Z = -v_z - \omega_x\, y Z + \omega_y\, x Z\f$; with \f$\rho = 1/Z\f$,
  \f$\dot\rho = -\dot Z / Z^2\f$:
  \f[ \dot{\bf L} = \begin{bmatrix} -\dot\rho & 0 & \dot x\rho + x\dot\rho & \dot x y + x \dot y & -2x\dot x & \dot y \\
                      0 & -\dot\rho & \dot y\rho + y\dot\rho & 2y\dot y & -\dot x y - x\dot y & -\dot x \end{bmatrix}.
\f]

  \b Moving \b desired \b frame (see vpBasicFeatureSecondOrder). The point is a feature of the scene: it does not
  depend on \f$c^*\f$ (\f${\bf L}_{s,c^*} = 0\f$). Its desired value \f$(x^*, y^*)\f$ is the projection of the same
  point in \f$c^*\f$, at the depth \f$Z^*\f$ there, and moves with \f$c^*\f$ by (29) evaluated at
  \f$(x^*, y^*, Z^*)\f$ with the twist of \f$c^*\f$.

  An \f$x\f$ or a \f$1/Z\f$ so large that \f${\bf L}\f$ or \f$\dot{\bf L}\f$ overflows (\f$x = 10^{300}\f$,
  \f$Z = 10^{-300}\f$ m) makes computeInteraction() throw vpException::fatalError.

  \code
#include <visp3/sovs/vpFeaturePointSecondOrder.h>

int main()
{
  vpFeaturePointSecondOrder p;
  p.buildFrom(0.1, -0.05, 1.2); // x, y (normalized), Z (m)
  vpColVector v(6, 0.);
  v[0] = 0.02;
  std::cout << p.interaction() << "\n" << p.interactionDerivative(v) << std::endl;
}
  \endcode
*/
class VISP_EXPORT vpFeaturePointSecondOrder : public vpBasicFeatureSecondOrder
{
public:
  //! A point at the origin of the image plane, at depth 1 m.
  vpFeaturePointSecondOrder();

  //! From the normalised image coordinates \e x, \e y and the depth \e Z (m, > 0).
  vpFeaturePointSecondOrder &buildFrom(double x, double y, double Z);

  void computeInteraction(const Twist &v, unsigned int select, InteractionBlock L,
                          InteractionBlock L_dot) const override;
  //! True if \e other is a vpFeaturePointSecondOrder (or derived).
  bool hasSameTypeAs(const vpBasicFeatureSecondOrder &other) const override;

  //! Draws the point as a cross in the image, with the intrinsics \e cam.
  void display(const vpCameraParameters &cam, const vpImage<unsigned char> &I, const vpColor &color = vpColor::green,
               unsigned int thickness = 1) const override;
  //! Draws the point as a cross in the image, with the intrinsics \e cam.
  void display(const vpCameraParameters &cam, const vpImage<vpRGBa> &I, const vpColor &color = vpColor::green,
               unsigned int thickness = 1) const override;
  //! A new point feature (as vpBasicFeature::duplicate()).
  vpFeaturePointSecondOrder *duplicate() const override;
  //! Two components, the point at the origin at depth 1 m.
  void init() override;
  //! Prints the selected components on std::cout.
  void print(unsigned int select = FEATURE_ALL) const override;

  //! Normalised image coordinate x.
  double get_x() const { return s[0]; }
  //! Normalised image coordinate y.
  double get_y() const { return s[1]; }
  //! Depth of the point in the camera frame (m).
  double get_Z() const { return Z; }
  //! Sets the normalised image coordinate x.
  void set_x(double x);
  //! Sets the normalised image coordinate y.
  void set_y(double y);
  //! Sets the depth (m, > 0).
  void set_Z(double Z);

  //! Selector of x for vpServo::addFeature() and interaction().
  static unsigned int selectX() { return FEATURE_LINE[0]; }
  //! Selector of y.
  static unsigned int selectY() { return FEATURE_LINE[1]; }

private:
  double Z;
};

#endif
