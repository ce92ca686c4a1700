// SPDX-License-Identifier: GPL-3.0-or-later
// The figures refuse a time series whose plotted columns hold a value that is not finite, naming the file, the line
// and the column, instead of drawing it as a gap; a column the figures do not draw may hold anything.
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include <visp3/core/vpException.h>
#include <visp3/core/vpIoTools.h>

#include <visp3/study/output.h>

#include "report.h"
#include <visp3/study/study.h>

namespace
{
const std::string dir = SOVS_TEST_DIR;

// A short time series of fixed-L1 with \e value in column \e column of its fourth row (line 5 of the file).
std::string writeSeries(const std::string &column, const std::string &value)
{
  const std::string name = "fixed-L1_SO_L1_Lv_noise0_seed1.csv";
  std::ofstream f(dir + "/" + name);
  f << "time,x,y,z,err_t,err_r,note_free\n";
  for (int row = 0; row < 6; ++row) {
    auto cell = [&](const std::string &c, const std::string &normal) {
      return (row == 3 && c == column) ? value : normal;
    };
    f << cell("time", std::to_string(0.05 * row)) << ',' << cell("x", "0.1") << ',' << cell("y", "0.2") << ','
      << cell("z", "0.3") << ',' << cell("err_t", "0.01") << ',' << cell("err_r", "1.5") << ','
      << cell("note_free", "0") << '\n';
  }
  return name;
}

std::string figuresError(const std::string &column, const std::string &value)
{
  sovs::study::RunResult r;
  r.spec.scenario = "fixed-L1";
  r.spec.controller = sovs::study::Controller::SO;
  r.spec.feature = sovs::study::Feature::L1;
  r.spec.edot = sovs::study::EDot::Lv;
  r.spec.duration = 0.25;
  r.csv = writeSeries(column, value);
  sovs::study::Options opt;
  opt.out_dir = dir;
  try {
    sovs::study::writeFigures({r}, opt);
  } catch (const vpException &e) {
    EXPECT_EQ(e.getCode(), vpException::badValue) << e.getMessage();
    return e.getMessage();
  }
  return "";
}
} // namespace

TEST(Figures, RefuseAValueThatIsNotFiniteInAPlottedColumn)
{
  vpIoTools::makeDirectory(dir);
  for (const char *value : {"nan", "inf", "-inf", "1e999", "", "0.1x"}) {
    const std::string message = figuresError("err_t", value);
    EXPECT_NE(message.find("'" + dir + "/fixed-L1_SO_L1_Lv_noise0_seed1.csv' line 5, column 'err_t': '" + value +
                           "' is not a finite number"),
              std::string::npos)
        << "value '" << value << "': " << message;
  }
  EXPECT_NE(figuresError("time", "nan").find("line 5, column 'time'"), std::string::npos);
}

TEST(Figures, LeaveTheColumnsTheyDoNotDrawAlone)
{
  vpIoTools::makeDirectory(dir);
  // Without gnuplot no figure is drawn and nothing is checked; with it, the series draws.
  EXPECT_EQ(figuresError("note_free", "nan"), "");
}
