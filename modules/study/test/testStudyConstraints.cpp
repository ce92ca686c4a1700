// SPDX-License-Identifier: GPL-3.0-or-later
// The study's limits modes: the image margin of a scene against its closed form (a marker square to the camera, in
// front of it, beside it and behind it), which runs get the visibility rows, and the runs of the report's comparison
// (which runs, under which options, into which folder, and which the study's own runs stand for).
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include <visp3/study/constraints.h>
#include <visp3/study/output.h>

using namespace sovs::study;

namespace
{
// A scene whose marker of side \e side faces the camera at bMc = identity, its centre at (x, y, z) in the camera frame.
Scene facing(double side, double x, double y, double z)
{
  Scene s = makeScene("fixed-L1");
  s.marker_side = side;
  s.bMo = vpHomogeneousMatrix(x, y, z, 0., 0., 0.);
  return s;
}

RunSpec spec(const char *scenario, Controller c, Feature f, EDot e)
{
  RunSpec r;
  r.scenario = scenario;
  r.controller = c;
  r.feature = f;
  r.edot = e;
  return r;
}
} // namespace

TEST(StudyConstraints, ImageMarginClosedForm)
{
  const vpCameraParameters cam = visibilityCamera();
  const double side = 0.1, z = 0.5, half_px = cam.get_px() * side / 2. / z, half_py = cam.get_py() * side / 2. / z;
  // Centred on the optical axis: the corners at u0 +- px s / 2z, v0 +- py s / 2z.
  const double expected = std::min({cam.get_u0() - half_px, image_width - 1. - cam.get_u0() - half_px,
                                    cam.get_v0() - half_py, image_height - 1. - cam.get_v0() - half_py});
  EXPECT_NEAR(imageMargin(facing(side, 0., 0., z), vpHomogeneousMatrix()), expected, 1e-9);
  // Moved 0.3 m to the left: the left corners are outside, the margin negative, u0 - px (0.3 + s/2) / z.
  EXPECT_NEAR(imageMargin(facing(side, -0.3, 0., z), vpHomogeneousMatrix()),
              cam.get_u0() - cam.get_px() * (0.3 + side / 2.) / z, 1e-9);
  // Behind the camera: no image.
  EXPECT_EQ(imageMargin(facing(side, 0., 0., -z), vpHomogeneousMatrix()), -std::numeric_limits<double>::infinity());
}

TEST(StudyConstraints, WhichRunsGetTheVisibilityRows)
{
  Options o;
  const RunSpec ibvs = spec("fixed-ibvs", Controller::SO, Feature::G1, EDot::Lv),
                real = spec("real-L1", Controller::FO, Feature::L1, EDot::None),
                pbvs = spec("fixed-L1", Controller::SO, Feature::L1, EDot::Lv);
  EXPECT_FALSE(hasVisibility(ibvs, o)); // none
  o.limits_mode = "qp";
  EXPECT_TRUE(hasVisibility(ibvs, o));
  EXPECT_TRUE(hasVisibility(real, o));
  EXPECT_FALSE(hasVisibility(pbvs, o));
  o.visibility_margin_given = true;
  EXPECT_TRUE(hasVisibility(pbvs, o));
}

TEST(StudyConstraints, ComparisonPlan)
{
  Plan study;
  study.runs = planRuns({"fixed-L1", "fixed-ibvs", "real-L2"}, {Controller::FO, Controller::SO},
                        {Feature::L1, Feature::L2, Feature::G1}, {EDot::Lv, EDot::Fd}, {false}, {1}, 1.);
  Options o;
  o.out_dir = "out";
  o.limits_mode = "qp";
  study.options.assign(study.runs.size(), o);
  // Under qp the study's IBVS runs stand for themselves; its section IV SO runs are at the default kd, so both modes
  // make them at kd = 0.5; FO and the section III PBVS runs are not compared.
  const Plan qp = limitsComparisonPlan(study, "qp"), none = limitsComparisonPlan(study, "none");
  ASSERT_EQ(qp.runs.size(), 2u);
  for (size_t i = 0; i < qp.runs.size(); ++i) {
    EXPECT_EQ(qp.runs[i].scenario, "real-L2");
    EXPECT_EQ(qp.runs[i].controller, Controller::SO);
    EXPECT_EQ(qp.options[i].real_so_kd, 0.5);
    EXPECT_EQ(qp.options[i].limits_mode, "qp");
    EXPECT_EQ(qp.options[i].out_dir, "out/limits-qp");
    EXPECT_FALSE(qp.options[i].plots);
  }
  ASSERT_EQ(none.runs.size(), 3u); // G1 and the two section IV SO runs
  EXPECT_EQ(none.runs[0].scenario, "fixed-ibvs");
  EXPECT_EQ(none.options[0].real_so_kd, o.real_so_kd); // section III keeps its options but the mode
  for (size_t i = 0; i < none.runs.size(); ++i) {
    EXPECT_EQ(none.options[i].limits_mode, "none");
    EXPECT_EQ(none.options[i].out_dir, limitsComparisonFolder("out", "none"));
  }
  // At kd = 0.5 the study's own section IV runs stand for themselves too.
  for (Options &x : study.options)
    x.real_so_kd = 0.5;
  EXPECT_TRUE(limitsComparisonPlan(study, "qp").runs.empty());
  EXPECT_EQ(limitsComparisonPlan(study, "none").runs.size(), 3u);
}

TEST(StudyConstraints, ConstraintsRow)
{
  RunResult r;
  r.spec = spec("fixed-ibvs", Controller::SO, Feature::G1, EDot::Lv);
  r.metrics.active_steps = 300;
  r.metrics.relaxed_steps = 2;
  r.metrics.fallback_steps = 1;
  r.metrics.start_image_margin_px = -80.685;
  r.metrics.min_image_margin_px = -80.685;
  r.metrics.final_image_margin_px = 50.9744;
  Options o;
  o.limits_mode = "qp";
  EXPECT_EQ(constraintsHeader(), "run,limits_mode,active_steps,relaxed_steps,fallback_steps,start_image_margin_px,"
                                 "min_image_margin_px,final_image_margin_px");
  EXPECT_EQ(constraintsRow(r, o), "fixed-ibvs_SO_G1_Lv_noise0_seed1,qp,300,2,1,-80.685,-80.685,50.9744");
}
