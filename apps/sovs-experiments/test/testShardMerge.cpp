// SPDX-License-Identifier: GPL-3.0-or-later
/*
  The shards' manifest and --merge, without a simulation: shards written as the study writes them (metrics.csv, the
  time series, shard.txt) with made-up series and metrics, merged back; then each way a shard can be damaged,
  edited or mixed up, which --merge must refuse naming the file and the value, leaving --out as it was.
*/
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <limits>
#include <sstream>
#include <string>
#include <sys/stat.h>
#include <vector>

#include <gtest/gtest.h>

#include <visp3/core/vpException.h>
#include <visp3/robot_mujoco/vpArmDescription.h>

#include <visp3/study/constraints.h>
#include <visp3/study/manifest.h>
#include <visp3/study/merge.h>
#include <visp3/study/output.h>

#include "../../../test/fileBytes.h"
#include "report.h"
#include <visp3/study/sweep.h>

namespace fs = std::filesystem;

namespace
{
const std::string work = SOVS_TEST_DIR;
const std::string model = vpArmDescription::gen3().model_file;
// Three runs (FO, FOFF and SO on fixed-L1) for each of two gains.
const std::vector<std::string> study_args = {"--scenario", "fixed-L1",   "--edot", "Lv",      "--noise",
                                             "0",          "--duration", "2",      "--sweep", "so-kp=4,8"};

sovs::study::CommandLine parse(std::vector<std::string> args)
{
  std::vector<const char *> argv = {"sovs-experiments"};
  for (const std::string &a : args)
    argv.push_back(a.c_str());
  return sovs::study::parseCommandLine(static_cast<int>(argv.size()), argv.data(), model);
}

using sovs_test::readFile;

void write(const std::string &path, const std::string &bytes)
{
  if (!sovs_test::writeFile(path, bytes))
    ADD_FAILURE() << "cannot write " << path;
}

// Made-up metrics of run i, each possible for a 2 s run.
sovs::study::Metrics metricsOf(size_t run)
{
  const double i = static_cast<double>(run);
  sovs::study::Metrics m;
  m.t_conv = run % 2 ? -1. : 1.25 + 0.01 * i;
  m.err_t_final = 0.001 * (i + 1);
  m.err_r_final = 0.1 * (i + 1);
  m.rms_err_t = 0.1 / (i + 1);
  m.rms_err_r = 10. / (i + 1);
  m.ss_err_t = 0.002;
  m.path_ratio = 1.0 + 0.1 * i;
  m.tau_tv = 3.5;
  m.tau_max = 12.;
  m.v_peak = 0.3;
  m.min_margin_px = 40.;
  m.dq_peak_ratio = 0.5;
  m.tau_peak_ratio = 0.25;
  m.sigma_min_J = 0.2;
  // The constraints.csv columns, written when the study has a limits mode.
  m.active_steps = 10 * run;
  m.relaxed_steps = run;
  m.fallback_steps = run % 2;
  m.start_image_margin_px = -80.7 + i;
  m.min_image_margin_px = -80.7 + 0.5 * i;
  m.final_image_margin_px = 100. / 3. + i;
  return m;
}

// A time series that starts as the study's do.
std::string seriesOf(size_t i)
{
  std::ostringstream s;
  s << "time,err_t\n";
  for (int k = 0; k < 5; ++k)
    s << 0.5 * k << "," << 0.1 * static_cast<double>(i + 1) / (k + 1) << "\n";
  return s.str();
}

// Shard k of n of \e args into \e dir, as the study writes it.
void writeShard(const std::string &dir, std::vector<std::string> args, unsigned int k, unsigned int n)
{
  fs::remove_all(dir);
  fs::create_directories(dir);
  args.insert(args.end(), {"--shard", std::to_string(k) + "/" + std::to_string(n), "--out", dir});
  const sovs::study::CommandLine cl = parse(args);
  const sovs::study::Plan whole = sovs::study::makePlan(cl);
  std::vector<sovs::study::RunResult> done;
  {
    sovs::study::MetricsFile metrics(dir + "/metrics.csv", cl.sweep.name);
    std::unique_ptr<sovs::study::ConstraintsFile> constraints;
    if (cl.options.limits_mode_given)
      constraints.reset(new sovs::study::ConstraintsFile(dir + "/constraints.csv"));
    for (size_t i = 0; i < whole.runs.size(); ++i) {
      if (i % n != k - 1)
        continue;
      sovs::study::RunResult r;
      r.spec = whole.runs[i];
      r.metrics = metricsOf(i);
      r.csv = r.spec.id() + ".csv";
      write(dir + "/" + r.csv, seriesOf(i));
      metrics.append(r);
      if (constraints)
        constraints->append(r, whole.options[i]);
      done.push_back(r);
    }
  }
  sovs::study::writeShardManifest(cl, model, whole.runs.size(), done);
}

// The whole study's metrics.csv, as one process writes it.
std::string unshardedMetrics(const std::vector<std::string> &args)
{
  const std::string path = work + "/unsharded-metrics.csv";
  const sovs::study::CommandLine cl = parse(args);
  const sovs::study::Plan plan = sovs::study::makePlan(cl);
  {
    sovs::study::MetricsFile metrics(path, cl.sweep.name);
    for (size_t i = 0; i < plan.runs.size(); ++i) {
      sovs::study::RunResult r;
      r.spec = plan.runs[i];
      r.metrics = metricsOf(i);
      r.csv = r.spec.id() + ".csv";
      metrics.append(r);
    }
  }
  return readFile(path);
}

// The whole study's constraints.csv, as one process writes it.
std::string unshardedConstraints(const std::vector<std::string> &args)
{
  const std::string path = work + "/unsharded-constraints.csv";
  const sovs::study::CommandLine cl = parse(args);
  const sovs::study::Plan plan = sovs::study::makePlan(cl);
  {
    sovs::study::ConstraintsFile constraints(path);
    for (size_t i = 0; i < plan.runs.size(); ++i) {
      sovs::study::RunResult r;
      r.spec = plan.runs[i];
      r.metrics = metricsOf(i);
      constraints.append(r, plan.options[i]);
    }
  }
  return readFile(path);
}

// Edits the manifest's text before its checksum line and writes the checksum again, as a deliberate edit would.
void editManifest(const std::string &dir, const std::function<std::string(std::string)> &edit)
{
  const std::string path = dir + "/shard.txt";
  const std::string text = readFile(path);
  const size_t last = text.rfind("checksum\t");
  const std::string body = edit(text.substr(0, last));
  write(path, body + "checksum\t" + sovs::study::hexHash(sovs::study::fnv1a64(body.data(), body.size())) + "\n");
}

std::string replaceOnce(std::string text, const std::string &from, const std::string &to)
{
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "no '" << from << "' in the manifest";
  return at == std::string::npos ? text : text.replace(at, from.size(), to);
}

// Replaces field \e k (from 0, the key) of the first run record.
std::string replaceRunField(std::string text, size_t k, const std::string &value)
{
  const size_t start = text.find("\nrun\t") + 1;
  const size_t end = text.find('\n', start);
  const std::string line = text.substr(start, end - start);
  std::vector<std::string> f;
  for (size_t pos = 0;;) { // every field, the empty note at the end included
    const size_t tab = line.find('\t', pos);
    f.push_back(line.substr(pos, tab == std::string::npos ? std::string::npos : tab - pos));
    if (tab == std::string::npos)
      break;
    pos = tab + 1;
  }
  f[k] = value;
  std::string joined;
  for (const std::string &x : f)
    joined += (joined.empty() ? "" : "\t") + x;
  return text.replace(start, end - start, joined);
}

::testing::AssertionResult refused(const std::function<void()> &f, int code, std::initializer_list<std::string> parts)
{
  try {
    f();
  } catch (const vpException &e) {
    if (e.getCode() != code)
      return ::testing::AssertionFailure() << "code " << e.getCode() << " instead of " << code << ": " << e.what();
    for (const std::string &p : parts)
      if (e.getStringMessage().find(p) == std::string::npos)
        return ::testing::AssertionFailure() << "the message \"" << e.what() << "\" does not contain \"" << p << "\"";
    return ::testing::AssertionSuccess();
  } catch (const std::exception &e) {
    return ::testing::AssertionFailure() << "threw another type: " << e.what();
  }
  return ::testing::AssertionFailure() << "did not throw";
}

class ShardMerge : public ::testing::Test
{
protected:
  void SetUp() override
  {
    fs::create_directories(work);
    s1 = work + "/shard1";
    s2 = work + "/shard2";
    out = work + "/merged";
    fs::remove_all(out);
    writeShard(s1, study_args, 1, 2);
    writeShard(s2, study_args, 2, 2);
    // An earlier study's outputs in --out, which a refused merge must leave as they were.
    fs::create_directories(out);
    write(out + "/metrics.csv", "earlier\n");
  }

  size_t merge(const std::vector<std::string> &dirs)
  {
    sovs::study::CommandLine cl;
    cl.merge_dirs = dirs;
    cl.options.out_dir = out;
    cl.options.plots = false;
    cl.options.quiet = true;
    return sovs::study::mergeShards(cl, model,
                                    [](const std::vector<sovs::study::RunResult> &runs, const sovs::study::Options &o) {
                                      sovs::study::writeOutputs(runs, o);
                                    });
  }

  // The merge of s1 and s2 is refused with \e code and \e parts, and --out is untouched.
  ::testing::AssertionResult mergeRefused(std::initializer_list<std::string> parts, int code = vpException::badValue)
  {
    return mergeRefused({s1, s2}, parts, code);
  }
  ::testing::AssertionResult mergeRefused(const std::vector<std::string> &dirs,
                                          std::initializer_list<std::string> parts, int code = vpException::badValue)
  {
    ::testing::AssertionResult r = refused([&] { merge(dirs); }, code, parts);
    if (r && readFile(out + "/metrics.csv") != "earlier\n")
      return ::testing::AssertionFailure() << "a refused merge changed " << out << "/metrics.csv";
    return r;
  }

  std::string firstSeries() const { return "fixed-L1_FO_L1_noise0_seed1_so-kp4.csv"; }

  std::string s1, s2, out;
};
} // namespace

TEST_F(ShardMerge, MergesTheShardsIntoTheUnshardedStudy)
{
  ASSERT_EQ(merge({s2, s1}), 6u);
  EXPECT_EQ(readFile(out + "/metrics.csv"), unshardedMetrics(study_args));
  const sovs::study::Plan plan = sovs::study::makePlan(parse(study_args));
  for (size_t i = 0; i < plan.runs.size(); ++i) {
    const std::string file = plan.runs[i].id() + ".csv";
    EXPECT_EQ(readFile(out + "/" + file), seriesOf(i)) << file;
    struct stat st;
    ASSERT_EQ(::stat((out + "/" + file).c_str(), &st), 0);
    EXPECT_EQ(st.st_nlink, 1u) << file << " is a hard link into a shard, not a copy";
  }
  EXPECT_NE(readFile(out + "/report.md").find("## Sweep of --so-kp"), std::string::npos);
}

// A study with a limits mode writes constraints.csv: the shards record its columns, and the merge writes the file of
// the unsharded study.
TEST_F(ShardMerge, MergesConstraintsOfAStudyWithALimitsMode)
{
  std::vector<std::string> args = study_args;
  args.insert(args.end(), {"--limits-mode", "qp"});
  writeShard(s1, args, 1, 2);
  writeShard(s2, args, 2, 2);
  ASSERT_EQ(merge({s1, s2}), 6u);
  EXPECT_EQ(readFile(out + "/metrics.csv"), unshardedMetrics(args));
  const std::string constraints = readFile(out + "/constraints.csv");
  EXPECT_EQ(constraints, unshardedConstraints(args));
  EXPECT_EQ(std::count(constraints.begin(), constraints.end(), '\n'), 7);
  EXPECT_NE(constraints.find(",qp,50,5,1,"), std::string::npos) << constraints;
  // Without a limits mode, no constraints.csv, as the study writes none.
  writeShard(s1, study_args, 1, 2);
  writeShard(s2, study_args, 2, 2);
  ASSERT_EQ(merge({s1, s2}), 6u);
  EXPECT_FALSE(fs::exists(out + "/constraints.csv"));
}

TEST_F(ShardMerge, RefusesConstraintsThatAreNotTheRecordedOnes)
{
  std::vector<std::string> args = study_args;
  args.insert(args.end(), {"--limits-mode", "qp"});
  auto remake = [&] {
    writeShard(s1, args, 1, 2);
    writeShard(s2, args, 2, 2);
  };
  remake();
  const std::string csv = s1 + "/constraints.csv";
  // constraints.csv edited: its hash no longer matches; or removed.
  std::string text = readFile(csv);
  text.replace(text.find(",qp,0,"), 6, ",qp,1,");
  write(csv, text);
  EXPECT_TRUE(mergeRefused({"'" + csv + "' does not match its size and hash"}));
  fs::remove(csv);
  EXPECT_TRUE(mergeRefused({"cannot read '" + csv + "'"}, vpException::ioError));

  // Fields after the note (25): 26 active_steps, 27 relaxed_steps, 28 fallback_steps, 29-31 the margins.
  struct Case {
    size_t field;
    std::string value, expected;
  };
  const std::vector<Case> cases = {
      {26, "-1", "active_steps of " + firstSeries() + " expects an integer, got '-1'"},
      {27, "2002", "relaxed_steps 2002 is impossible (expected 0 to 2001)"},
      {28, "1.5", "fallback_steps of " + firstSeries() + " expects an integer, got '1.5'"},
      {29, "nan", "start_image_margin_px nan is impossible"},
      {30, "x", "min_image_margin_px of " + firstSeries() + " 'x' is not a number"},
      {26, "3", "row 1 of '" + csv + "' ('fixed-L1_FO_L1_noise0_seed1_so-kp4,qp,0,"},
      {31, "-1", "is not the row of the metrics recorded in"},
  };
  for (const Case &c : cases) {
    remake();
    editManifest(s1, [&](std::string t) { return replaceRunField(t, c.field, c.value); });
    EXPECT_TRUE(mergeRefused({"'" + s1 + "/shard.txt'", c.expected})) << "field " << c.field << " = " << c.value;
  }

  // A run record without the columns that its constraints.csv record announces.
  remake();
  editManifest(s1, [&](std::string t) {
    const size_t start = t.find("\nrun\t") + 1, end = t.find('\n', start);
    size_t cut = end;
    for (int k = 0; k < 6; ++k)
      cut = t.rfind('\t', cut - 1);
    return t.erase(cut, end - cut);
  });
  EXPECT_TRUE(mergeRefused({"'" + s1 + "/shard.txt'", "the 'run' record has 26 fields, expected 32"}));

  // A manifest that records no constraints.csv although its arguments write one, and one that records it although
  // they do not.
  remake();
  editManifest(s1, [&](std::string t) {
    const size_t start = t.find("file\tconstraints.csv");
    t.erase(start, t.find('\n', start) + 1 - start);
    for (size_t at = t.find("\nrun\t"); at != std::string::npos; at = t.find("\nrun\t", at + 1)) {
      const size_t end = t.find('\n', at + 1);
      size_t cut = end;
      for (int k = 0; k < 6; ++k)
        cut = t.rfind('\t', cut - 1);
      t.erase(cut, end - cut);
    }
    return t;
  });
  EXPECT_TRUE(mergeRefused({"'" + s1 + "/shard.txt' records no constraints.csv, which its arguments"}));
  writeShard(s1, study_args, 1, 2);
  writeShard(s2, study_args, 2, 2);
  write(s1 + "/constraints.csv", "made up\n");
  editManifest(s1, [&](std::string t) {
    const sovs::study::FileDigest d = sovs::study::digestFile(s1 + "/constraints.csv", 1000, false);
    t = replaceOnce(t, "\nrun\t",
                    "\nfile\tconstraints.csv\t" + std::to_string(d.size) + "\t" + sovs::study::hexHash(d.hash) +
                        "\nrun\t");
    for (size_t at = t.find("\nrun\t"); at != std::string::npos; at = t.find("\nrun\t", at + 1))
      t.insert(t.find('\n', at + 1), "\t0\t0\t0\t1\t1\t1");
    return t;
  });
  EXPECT_TRUE(mergeRefused({"'" + s1 + "/shard.txt' records a constraints.csv, which its arguments do not write"}));
  // The second file record must name constraints.csv.
  remake();
  editManifest(s1, [&](std::string t) { return replaceOnce(t, "file\tconstraints.csv", "file\tother.csv"); });
  EXPECT_TRUE(mergeRefused({"'" + s1 + "/shard.txt'", "the second file record names 'other.csv'"}));
}

TEST_F(ShardMerge, RefusesSeriesThatAreNotTheShardsFiles)
{
  const std::string series = s1 + "/" + firstSeries();
  std::string random(seriesOf(0).size(), '\0');
  for (size_t k = 0; k < random.size(); ++k)
    random[k] = static_cast<char>((k * 2654435761u) >> 13);
  write(series, random);
  EXPECT_TRUE(mergeRefused({"'" + series + "' is not a time series"}));

  write(series, "");
  EXPECT_TRUE(mergeRefused({"'" + series + "' is not a time series (it is shorter than its header)"}));
  write(series, seriesOf(0).substr(0, seriesOf(0).size() - 3));
  EXPECT_TRUE(mergeRefused({"'" + series + "' is not a time series (its last line is cut)"}));
  write(series, seriesOf(1)); // a series of another run: printable, but not the file the manifest names
  EXPECT_TRUE(mergeRefused({"'" + series + "' does not match its size and hash in '" + s1 + "/shard.txt'"}));

  fs::remove(series);
  fs::create_symlink("/dev/full", series);
  EXPECT_TRUE(mergeRefused({"'" + series + "' is a symbolic link"}));
  EXPECT_FALSE(fs::exists(fs::symlink_status(out + "/" + firstSeries())));

  fs::remove(series);
  fs::create_symlink(work + "/nowhere.csv", series);
  EXPECT_TRUE(mergeRefused({"'" + series + "' is a symbolic link"}));

  fs::remove(series);
  EXPECT_TRUE(mergeRefused({"cannot read '" + series + "'"}, vpException::ioError));
  fs::create_directory(series);
  EXPECT_TRUE(mergeRefused({"'" + series + "' is not a regular file"}));
}

TEST_F(ShardMerge, RefusesEditedMetrics)
{
  // metrics.csv edited: its hash no longer matches.
  std::string csv = readFile(s1 + "/metrics.csv");
  csv.replace(csv.find(",0.001,"), 7, ",0.002,");
  write(s1 + "/metrics.csv", csv);
  EXPECT_TRUE(mergeRefused({"'" + s1 + "/metrics.csv' does not match its size and hash"}));
  writeShard(s1, study_args, 1, 2);

  // The manifest edited by hand: its checksum no longer matches.
  std::string text = readFile(s1 + "/shard.txt");
  text.replace(text.find("\t0.001\t"), 7, "\t0.005\t");
  write(s1 + "/shard.txt", text);
  EXPECT_TRUE(mergeRefused({"'" + s1 + "/shard.txt' does not match its checksum"}));

  // The recorded metrics edited with the checksum made again: they no longer give the rows of metrics.csv, so that
  // report.md (from the manifest) cannot disagree with metrics.csv.
  writeShard(s1, study_args, 1, 2);
  editManifest(s1, [](std::string t) { return replaceOnce(t, "\t0.001\t", "\t0.005\t"); });
  EXPECT_TRUE(mergeRefused({"row 1 of '" + s1 + "/metrics.csv'", "is not the row of the metrics recorded in"}));
}

TEST_F(ShardMerge, RefusesImpossibleMetrics)
{
  const std::string run = "run " + firstSeries();
  struct Case {
    size_t field;
    std::string value, expected;
  };
  // Fields: 0 run, 1 file, 2 size, 3 hash, 4 t_conv, 5 err_t_final, ..., 22 lost_frames, 23 scaled_steps, 24 ok.
  const std::vector<Case> cases = {
      {22, "1e300", "lost_frames of " + firstSeries() + " expects an integer, got '1e300'"},
      {23, "-5", "scaled_steps of " + firstSeries() + " expects an integer, got '-5'"},
      {22, "42", "lost_frames 42 is impossible (expected 0 to 41)"},
      {23, "2002", "scaled_steps 2002 is impossible (expected 0 to 2001)"},
      {4, "2.5", "t_conv 2.5 is impossible (expected -1 or 0 to"},
      {5, "-0.001", "err_t_final -0.001 is impossible"},
      {6, "181", "err_r_final 181 is impossible (expected 0 to 180"},
      {5, "nan", "err_t_final nan is impossible (expected a run that is ok has finite metrics)"},
      {13, "inf", "tau_max inf is impossible"},
      {5, "0x1p-3", "err_t_final of " + firstSeries() + " '0x1p-3' is not a number"},
      {5, "", "err_t_final of " + firstSeries() + " '' is not a number"},
      {5, "1e400", "err_t_final of " + firstSeries() + " '1e400' is not a number"},
      {5, "0.001 ", "err_t_final of " + firstSeries() + " '0.001 ' is not a number"},
      {24, "2", "ok of " + firstSeries() + " '2' is neither 0 nor 1"},
      {1, "../escape.csv", "'../escape.csv' is not the name of a file in the shard's folder"},
      {1, "fixed-L1_SO_L1_fd_noise0_seed1_so-kp4.csv", "records a run the study does not plan: fixed-L1_SO_L1_fd"},
      {2, "18446744073709551616", "the size of " + firstSeries() + " expects an integer"},
      {3, "xyz", "the hash of " + firstSeries() + " 'xyz' is not 16 hexadecimal digits"},
  };
  for (const Case &c : cases) {
    writeShard(s1, study_args, 1, 2);
    editManifest(s1, [&](std::string t) { return replaceRunField(t, c.field, c.value); });
    EXPECT_TRUE(mergeRefused({"'" + s1 + "/shard.txt'", c.expected})) << "field " << c.field << " = " << c.value;
  }
  // A non-finite metric is what a diverged run holds: accepted when the run is not ok.
  writeShard(s1, study_args, 1, 2);
  editManifest(s1, [&](std::string t) { return replaceRunField(replaceRunField(t, 13, "inf"), 24, "0"); });
  EXPECT_TRUE(mergeRefused({"row 1 of '" + s1 + "/metrics.csv'"}));
}

TEST_F(ShardMerge, RefusesManifestsThatDoNotFollowTheFormat)
{
  struct Case {
    std::function<std::string(std::string)> edit;
    std::string expected;
  };
  const std::vector<Case> cases = {
      {[](std::string t) { return replaceOnce(t, "shard\t1/2", "shard\t1/4000000000"); },
       "the shard count N 4000000000 is out of bounds: integer 1 to 10000"},
      {[](std::string t) { return replaceOnce(t, "shard\t1/2", "shard\t3/2"); },
       "the shard index K 3 is out of bounds"},
      {[](std::string t) { return replaceOnce(t, "shard\t1/2", "shard\t1-2"); }, "the shard '1-2' is not K/N"},
      {[](std::string t) { return replaceOnce(t, "runs\t6", "runs\t4000000000"); },
       "the number of runs 4000000000 is out of bounds"},
      {[](std::string t) { return replaceOnce(t, "version\t1", "version\t2"); }, "has version '2'"},
      {[](std::string t) { return replaceOnce(t, "runs\t6\n", ""); }, "line 4: expected a 'runs' record"},
      {[](std::string t) { return replaceOnce(t, "file\tmetrics.csv", "bogus\tmetrics.csv"); },
       "expected a 'file' record, got 'bogus"},
      {[](std::string t) { return replaceOnce(t, "setting\tso-kd\t", "setting\tso-kd\t1\t"); },
       "the 'setting' record has 4 fields, expected 3"},
      {[](std::string t) { return t + "extra\t1\n"; }, "expected a 'checksum' record, got 'extra"},
      {[](std::string t) { return replaceOnce(t, "sovs-experiments shard manifest", "sovs-experiments shard 1/2"); },
       "is the manifest of an earlier version of sovs-experiments"},
      {[](std::string t) { return replaceOnce(t, "sovs-experiments shard manifest", "sovs-experiments"); },
       "is not a shard manifest"},
  };
  for (const Case &c : cases) {
    writeShard(s1, study_args, 1, 2);
    editManifest(s1, c.edit);
    EXPECT_TRUE(mergeRefused({"'" + s1 + "/shard.txt'", c.expected})) << c.expected;
  }
  writeShard(s1, study_args, 1, 2);
  const std::string text = readFile(s1 + "/shard.txt");
  write(s1 + "/shard.txt", text.substr(0, text.size() - 1));
  EXPECT_TRUE(mergeRefused({"'" + s1 + "/shard.txt' does not end with a line break"}));
  write(s1 + "/shard.txt", "");
  EXPECT_TRUE(mergeRefused({"'" + s1 + "/shard.txt' is not a shard manifest"}));
  writeShard(s1, study_args, 1, 2);
  write(s1 + "/metrics.csv", "");
  EXPECT_TRUE(mergeRefused({"'" + s1 + "/metrics.csv' does not match its size and hash"}));
  // A manifest larger than any the study writes is refused before it is read.
  fs::resize_file(s1 + "/shard.txt", sovs::study::max_manifest_bytes + 1);
  EXPECT_TRUE(mergeRefused({"'" + s1 + "/shard.txt' holds 67108865 bytes, more than the 67108864 it may"}));
  fs::remove(s1 + "/shard.txt");
  EXPECT_TRUE(mergeRefused({"'" + s1 + "' has no shard.txt"}));
}

TEST_F(ShardMerge, RefusesArgumentsThatAreNotTheRunsOnes)
{
  // An option added to every manifest: the settings no longer are those of the arguments.
  for (const std::string &dir : {s1, s2})
    editManifest(dir, [](std::string t) { return replaceOnce(t, "setting\t", "arg\t--so-kd\narg\t5\nsetting\t"); });
  EXPECT_TRUE(mergeRefused({"the settings of '" + s1 + "/shard.txt' are not those its arguments give",
                            "'so-kd 6.7999999999999998' against 'so-kd 5'"}));
  // A setting edited in every manifest.
  writeShard(s1, study_args, 1, 2);
  writeShard(s2, study_args, 2, 2);
  for (const std::string &dir : {s1, s2})
    editManifest(
        dir, [](std::string t) { return replaceOnce(t, "setting\tso-kd\t6.7999999999999998", "setting\tso-kd\t5"); });
  EXPECT_TRUE(mergeRefused({"are not those its arguments give"}));
  // Options that are not the study's, --help among them (the sweep's options are then never checked).
  writeShard(s1, study_args, 1, 2);
  writeShard(s2, study_args, 2, 2);
  for (const std::vector<std::string> &extra :
       std::vector<std::vector<std::string>>{{"--help"}, {"--shard", "1/2"}, {"--out", "x"}, {"--list"}}) {
    for (const std::string &dir : {s1, s2})
      editManifest(dir, [&](std::string t) {
        std::string args;
        for (const std::string &a : extra)
          args += "arg\t" + a + "\n";
        return replaceOnce(t, "setting\t", args + "setting\t");
      });
    EXPECT_TRUE(mergeRefused({"records arguments that do not define a study", "'" + extra.front() + "'"}));
    writeShard(s1, study_args, 1, 2);
    writeShard(s2, study_args, 2, 2);
  }
  // Arguments the parser refuses.
  for (const std::string &dir : {s1, s2})
    editManifest(dir, [](std::string t) { return replaceOnce(t, "arg\t2\n", "arg\t-2\n"); });
  EXPECT_TRUE(mergeRefused({"the arguments recorded in '" + s1 + "/shard.txt' are refused", "--duration -2"}));
  // An argument that the manifest cannot hold is refused when the shard is written.
  const std::string tabbed = work + "/model\twith a tab.xml";
  fs::copy_file(model, tabbed, fs::copy_options::overwrite_existing);
  std::vector<std::string> args = study_args;
  args.insert(args.end(), {"--controller-model", tabbed});
  EXPECT_TRUE(refused([&] { writeShard(s1, args, 1, 2); }, vpException::badValue,
                      {"--shard: the argument '" + tabbed + "' holds a tab"}));
}

TEST_F(ShardMerge, RefusesShardsThatAreNotOneStudyEachOnce)
{
  EXPECT_TRUE(mergeRefused({s1}, {"missing shard 2/2 of the 2"}));
  EXPECT_TRUE(mergeRefused({s1, s1 + "/./"}, {"'" + s1 + "' and '" + s1 + "/./' are the same folder, given twice"}));
  const std::string copy = work + "/shard1-copy";
  fs::remove_all(copy);
  fs::copy(s1, copy);
  EXPECT_TRUE(mergeRefused({s1, copy, s2}, {"overlapping shards: shard 1/2 ('" + s1 + "') and shard 1/2"}));
  // Another study: another duration.
  std::vector<std::string> other = study_args;
  other[7] = "3";
  writeShard(copy, other, 2, 2);
  EXPECT_TRUE(mergeRefused({s1, copy}, {"are shards of different studies: arguments '2' against '3'"}));
  // Another N.
  writeShard(copy, study_args, 2, 3);
  EXPECT_TRUE(mergeRefused({s1, copy}, {"are shards of different studies: one of 2 shards against one of 3"}));
  // A run missing from a shard (metrics.csv and the manifest agree: an interrupted shard).
  writeShard(copy, study_args, 2, 2);
  editManifest(copy, [](std::string t) { return t.substr(0, t.rfind("run\t")); });
  std::string csv = readFile(copy + "/metrics.csv");
  csv = csv.substr(0, csv.rfind('\n', csv.size() - 2) + 1);
  write(copy + "/metrics.csv", csv);
  editManifest(copy, [&](std::string t) {
    const size_t at = t.find("file\tmetrics.csv\t");
    const size_t end = t.find('\n', at);
    return t.replace(at, end - at,
                     "file\tmetrics.csv\t" + std::to_string(csv.size()) + "\t" +
                         sovs::study::hexHash(sovs::study::fnv1a64(csv.data(), csv.size())));
  });
  EXPECT_TRUE(mergeRefused({s1, copy}, {"1 of the 6 runs are missing (an interrupted shard?)"}));
  // --out is a shard's folder.
  out = s2;
  EXPECT_TRUE(refused([&] { merge({s1, s2}); }, vpException::badValue, {"is the folder of shard 2/2"}));
}

TEST(Plan, RefusesASweepWhoseValuesWereNeverChecked)
{
  // --help leaves the sweep's option sets unmade: the plan is refused, not read past them.
  const sovs::study::CommandLine cl = parse({"--sweep", "so-kp=4,8", "--help"});
  EXPECT_TRUE(refused([&] { sovs::study::makePlan(cl); }, vpException::notInitialized,
                      {"makePlan: the sweep of --so-kp has 2 values but 0 checked option sets"}));
}

TEST(StudyOutputs, AStudyRemovesOnlyWhatItWrites)
{
  const std::string dir = work + "/outputs";
  fs::remove_all(dir);
  fs::create_directories(dir + "/fig2-fixed-L1.png"); // a folder of that name stays
  const std::vector<std::string> owned = {"metrics.csv",
                                          "report.md",
                                          "shard.txt",
                                          "shard-metrics.txt",
                                          "fig2-fixed-L2.png",
                                          "fig5-real-L1.gp",
                                          "fig8-real-L2-image.log",
                                          "fixed-L1_SO_L1_Lv_noise0_seed1.csv",
                                          "tracking-L2_SO_L2_Lv-sd_noise1_seed12.csv.part",
                                          "real-L1_FO_L1_noise0_seed1_so-kp4.00000000001.csv",
                                          "fixed-ibvs_SO_G2_Lv_noise1_seed3_servo-rate1e+04.mp4"};
  const std::vector<std::string> kept = {"notes.txt",
                                         "metrics.csv.bak",
                                         "my-metrics.csv",
                                         "fig.png",
                                         "fixed-L1_PID_L1_noise0_seed1.csv",
                                         "fixed-L1_SO_L1_Lv_noise0_seed1.csv.orig",
                                         "real-L1_FO_L1_noise0_seed1_gain4.csv"};
  for (const std::string &f : owned)
    write(dir + "/" + f, "x");
  for (const std::string &f : kept)
    write(dir + "/" + f, "x");
  fs::create_symlink("/dev/full", dir + "/fig3-ibvs.png"); // a link of an output's name stays
  fs::create_directory_symlink(work, dir + "/linked");
  EXPECT_EQ(sovs::study::clearStudyOutputs(dir), owned.size());
  for (const std::string &f : owned)
    EXPECT_FALSE(fs::exists(dir + "/" + f)) << f;
  for (const std::string &f : kept)
    EXPECT_TRUE(fs::exists(dir + "/" + f)) << f;
  EXPECT_TRUE(fs::is_directory(dir + "/fig2-fixed-L1.png"));
  EXPECT_TRUE(fs::is_symlink(dir + "/fig3-ibvs.png"));
  EXPECT_EQ(sovs::study::clearStudyOutputs(work + "/no-such-folder"), 0u);
}

TEST(Manifest, ReadsWhatItWrites)
{
  sovs::study::ShardManifest m;
  m.index = 3;
  m.count = 4;
  m.total = 9;
  m.args = {"--scenario", "fixed-L1", "--out", "it's a \"folder\""};
  m.settings = {{"so-kp", "4"}, {"model", "(default)"}};
  m.metrics_csv.size = 17;
  m.metrics_csv.hash = sovs::study::fnv1a64("abc", 3);
  sovs::study::ShardRun r;
  r.file = "fixed-L1_SO_L1_Lv_noise0_seed1.csv";
  r.metrics = metricsOf(3);
  r.metrics.note = "speed limit at 0.5 s";
  r.metrics.lost_frames = 7;
  r.metrics.scaled_steps = 12;
  r.metrics.min_margin_px = std::numeric_limits<double>::denorm_min(); // read back, not refused as an underflow
  r.metrics.tau_tv = std::numeric_limits<double>::infinity();          // as a diverged run may hold
  m.runs.push_back(r);
  const sovs::study::ShardManifest back = sovs::study::parseManifest(sovs::study::manifestText(m), "x");
  EXPECT_EQ(back.index, 3u);
  EXPECT_EQ(back.count, 4u);
  EXPECT_EQ(back.total, 9u);
  EXPECT_EQ(back.args, m.args);
  EXPECT_EQ(back.settings, m.settings);
  EXPECT_TRUE(back.metrics_csv == m.metrics_csv);
  ASSERT_EQ(back.runs.size(), 1u);
  EXPECT_EQ(sovs::study::metricsRow({sovs::study::RunSpec(), back.runs[0].metrics, "", true}),
            sovs::study::metricsRow({sovs::study::RunSpec(), r.metrics, "", true}));
  EXPECT_EQ(back.runs[0].metrics.note, r.metrics.note);
  EXPECT_EQ(back.runs[0].metrics.min_margin_px, r.metrics.min_margin_px);
  EXPECT_EQ(back.runs[0].metrics.tau_tv, r.metrics.tau_tv);
  EXPECT_EQ(back.runs[0].metrics.err_t_final, r.metrics.err_t_final);
  // FNV-1a 64 of "a", the value its definition gives.
  EXPECT_EQ(sovs::study::hexHash(sovs::study::fnv1a64("a", 1)), "af63dc4c8601ec8c");
  // A line break in an argument cannot be recorded.
  m.args.push_back("two\nlines");
  EXPECT_TRUE(refused([&] { sovs::study::manifestText(m); }, vpException::badValue, {"'two\nlines' holds a tab"}));
}
