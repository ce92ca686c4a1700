// SPDX-License-Identifier: GPL-3.0-or-later
// The study library (modules/study) as sovs._study: the runs of a selection made from sovs-experiments' own
// arguments (so that every bound and check of the command line applies), one run, its metrics and its time series.
#include <atomic>

#include <visp3/robot_mujoco/vpArmDescription.h>
#include <visp3/study/constraints.h>
#include <visp3/study/options.h>
#include <visp3/study/output.h>
#include <visp3/study/runLog.h>
#include <visp3/study/runs.h>
#include <visp3/study/scheduler.h>
#include <visp3/study/sweep.h>

#include "sovsPython.h"

namespace py = pybind11;
using py::arg;

namespace sovs::python
{
namespace
{
using namespace sovs::study;

std::vector<std::pair<RunSpec, Options>> planFromArguments(const std::vector<std::string> &args)
{
  std::vector<const char *> argv = {"sovs.study.plan"};
  for (const std::string &a : args)
    argv.push_back(a.c_str());
  const CommandLine cl =
      parseCommandLine(static_cast<int>(argv.size()), argv.data(), vpArmDescription::gen3().model_file);
  if (cl.help || cl.list || cl.video || cl.shard_count || !cl.merge_dirs.empty())
    throw vpException(vpException::badValue,
                      "sovs.study.plan: --help, --list, --video, --shard and --merge are of the program, not of a run");
  const Plan p = makePlan(cl);
  std::vector<std::pair<RunSpec, Options>> runs;
  for (size_t i = 0; i < p.runs.size(); ++i)
    runs.emplace_back(p.runs[i], p.options[i]);
  return runs;
}

void bindSpec(py::module_ &s)
{
  py::class_<RunSpec>(s, "RunSpec",
                      "One run of the study: scenario, controller, feature, e-dot estimator, noise, seed.")
      .def_readonly("scenario", &RunSpec::scenario)
      .def_property_readonly("controller", [](const RunSpec &r) { return std::string(name(r.controller)); })
      .def_property_readonly("feature", [](const RunSpec &r) { return std::string(name(r.feature)); })
      .def_property_readonly("edot", [](const RunSpec &r) { return std::string(name(r.edot)); })
      .def_readonly("noise", &RunSpec::noise)
      .def_readonly("seed", &RunSpec::seed)
      .def_readonly("duration", &RunSpec::duration, "s")
      .def_readonly("sweep_name", &RunSpec::sweep_name)
      .def_readonly("sweep_value", &RunSpec::sweep_value)
      .def("id", &RunSpec::id, "The run's name, that of its CSV file.");

  py::class_<Options> o(s, "Options", "The options of a run, as sovs-experiments' command line sets them (read-only).");
#define SOVS_OPTION(field) o.def_readonly(#field, &Options::field)
  SOVS_OPTION(out_dir);
  SOVS_OPTION(model_file);
  SOVS_OPTION(controller_model_file);
  SOVS_OPTION(robot);
  SOVS_OPTION(camera_site);
  SOVS_OPTION(mass_scale);
  SOVS_OPTION(friction_scale);
  SOVS_OPTION(servo_rate);
  SOVS_OPTION(torque_rate);
  SOVS_OPTION(physics_rate);
  SOVS_OPTION(log_rate);
  SOVS_OPTION(fd_dt);
  SOVS_OPTION(sigma_t);
  SOVS_OPTION(sigma_r_deg);
  SOVS_OPTION(sigma_px);
  SOVS_OPTION(noisy_mapping);
  SOVS_OPTION(pose_filter);
  SOVS_OPTION(so_kp);
  SOVS_OPTION(so_kd);
  SOVS_OPTION(fo_kp);
  SOVS_OPTION(fo_mu);
  SOVS_OPTION(fo_gamma);
  SOVS_OPTION(velocity_limits);
  SOVS_OPTION(fo_form);
  SOVS_OPTION(limits_aware);
  SOVS_OPTION(ik_candidates);
  SOVS_OPTION(limits_mode);
  SOVS_OPTION(visibility_margin);
  SOVS_OPTION(scene_placement);
  SOVS_OPTION(scene_placement_section_iii);
#undef SOVS_OPTION
}

void bindResult(py::module_ &s)
{
  py::class_<Metrics> m(s, "Metrics", "The figures of one run (sovs::study::Metrics), as in metrics.csv.");
#define SOVS_METRIC(field) m.def_readonly(#field, &Metrics::field)
  SOVS_METRIC(t_conv);
  SOVS_METRIC(err_t_final);
  SOVS_METRIC(err_r_final);
  SOVS_METRIC(rms_err_t);
  SOVS_METRIC(rms_err_r);
  SOVS_METRIC(ss_err_t);
  SOVS_METRIC(path_ratio);
  SOVS_METRIC(img_path_ratio);
  SOVS_METRIC(tau_tv);
  SOVS_METRIC(tau_max);
  SOVS_METRIC(v_peak);
  SOVS_METRIC(a_w_peak);
  SOVS_METRIC(min_margin_px);
  SOVS_METRIC(est_err_t);
  SOVS_METRIC(est_err_r);
  SOVS_METRIC(lost_frames);
  SOVS_METRIC(dq_peak_ratio);
  SOVS_METRIC(tau_peak_ratio);
  SOVS_METRIC(sigma_min_J);
  SOVS_METRIC(scaled_steps);
  SOVS_METRIC(active_steps);
  SOVS_METRIC(relaxed_steps);
  SOVS_METRIC(fallback_steps);
  SOVS_METRIC(start_image_margin_px);
  SOVS_METRIC(min_image_margin_px);
  SOVS_METRIC(final_image_margin_px);
  SOVS_METRIC(ok);
  SOVS_METRIC(note);
#undef SOVS_METRIC
  py::class_<RunResult>(s, "RunResult", "A run's specification, metrics and CSV file name (in the options' out_dir).")
      .def_readonly("spec", &RunResult::spec)
      .def_readonly("metrics", &RunResult::metrics)
      .def_readonly("csv", &RunResult::csv)
      .def_readonly("complete", &RunResult::complete);
}

void bindRunLog(py::module_ &s)
{
  py::class_<RunLog>(s, "RunLog", "A run's CSV time series read back (sovs::study::RunLog).")
      .def(py::init<const std::string &>(), arg("csv_path"))
      .def("rows", &RunLog::rows)
      .def("has", &RunLog::has, arg("column"))
      .def("columnNames", &RunLog::columnNames)
      .def(
          "column",
          [](py::object self, const std::string &name) {
            const std::vector<double> &c = self.cast<const RunLog &>().column(name);
            // A read-only view of the log's column, which the array keeps alive.
            py::array_t<double> a({ssize_t(c.size())}, {ssize_t(sizeof(double))}, c.data(), self);
            py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
            return a;
          },
          arg("name"), "The column as a read-only float64 array, a view of the log (no copy).");
}
} // namespace

void bindStudy(py::module_ &m)
{
  py::module_ s = m.def_submodule("_study", "The study library; use the package sovs.study.");
  bindSpec(s);
  bindResult(s);
  bindRunLog(s);
  s.def("plan", &planFromArguments, arg("args") = std::vector<std::string>(),
        "The runs that sovs-experiments would make with these arguments, each with its options: a list of "
        "(RunSpec, Options). Every bound of the command line applies.");
  s.def(
      "run",
      [](const RunSpec &spec, const Options &options) {
        static const std::atomic<bool> never(false);
        return runOne(spec, options, never, Progress());
      },
      arg("spec"), arg("options"), py::call_guard<py::gil_scoped_release>(),
      "Makes one run (the GIL released): writes its CSV into options.out_dir, which must exist, and returns it.");
  s.def("metricsHeader", &metricsHeader, arg("sweep_name") = "", "The header line of metrics.csv.");
  s.def("metricsRow", &metricsRow, arg("result"), "The run's row of metrics.csv, as sovs-experiments prints it.");
  s.def("constraintsHeader", &constraintsHeader, "The header line of constraints.csv (--limits-mode).");
  s.def("constraintsRow", &constraintsRow, arg("result"), arg("options"),
        "The run's row of constraints.csv under its options' limits mode, as sovs-experiments prints it.");
}
} // namespace sovs::python
