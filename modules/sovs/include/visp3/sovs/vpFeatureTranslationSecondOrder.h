/*!
  \file vpFeatureTranslationSecondOrder.h
  \brief 3D translation feature with its interaction matrix and its time derivative.
*/
#ifndef vpFeatureTranslationSecondOrder_h
#define vpFeatureTranslationSecondOrder_h

#include <visp3/core/vpHomogeneousMatrix.h>
#include <visp3/core/vpTranslationVector.h>
#include <visp3/sovs/vpBasicFeatureSecondOrder.h>

/*!
  \class vpFeatureTranslationSecondOrder
  \ingroup group_sovs_features

  \brief The translation part of PBVS, with the same three types as ViSP's vpFeatureTranslation, plus
  \f$\dot{\bf L}\f$.

  - cdMc: \f${\bf s} = {^{c^*}}{\bf t}_c\f$, the position of the current camera in the desired camera frame. As the
    desired frame is fixed, \f$\dot{\bf s} = {^{c^*}}{\bf R}_c\, v\f$: the top row of (13),
    \f[ {\bf L} = \begin{bmatrix} {^{c^*}}{\bf R}_c & {\bf 0}_3 \end{bmatrix}, \qquad
        \dot{\bf L} = \begin{bmatrix} {^{c^*}}{\bf R}_c [\omega]_\times & {\bf 0}_3 \end{bmatrix}, \f]
    using \f${^{c^*}}\dot{\bf R}_c = {^{c^*}}{\bf R}_c [\omega]_\times\f$. With the quaternion feature this is the
    paper's \f${\bf L}_s^1\f$; the camera origin then moves on a straight line.
  - cMo: \f${\bf s} = {^{c}}{\bf t}_o\f$, the object origin in the camera frame. A point fixed in the scene moves in
    the camera frame as \f$\dot{\bf s} = -v - \omega \times {\bf s}\f$, which gives (15):
    \f[ {\bf L} = \begin{bmatrix} -{\bf I}_3 & [{\bf s}]_\times \end{bmatrix}, \qquad
        \dot{\bf L} = \begin{bmatrix} {\bf 0}_3 & [\dot{\bf s}]_\times \end{bmatrix}. \f]
    With the quaternion feature this is the paper's \f${\bf L}_s^2\f$ (where the desired feature is
    \f${^{c^*}}{\bf t}_o\f$).
  - cMcd: \f${\bf s} = {^{c}}{\bf t}_{c^*}\f$, the desired camera origin in the current frame: also a fixed point,
    so \f${\bf L}\f$ and \f$\dot{\bf L}\f$ take the form of cMo.

  buildFrom() takes \f${^{c^*}}{\bf M}_c\f$ for cdMc, \f${^{c}}{\bf M}_{c^*}\f$ for cMcd and \f${^{c}}{\bf M}_o\f$ for
  cMo, as vpFeatureTranslation does.

  \code
#include <visp3/sovs/vpFeatureTranslationSecondOrder.h>

int main()
{
  vpHomogeneousMatrix cMo(0.05, -0.02, 0.8, 0.1, 0.2, -0.3);
  vpFeatureTranslationSecondOrder t(vpFeatureTranslationSecondOrder::cMo);
  t.buildFrom(cMo);
  vpColVector v(6, 0.);
  v[2] = 0.05; // move forward at 5 cm/s
  v[5] = 0.2;  // rotate about the optical axis at 0.2 rad/s
  std::cout << t.interaction() << "\n" << t.interactionDerivative(v) << std::endl;
}
  \endcode
*/
class VISP_EXPORT vpFeatureTranslationSecondOrder : public vpBasicFeatureSecondOrder
{
public:
  //! Which translation the feature holds; the names are those of vpFeatureTranslation.
  typedef enum {
    cdMc, //!< \f${^{c^*}}{\bf t}_c\f$, from \f${^{c^*}}{\bf M}_c\f$.
    cMcd, //!< \f${^{c}}{\bf t}_{c^*}\f$, from \f${^{c}}{\bf M}_{c^*}\f$.
    cMo   //!< \f${^{c}}{\bf t}_o\f$, from \f${^{c}}{\bf M}_o\f$.
  } vpFeatureTranslationRepresentationType;

  vpFeatureTranslationSecondOrder();
  explicit vpFeatureTranslationSecondOrder(vpFeatureTranslationRepresentationType r);

  vpFeatureTranslationSecondOrder &buildFrom(const vpHomogeneousMatrix &M);
  vpFeatureTranslationSecondOrder &buildFrom(const vpTranslationVector &t, const vpRotationMatrix &R);
  vpFeatureTranslationSecondOrder &buildFrom(double tx, double ty, double tz, const double R[3][3]);

  void computeInteraction(const Twist &v, unsigned int select, InteractionBlock L,
                          InteractionBlock L_dot) const override;

  void display(const vpCameraParameters &cam, const vpImage<unsigned char> &I, const vpColor &color = vpColor::green,
               unsigned int thickness = 1) const override;
  void display(const vpCameraParameters &cam, const vpImage<vpRGBa> &I, const vpColor &color = vpColor::green,
               unsigned int thickness = 1) const override;
  vpFeatureTranslationSecondOrder *duplicate() const override;
  void init() override;
  void print(unsigned int select = FEATURE_ALL) const override;

  /*!
    Sets the translation alone. For cdMc the interaction matrix also needs \f${^{c^*}}{\bf R}_c\f$: use buildFrom().
  */
  vpFeatureTranslationSecondOrder &set_t(double tx, double ty, double tz);
  double get_Tx() const { return s[0]; }
  double get_Ty() const { return s[1]; }
  double get_Tz() const { return s[2]; }
  vpFeatureTranslationRepresentationType getFeatureTranslationType() const { return translation; }
  void setFeatureTranslationType(vpFeatureTranslationRepresentationType r);

  static unsigned int selectTx();
  static unsigned int selectTy();
  static unsigned int selectTz();

private:
  vpFeatureTranslationRepresentationType translation;
  double cdRc[3][3]; // Needed by cdMc only.
};

#endif
