#include "varm/io/read/trajectory_file.hpp"

#include <sys/stat.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <fstream>
#include <vector>

#include <nlohmann/json.hpp>

#include "varm/error.hpp"
#include "varm/input_limits.hpp"
#include "varm/io/read/yaml_fields.hpp"
#include "varm/simulation/trajectory_following.hpp"

namespace varm::io {
namespace {

// Errors name the key and the file: "simulation.follow (line 7): expected ..., found ... in 'x.csv'".
struct TrajectorySource {
  std::string field, path;
  [[noreturn]] void fail(const std::string& expected, const std::string& found) const {
    throw InputError(field, expected, found + " in '" + printable_utf8(path) + "'");
  }
};

std::string read_trajectory_text(const TrajectorySource& src) {
  struct stat st{};
  if (::stat(src.path.c_str(), &st) != 0) src.fail("a readable trajectory file", path_error_text(errno));
  if (S_ISDIR(st.st_mode)) src.fail("a trajectory file", "a directory");
  const std::string limit = "a file of at most " + std::to_string(kMaxTrajectoryFileBytes >> 20) + " MiB";
  if (S_ISREG(st.st_mode) && static_cast<unsigned long long>(st.st_size) > kMaxTrajectoryFileBytes)
    src.fail(limit, std::to_string(st.st_size) + " bytes");
  std::ifstream in(src.path, std::ios::binary);
  if (!in) src.fail("a readable trajectory file", "one that cannot be opened");
  std::string text;
  char buf[1 << 16];
  while (in && text.size() <= kMaxTrajectoryFileBytes) {  // bounded: a FIFO or device may not end
    in.read(buf, sizeof buf);
    text.append(buf, static_cast<size_t>(in.gcount()));
  }
  if (text.size() > kMaxTrajectoryFileBytes) src.fail(limit, "more");
  return text;
}

TimedTrajectory sized(int joints, size_t samples) {
  TimedTrajectory r;
  const auto s = static_cast<Eigen::Index>(samples);
  r.t.resize(s);
  r.q.resize(joints, s);
  r.qd.resize(joints, s);
  r.qdd.resize(joints, s);
  return r;
}

// The header a CSV must have, as `varm plan --trajectory` writes it.
std::vector<std::string> csv_header(int joints) {
  std::vector<std::string> names = {"t"};
  for (const char* name : {"q", "qd", "qdd"})
    for (int j = 1; j <= joints; ++j) names.push_back(name + std::to_string(j));
  return names;
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  size_t begin = 0;
  for (;;) {
    const size_t comma = line.find(',', begin);
    std::string cell = line.substr(begin, comma == std::string::npos ? std::string::npos : comma - begin);
    const size_t a = cell.find_first_not_of(" \t"), b = cell.find_last_not_of(" \t");
    cells.push_back(a == std::string::npos ? std::string() : cell.substr(a, b - a + 1));
    if (comma == std::string::npos) return cells;
    begin = comma + 1;
  }
}

std::string shortened(const std::string& s) {
  return "'" + printable_utf8(s.size() > 60 ? s.substr(0, 57) + "..." : s) + "'";
}

TimedTrajectory read_csv(const std::string& text, int joints, const TrajectorySource& src) {
  std::vector<std::string> lines;
  size_t begin = 0;
  while (begin < text.size()) {
    size_t end = text.find('\n', begin);
    if (end == std::string::npos) end = text.size();
    std::string line = text.substr(begin, end - begin);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines.push_back(std::move(line));
    begin = end + 1;
  }
  while (!lines.empty() && lines.back().find_first_not_of(" \t") == std::string::npos) lines.pop_back();
  if (lines.empty()) src.fail("a CSV with the header t,q1..qm,qd1..qdm,qdd1..qddm and one row per sample", "an empty file");
  const std::vector<std::string> expected = csv_header(joints);
  const std::vector<std::string> header = split(lines.front());
  if (header != expected) {
    std::string want;
    for (const std::string& h : expected) want += (want.empty() ? "" : ",") + h;
    const size_t columns = header.size();
    const bool other_arm = columns > 1 && (columns - 1) % 3 == 0 && static_cast<int>(columns - 1) / 3 != joints;
    src.fail("the header " + want + " (" + std::to_string(joints) + " joints)",
             other_arm ? "the header of " + std::to_string((columns - 1) / 3) + " joints"
                       : "the header " + shortened(lines.front()));
  }
  if (lines.size() < 2) src.fail("at least one sample after the header", "none");
  TimedTrajectory r = sized(joints, lines.size() - 1);
  for (size_t row = 1; row < lines.size(); ++row) {
    const std::vector<std::string> cells = split(lines[row]);
    const std::string at = "line " + std::to_string(row + 1);
    if (cells.size() != expected.size())
      src.fail(std::to_string(expected.size()) + " numbers per row", std::to_string(cells.size()) + " at " + at);
    const auto s = static_cast<Eigen::Index>(row - 1);
    for (size_t c = 0; c < cells.size(); ++c) {
      const std::string& cell = cells[c];
      double v = 0;
      const char* first = cell.data();
      const char* last = first + cell.size();
      const auto parsed = std::from_chars(first, last, v);
      if (cell.empty() || parsed.ec != std::errc() || parsed.ptr != last || !std::isfinite(v))
        src.fail("a finite number in column " + expected[c], shortened(cell) + " at " + at);
      if (c == 0) {
        r.t[s] = v;
        continue;
      }
      const int k = static_cast<int>(c - 1);
      Eigen::MatrixXd& m = k < joints ? r.q : k < 2 * joints ? r.qd : r.qdd;
      m(k % joints, s) = v;
    }
  }
  return r;
}

TimedTrajectory read_json(const std::string& text, int joints, const TrajectorySource& src) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    src.fail("a JSON trajectory", std::string("a syntax error (") + e.what() + ")");
  }
  if (!j.is_object()) src.fail("a JSON object with \"t\", \"q\", \"qd\" and \"qdd\"", "another JSON value");
  for (const char* key : {"t", "q", "qd", "qdd"})
    if (!j.contains(key) || !j[key].is_array())
      src.fail(std::string("a list \"") + key + "\"", j.contains(key) ? "another JSON value" : "none");
  const nlohmann::json& t = j["t"];
  const size_t samples = t.size();
  if (samples == 0) src.fail("at least one sample in \"t\"", "none");
  auto number = [&](const nlohmann::json& v, const std::string& where) {
    if (!v.is_number() || !std::isfinite(v.get<double>())) src.fail("a finite number", where + " not one");
    return v.get<double>();
  };
  TimedTrajectory r = sized(joints, samples);
  for (size_t s = 0; s < samples; ++s) r.t[static_cast<Eigen::Index>(s)] = number(t[s], "t[" + std::to_string(s + 1) + "]");
  const std::pair<const char*, Eigen::MatrixXd*> blocks[] = {{"q", &r.q}, {"qd", &r.qd}, {"qdd", &r.qdd}};
  for (const auto& [key, m] : blocks) {
    const nlohmann::json& rows = j[key];
    if (rows.size() != samples)
      src.fail(std::string("one list \"") + key + "\" entry per sample of \"t\" (" + std::to_string(samples) + ")",
               std::to_string(rows.size()));
    for (size_t s = 0; s < samples; ++s) {
      const std::string name = std::string(key) + "[" + std::to_string(s + 1) + "]";
      if (!rows[s].is_array() || static_cast<int>(rows[s].size()) != joints)
        src.fail(std::to_string(joints) + " values per sample (one per joint)",
                 name + (rows[s].is_array() ? " with " + std::to_string(rows[s].size()) : " not a list"));
      for (int q = 0; q < joints; ++q)
        (*m)(q, static_cast<Eigen::Index>(s)) =
            number(rows[s][static_cast<size_t>(q)], name + "[" + std::to_string(q + 1) + "]");
    }
  }
  return r;
}

std::string lower_extension(const std::string& path) {
  const size_t slash = path.find_last_of('/'), dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string e = path.substr(dot + 1);
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return e;
}

}  // namespace

TimedTrajectory read_trajectory_file(const std::string& path, int joints, const std::string& field) {
  const TrajectorySource src{field, path};
  const std::string ext = lower_extension(path);
  if (ext != "csv" && ext != "json") src.fail("a file named .csv or .json (the formats of varm plan --trajectory)", "another name");
  const std::string text = read_trajectory_text(src);
  TimedTrajectory r = ext == "csv" ? read_csv(text, joints, src) : read_json(text, joints, src);
  try {
    validate_reference(r, joints, "trajectory");
  } catch (const InputError& e) {
    // "trajectory.t: expected X, found Y" -> "<field>: expected X in t, found Y in '<path>'".
    const std::string what = e.what();
    const size_t key = std::string("trajectory.").size(), expected = what.find(": expected "),
                 found = what.find(", found ");
    if (expected == std::string::npos || found == std::string::npos) src.fail("a valid trajectory", what);
    src.fail(what.substr(expected + 11, found - expected - 11) + " in " + what.substr(key, expected - key),
             what.substr(found + 8));
  }
  r.duration = r.t[r.t.size() - 1];
  return r;
}

}  // namespace varm::io
