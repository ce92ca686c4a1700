// SPDX-License-Identifier: GPL-3.0-or-later
#include <visp3/study/manifest.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <iomanip>
#include <sstream>
#include <sys/stat.h>
#include <unistd.h>

#include <visp3/core/vpException.h>

#include <visp3/study/optionValues.h>
#include <visp3/study/options.h>

namespace sovs::study
{
const char *const manifest_name = "shard.txt";

namespace
{
const char *const title = "sovs-experiments shard manifest";
const char *const version = "1";
const size_t max_records = 1000000; // arguments and settings, each kind

std::string full(double x)
{
  std::ostringstream s;
  s << std::setprecision(17) << x;
  return s.str();
}

// The numbers of a run record, in order, after its file, size and hash; then lost_frames, scaled_steps, ok, note.
std::vector<double *> numbers(Metrics &m)
{
  return {&m.t_conv,        &m.err_t_final,    &m.err_r_final, &m.rms_err_t,     &m.rms_err_r,      &m.ss_err_t,
          &m.path_ratio,    &m.img_path_ratio, &m.tau_tv,      &m.tau_max,       &m.v_peak,         &m.a_w_peak,
          &m.min_margin_px, &m.est_err_t,      &m.est_err_r,   &m.dq_peak_ratio, &m.tau_peak_ratio, &m.sigma_min_J};
}
const size_t run_fields = 4 + 18 + 4;
// With constraints.csv, the run record goes on with active_steps, relaxed_steps, fallback_steps and the start, smallest
// and final image margins.
const size_t constraint_fields = 6;

void checkText(const std::string &what, const std::string &text)
{
  for (char ch : text)
    if (static_cast<unsigned char>(ch) < 0x20 || ch == 0x7f)
      throw vpException(vpException::badValue,
                        "%s '%s' holds a tab, a line break or another control character, "
                        "which %s cannot record",
                        what.c_str(), text.c_str(), manifest_name);
}

std::vector<std::string> split(const std::string &line)
{
  std::vector<std::string> f;
  size_t pos = 0;
  for (;;) {
    const size_t tab = line.find('\t', pos);
    f.push_back(line.substr(pos, tab == std::string::npos ? std::string::npos : tab - pos));
    if (tab == std::string::npos)
      return f;
    pos = tab + 1;
  }
}

std::string join(const std::vector<std::string> &items)
{
  std::string s;
  for (const std::string &i : items)
    s += (s.empty() ? "" : ",") + i;
  return s;
}

// Reads the records of one manifest in order, each refusal naming the file, the line and what was wrong.
class Reader
{
public:
  Reader(const std::string &text, const std::string &path_) : path(path_)
  {
    if (!text.empty() && text.back() != '\n')
      fail("does not end with a line break (a truncated file?)");
    for (size_t pos = 0; pos < text.size();) {
      const size_t end = text.find('\n', pos);
      lines.push_back(text.substr(pos, end - pos));
      offsets.push_back(pos);
      pos = end + 1;
    }
    offsets.push_back(text.size());
  }

  [[noreturn]] void fail(const std::string &what) const
  {
    throw vpException(vpException::badValue, "--merge: '%s' %s", path.c_str(), what.c_str());
  }
  // At the record taken last.
  [[noreturn]] void failAt(const std::string &what) const
  {
    std::ostringstream s;
    s << "line " << reported + 1 << ": " << what;
    fail(s.str());
  }
  // At the record not taken yet.
  [[noreturn]] void failHere(const std::string &what)
  {
    reported = line;
    failAt(what);
  }

  bool atEnd() const { return line >= lines.size(); }
  // The key of the current record ("" at the end).
  std::string key() const { return atEnd() ? std::string() : lines[line].substr(0, lines[line].find('\t')); }
  size_t offset() const { return offsets[line]; }

  // The fields of the current record, which must be \e k with \e n fields (the key included); moves on.
  std::vector<std::string> take(const std::string &k, size_t n)
  {
    if (atEnd())
      failHere("expected a '" + k + "' record, the file ends");
    reported = line;
    const std::string &text = lines[line];
    for (char ch : text)
      if ((static_cast<unsigned char>(ch) < 0x20 && ch != '\t') || ch == 0x7f)
        failAt("holds a control character");
    std::vector<std::string> f = split(text);
    if (f[0] != k)
      failAt("expected a '" + k + "' record, got '" + text.substr(0, 80) + "'");
    if (f.size() != n) {
      std::ostringstream s;
      s << "the '" << k << "' record has " << f.size() << " fields, expected " << n;
      failAt(s.str());
    }
    ++line;
    return f;
  }

  unsigned long integer(const std::string &what, const std::string &text, unsigned long min, unsigned long max) const
  {
    try {
      return sovs_apps::parseInteger(what, text, min, max);
    } catch (const vpException &e) {
      failAt(e.getMessage());
    }
  }

  uint64_t hash(const std::string &what, const std::string &text) const
  {
    if (text.size() != 16 || text.find_first_not_of("0123456789abcdef") != std::string::npos) {
      failAt(what + " '" + text + "' is not 16 hexadecimal digits");
    }
    return std::strtoull(text.c_str(), nullptr, 16);
  }

  double number(const std::string &what, const std::string &text) const
  {
    char *end = nullptr;
    errno = 0;
    const double x = std::strtod(text.c_str(), &end);
    // nan and inf are what a diverged run may hold (the merge checks where); hexadecimal is never written, nor a
    // number beyond the largest double (ERANGE with an infinite result; an underflow is a denormal the writer wrote).
    if (text.empty() || *end != '\0' || text.find_first_of("xX") != std::string::npos ||
        (errno == ERANGE && !std::isfinite(x))) {
      failAt(what + " '" + text + "' is not a number");
    }
    return x;
  }

  FileDigest digest(const std::string &file, const std::string &size, const std::string &h) const
  {
    FileDigest d;
    d.size = integer("the size of " + file, size, 0, 1ull << 50);
    d.hash = hash("the hash of " + file, h);
    return d;
  }

  std::string fileName(const std::string &name) const
  {
    if (name.empty() || name.find('/') != std::string::npos || name[0] == '.' || name.size() > 255) {
      failAt("'" + name + "' is not the name of a file in the shard's folder");
    }
    return name;
  }

  std::string path;
  std::vector<std::string> lines;
  std::vector<size_t> offsets;
  size_t line = 0, reported = 0;
};

// A file opened for reading that must be regular: O_NOFOLLOW refuses a link as the last component.
class RegularFile
{
public:
  RegularFile(const std::string &path_, uint64_t max_bytes) : path(path_)
  {
    fd = ::open(path.c_str(), O_RDONLY | O_NOFOLLOW | O_CLOEXEC | O_NONBLOCK);
    if (fd < 0) {
      if (errno == ELOOP)
        throw vpException(vpException::badValue, "--merge: '%s' is a symbolic link, not a file the shard wrote",
                          path.c_str());
      throw vpException(vpException::ioError, "--merge: cannot read '%s' (%s)", path.c_str(), std::strerror(errno));
    }
    struct stat st;
    if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
      ::close(fd);
      throw vpException(vpException::badValue, "--merge: '%s' is not a regular file", path.c_str());
    }
    size = static_cast<uint64_t>(st.st_size);
    if (size > max_bytes) {
      ::close(fd);
      throw vpException(vpException::badValue, "--merge: '%s' holds %llu bytes, more than the %llu it may",
                        path.c_str(), static_cast<unsigned long long>(size),
                        static_cast<unsigned long long>(max_bytes));
    }
  }
  ~RegularFile() { ::close(fd); }
  RegularFile(const RegularFile &) = delete;
  RegularFile &operator=(const RegularFile &) = delete;

  // Up to n bytes; 0 at the end of the file.
  size_t read(char *buffer, size_t n)
  {
    for (;;) {
      const ssize_t got = ::read(fd, buffer, n);
      if (got >= 0)
        return static_cast<size_t>(got);
      if (errno != EINTR)
        throw vpException(vpException::ioError, "--merge: cannot read '%s' (%s)", path.c_str(), std::strerror(errno));
    }
  }

  std::string path;
  int fd = -1;
  uint64_t size = 0;
};
} // namespace

uint64_t fnv1a64(const char *bytes, size_t n, uint64_t h)
{
  for (size_t i = 0; i < n; ++i) {
    h ^= static_cast<unsigned char>(bytes[i]);
    h *= 1099511628211ull;
  }
  return h;
}

std::string hexHash(uint64_t h)
{
  std::ostringstream s;
  s << std::hex << std::setw(16) << std::setfill('0') << h;
  return s.str();
}

namespace
{
// An item of a list of the command line as a setting writes it: a name, a switch 1 or 0, a seed as a number.
std::string itemText(const std::string &s)
{
  return s;
}
std::string itemText(bool b)
{
  return b ? "1" : "0";
}
std::string itemText(unsigned int n)
{
  return std::to_string(n);
}
template <typename T> std::string itemText(T value)
{
  return name(value);
}

template <typename List> std::string listText(const List &items)
{
  std::vector<std::string> texts;
  for (const typename List::value_type &i : items) // bool, not std::vector<bool>'s proxy
    texts.push_back(itemText(i));
  return join(texts);
}

// The text of a setting from the option it records: numbers in full precision, switches 1 or 0, counts and names as
// they are.
class OptionText
{
public:
  explicit OptionText(const Options &o_) : o(o_) {}
  std::string operator()(double Options::*f) const { return full(o.*f); }
  std::string operator()(bool Options::*f) const { return itemText(o.*f); }
  std::string operator()(unsigned int Options::*f) const { return itemText(o.*f); }
  std::string operator()(std::string Options::*f) const { return o.*f; }

private:
  const Options &o;
};
} // namespace

std::vector<std::pair<std::string, std::string>> studySettings(const CommandLine &cl, const std::string &default_model)
{
  const OptionText text(cl.options);
  auto model = [&](std::string Options::*f) { return text(f) == default_model ? std::string("(default)") : text(f); };
  std::vector<std::pair<std::string, std::string>> list;
  list = {{"scenarios", listText(cl.scenarios)},
          {"controllers", listText(cl.controllers)},
          {"features", listText(cl.features)},
          {"edots", listText(cl.edots)},
          {"noises", listText(cl.noises)},
          {"seeds", listText(cl.seeds)},
          {"duration", full(cl.duration)},
          {"model", model(&Options::model_file)},
          {"controller-model", model(&Options::controller_model_file)},
          {"mass-scale", text(&Options::mass_scale)},
          {"friction-scale", text(&Options::friction_scale)},
          {"servo-rate", text(&Options::servo_rate)},
          {"torque-rate", text(&Options::torque_rate)},
          {"physics-rate", text(&Options::physics_rate)},
          {"log-rate", text(&Options::log_rate)},
          {"fd-dt", text(&Options::fd_dt)},
          {"sigma-t", text(&Options::sigma_t)},
          {"sigma-r", text(&Options::sigma_r_deg)},
          {"sigma-px", text(&Options::sigma_px)},
          {"noisy-mapping", text(&Options::noisy_mapping)},
          {"pose-filter", text(&Options::pose_filter)},
          {"so-kp", text(&Options::so_kp)},
          {"so-kd", text(&Options::so_kd)},
          {"fo-kp", text(&Options::fo_kp)},
          {"fo-mu", text(&Options::fo_mu)},
          {"fo-gamma", text(&Options::fo_gamma)},
          {"fo-form", text(&Options::fo_form)},
          {"real-fo-kp", text(&Options::real_fo_kp)},
          {"real-so-kp", text(&Options::real_so_kp)},
          {"real-so-kd", text(&Options::real_so_kd)},
          {"occlusion", text(&Options::occlusion_start)},
          {"occlusion-duration", text(&Options::occlusion_duration)},
          {"free-camera", text(&Options::real_free_camera)},
          {"velocity-limits", text(&Options::velocity_limits)},
          {"limits-aware", text(&Options::limits_aware)},
          {"ik-candidates", text(&Options::ik_candidates)},
          {"null-damping", text(&Options::null_damping)},
          {"null-manipulability", text(&Options::null_manipulability)},
          {"null-centring", text(&Options::null_centring)},
          {"sweep", cl.sweep.name.empty() ? "-" : cl.sweep.name + "=" + join(cl.sweep.values)}};
  // The arm, the limits mode and the visibility margin only when they are not the default, so that the default
  // study's manifest keeps its bytes.
  if (!cl.options.arm_record.empty())
    list.push_back({"arm", cl.options.arm_name + " (" + cl.options.model_file + ")"});
  if (cl.options.limits_mode == "qp")
    list.push_back({"limits-mode", text(&Options::limits_mode)});
  if (cl.options.visibility_margin_given)
    list.push_back({"visibility-margin", text(&Options::visibility_margin)});
  return list;
}

std::string manifestText(const ShardManifest &m)
{
  std::ostringstream s;
  s << title << "\nversion\t" << version << "\nshard\t" << m.index << "/" << m.count << "\nruns\t" << m.total << "\n";
  for (const std::string &a : m.args) {
    checkText("--shard: the argument", a);
    s << "arg\t" << a << "\n";
  }
  for (const auto &setting : m.settings) {
    checkText("--shard: the setting " + setting.first, setting.second);
    s << "setting\t" << setting.first << "\t" << setting.second << "\n";
  }
  s << "file\tmetrics.csv\t" << m.metrics_csv.size << "\t" << hexHash(m.metrics_csv.hash) << "\n";
  if (m.has_constraints)
    s << "file\tconstraints.csv\t" << m.constraints_csv.size << "\t" << hexHash(m.constraints_csv.hash) << "\n";
  for (const ShardRun &r : m.runs) {
    Metrics x = r.metrics;
    checkText("--shard: the note of " + r.file, x.note);
    s << "run\t" << r.file << "\t" << r.digest.size << "\t" << hexHash(r.digest.hash);
    for (double *v : numbers(x))
      s << "\t" << full(*v);
    s << "\t" << x.lost_frames << "\t" << x.scaled_steps << "\t" << (x.ok ? 1 : 0) << "\t" << x.note;
    if (m.has_constraints)
      s << "\t" << x.active_steps << "\t" << x.relaxed_steps << "\t" << x.fallback_steps << "\t"
        << full(x.start_image_margin_px) << "\t" << full(x.min_image_margin_px) << "\t"
        << full(x.final_image_margin_px);
    s << "\n";
  }
  const std::string body = s.str();
  return body + "checksum\t" + hexHash(fnv1a64(body.data(), body.size())) + "\n";
}

ShardManifest parseManifest(const std::string &text, const std::string &path)
{
  Reader in(text, path);
  ShardManifest m;
  if (!in.atEnd() && in.lines[0] != title && in.lines[0].rfind("sovs-experiments shard ", 0) == 0)
    in.fail("is the manifest of an earlier version of sovs-experiments, which --merge cannot verify: make the shard "
            "again");
  if (in.atEnd() || in.lines[0] != title)
    in.fail(std::string("is not a shard manifest: it does not start with '") + title + "'");
  ++in.line;
  const std::vector<std::string> v = in.take("version", 2);
  if (v[1] != version)
    in.fail("has version '" + v[1] + "', this sovs-experiments reads version " + version);
  const std::string shard = in.take("shard", 2)[1];
  const size_t slash = shard.find('/');
  if (slash == std::string::npos) {
    --in.line;
    in.failAt("the shard '" + shard + "' is not K/N");
  }
  m.count = static_cast<unsigned int>(in.integer("the shard count N", shard.substr(slash + 1), 1, 10000));
  m.index = static_cast<unsigned int>(in.integer("the shard index K", shard.substr(0, slash), 1, m.count));
  m.total = in.integer("the number of runs", in.take("runs", 2)[1], 1, max_study_runs);
  while (in.key() == "arg") {
    if (m.args.size() >= max_records)
      in.failHere("too many arguments");
    m.args.push_back(in.take("arg", 2)[1]);
  }
  do {
    if (m.settings.size() >= max_records)
      in.failHere("too many settings");
    const std::vector<std::string> f = in.take("setting", 3);
    m.settings.push_back({f[1], f[2]});
  } while (in.key() == "setting");
  const std::vector<std::string> csv = in.take("file", 4);
  if (csv[1] != "metrics.csv") {
    --in.line;
    in.failAt("the file record names '" + csv[1] + "', expected metrics.csv");
  }
  m.metrics_csv = in.digest(csv[1], csv[2], csv[3]);
  if (in.key() == "file") {
    const std::vector<std::string> c = in.take("file", 4);
    if (c[1] != "constraints.csv") {
      --in.line;
      in.failAt("the second file record names '" + c[1] + "', expected constraints.csv");
    }
    m.has_constraints = true;
    m.constraints_csv = in.digest(c[1], c[2], c[3]);
  }
  while (in.key() == "run") {
    if (m.runs.size() >= m.total)
      in.failHere("more run records than the study's runs");
    const std::vector<std::string> f = in.take("run", run_fields + (m.has_constraints ? constraint_fields : 0));
    ShardRun r;
    r.file = in.fileName(f[1]);
    r.digest = in.digest(r.file, f[2], f[3]);
    static const char *const field_names[] = {
        "t_conv",        "err_t_final",    "err_r_final", "rms_err_t",     "rms_err_r",      "ss_err_t",
        "path_ratio",    "img_path_ratio", "tau_tv",      "tau_max",       "v_peak",         "a_w_peak",
        "min_margin_px", "est_err_t",      "est_err_r",   "dq_peak_ratio", "tau_peak_ratio", "sigma_min_J"};
    size_t k = 4;
    for (double *x : numbers(r.metrics)) {
      *x = in.number(std::string(field_names[k - 4]) + " of " + r.file, f[k]);
      ++k;
    }
    r.metrics.lost_frames = static_cast<int>(in.integer("lost_frames of " + r.file, f[k++], 0, 1000000000));
    r.metrics.scaled_steps = in.integer("scaled_steps of " + r.file, f[k++], 0, 1ull << 50);
    if (f[k] != "0" && f[k] != "1") {
      --in.line;
      in.failAt("ok of " + r.file + " '" + f[k] + "' is neither 0 nor 1");
    }
    r.metrics.ok = f[k++] == "1";
    r.metrics.note = f[k++];
    if (m.has_constraints) {
      r.metrics.active_steps = in.integer("active_steps of " + r.file, f[k++], 0, 1ull << 50);
      r.metrics.relaxed_steps = in.integer("relaxed_steps of " + r.file, f[k++], 0, 1ull << 50);
      r.metrics.fallback_steps = in.integer("fallback_steps of " + r.file, f[k++], 0, 1ull << 50);
      r.metrics.start_image_margin_px = in.number("start_image_margin_px of " + r.file, f[k++]);
      r.metrics.min_image_margin_px = in.number("min_image_margin_px of " + r.file, f[k++]);
      r.metrics.final_image_margin_px = in.number("final_image_margin_px of " + r.file, f[k]);
    }
    m.runs.push_back(r);
  }
  const size_t checked = in.offset();
  const uint64_t sum = in.hash("the checksum", in.take("checksum", 2)[1]);
  if (!in.atEnd())
    in.failHere("unexpected record '" + in.key().substr(0, 80) + "' after the checksum");
  if (sum != fnv1a64(text.data(), checked))
    in.fail("does not match its checksum (the file was edited or damaged)");
  return m;
}

std::string readRegularFile(const std::string &path, uint64_t max_bytes)
{
  RegularFile f(path, max_bytes);
  std::string bytes;
  bytes.reserve(static_cast<size_t>(f.size));
  char buffer[65536];
  for (size_t n; (n = f.read(buffer, sizeof(buffer))) > 0;) {
    if (bytes.size() + n > max_bytes)
      throw vpException(vpException::badValue, "--merge: '%s' grew beyond %llu bytes while read", path.c_str(),
                        static_cast<unsigned long long>(max_bytes));
    bytes.append(buffer, n);
  }
  return bytes;
}

FileDigest digestFile(const std::string &path, uint64_t max_bytes, bool series, std::ostream *copy,
                      const std::string &copy_path)
{
  RegularFile f(path, max_bytes);
  FileDigest d;
  char buffer[65536];
  char last = '\n';
  for (size_t n; (n = f.read(buffer, sizeof(buffer))) > 0;) {
    if (series) {
      static const char start[] = "time,";
      const size_t head = d.size < 5 ? std::min<size_t>(n, 5 - d.size) : 0;
      if (head > 0 && std::memcmp(buffer, start + d.size, head) != 0)
        throw vpException(vpException::badValue, "--merge: '%s' is not a time series (it does not start 'time,')",
                          path.c_str());
      for (size_t i = 0; i < n; ++i) {
        const unsigned char ch = static_cast<unsigned char>(buffer[i]);
        if ((ch < 0x20 && ch != '\n') || ch > 0x7e)
          throw vpException(vpException::badValue,
                            "--merge: '%s' is not a time series (byte %llu is not printable text)", path.c_str(),
                            static_cast<unsigned long long>(d.size + i));
      }
    }
    d.hash = fnv1a64(buffer, n, d.hash);
    d.size += n;
    last = buffer[n - 1];
    if (d.size > max_bytes)
      throw vpException(vpException::badValue, "--merge: '%s' grew beyond %llu bytes while read", path.c_str(),
                        static_cast<unsigned long long>(max_bytes));
    if (copy != nullptr) {
      copy->write(buffer, static_cast<std::streamsize>(n));
      checkWritten(*copy, copy_path);
    }
  }
  if (series && (d.size < 5 || last != '\n'))
    throw vpException(vpException::badValue, "--merge: '%s' is not a time series (%s)", path.c_str(),
                      d.size < 5 ? "it is shorter than its header" : "its last line is cut");
  return d;
}
} // namespace sovs::study
