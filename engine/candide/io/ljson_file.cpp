#include "candide/io/ljson_file.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <nlohmann/json.hpp>

#include "candide/io/atomic_file.h"
#include "candide/util/input_error.h"

namespace candide {
namespace {

constexpr int kWrittenVersion = 3;

using nlohmann::json;

class LjsonReader {
 public:
  explicit LjsonReader(std::string where) : where_(std::move(where)) {}

  LjsonLandmarks read(const std::string& text) {
    json j;
    try {
      j = json::parse(text);
    } catch (const json::parse_error& e) {
      fail(text.empty() ? "is empty" : "is not valid JSON (it breaks off or is malformed at byte " + std::to_string(e.byte) + ")");
    } catch (const json::exception&) {  // out_of_range: a number too large for a double (1e999)
      fail("is not valid JSON (a number is too large)");
    }
    if (!j.is_object()) fail("is not a JSON object");
    if (!j.contains("version")) fail("has no 'version' (menpo's LJSON version 2 or 3 is expected)");
    const json& v = j["version"];
    const bool v2 = v.is_number_integer() && v.get<long>() == 2, v3 = v.is_number_integer() && v.get<long>() == 3;
    if (!v2 && !v3) fail("has version " + v.dump().substr(0, 20) + "; expected 2 or 3 (menpo's LJSON)");
    if (v2) return group(j, "");
    if (!j.contains("groups") || !j["groups"].is_object()) fail("has no 'groups' object (LJSON version 3)");
    const json& groups = j["groups"];
    if (groups.size() != 1) {
      std::string names;
      for (auto it = groups.begin(); it != groups.end(); ++it) names += (names.empty() ? "'" : ", '") + it.key() + "'";
      fail(groups.empty() ? std::string("has no landmark group")
                          : "has " + std::to_string(groups.size()) + " landmark groups (" + names +
                                "); a fit takes a file of one face's points, one group");
    }
    if (!groups.begin().value().is_object()) fail("has a group '" + groups.begin().key() + "' that is not an object");
    return group(groups.begin().value(), groups.begin().key());
  }

 private:
  [[noreturn]] void fail(const std::string& what) const { throw InputError("The LJSON file '" + where_ + "' " + what + "."); }

  // One group: version 2's whole file, or one entry of version 3's "groups".
  LjsonLandmarks group(const json& g, const std::string& name) {
    if (!g.contains("landmarks") || !g.at("landmarks").is_object()) fail("has no 'landmarks' object");
    const json& lm = g.at("landmarks");
    if (!lm.contains("points") || !lm.at("points").is_array()) fail("has no 'landmarks.points' array");

    LjsonLandmarks out;
    out.group = name;
    const json& pts = lm.at("points");
    const int n = static_cast<int>(pts.size());
    out.points.resize(2, n);
    for (int k = 0; k < n; ++k) {
      const json& p = pts[k];
      if (p.is_array() && p.size() == 2 && (p[0].is_null() || p[1].is_null()))
        fail("has a missing (null) point " + std::to_string(k) + "; every point is needed");
      if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number())
        fail("has point " + std::to_string(k) + " that is not a pair of numbers [y, x]");
      const double y = p[0].get<double>(), x = p[1].get<double>();
      if (!std::isfinite(x) || !std::isfinite(y)) fail("has point " + std::to_string(k) + " that is not finite");
      out.points(0, k) = x;  // menpo's [y, x] to Candide's (x, y)
      out.points(1, k) = y;
    }
    if (lm.contains("connectivity") && !lm.at("connectivity").is_null()) {
      const json& c = lm.at("connectivity");
      if (!c.is_array()) fail("has a 'connectivity' that is not an array of [i, j] pairs");
      for (size_t e = 0; e < c.size(); ++e) {
        const json& pair = c[e];
        if (!pair.is_array() || pair.size() != 2)
          fail("has connectivity entry " + std::to_string(e) + " that is not a pair [i, j]");
        out.connectivity.push_back({index(pair[0], n, "connectivity entry " + std::to_string(e)),
                                    index(pair[1], n, "connectivity entry " + std::to_string(e))});
      }
    }
    if (g.contains("labels")) {
      const json& labels = g.at("labels");
      if (!labels.is_array()) fail("has 'labels' that is not an array");
      for (size_t l = 0; l < labels.size(); ++l) {
        const json& lab = labels[l];
        const std::string what = "label " + std::to_string(l);
        if (!lab.is_object() || !lab.contains("label") || !lab["label"].is_string() || !lab.contains("mask") ||
            !lab["mask"].is_array())
          fail("has " + what + " without a 'label' name and a 'mask' index list");
        LjsonLabel out_label{lab["label"].get<std::string>(), {}};
        for (const json& i : lab["mask"]) out_label.mask.push_back(index(i, n, what + "'s mask"));
        out.labels.push_back(std::move(out_label));
      }
    }
    return out;
  }

  int index(const json& i, int n, const std::string& what) const {
    if (!i.is_number_integer()) fail("has " + what + " that is not a point index");
    const long v = i.get<long>();
    if (v < 0 || v >= n)
      fail("has " + what + " with point index " + std::to_string(v) + ", outside 0…" + std::to_string(n - 1));
    return static_cast<int>(v);
  }

  std::string where_;
};

}  // namespace

std::string ljson_to_text(const LjsonLandmarks& landmarks) {
  const Eigen::Index n = landmarks.points.cols();
  if (!landmarks.points.allFinite()) throw InputError("Cannot write an LJSON file: a landmark is not finite.");
  json points = json::array();
  for (Eigen::Index k = 0; k < n; ++k) points.push_back({landmarks.points(1, k), landmarks.points(0, k)});  // [y, x]
  auto check = [&](int i) {
    if (i < 0 || i >= n) throw InputError("Cannot write an LJSON file: point index " + std::to_string(i) + " is out of range.");
    return i;
  };
  json group_landmarks = {{"points", points}};
  if (!landmarks.connectivity.empty()) {
    json edges = json::array();
    for (const auto& e : landmarks.connectivity) edges.push_back({check(e[0]), check(e[1])});
    group_landmarks["connectivity"] = edges;
  }
  json labels = json::array();
  for (const auto& l : landmarks.labels) {
    json mask = json::array();
    for (int i : l.mask) mask.push_back(check(i));
    labels.push_back({{"label", l.label}, {"mask", mask}});
  }
  json j;
  j["version"] = kWrittenVersion;
  j["groups"][landmarks.group] = {{"landmarks", group_landmarks}, {"labels", labels}};
  return j.dump() + "\n";
}

void write_ljson(const std::string& path, const LjsonLandmarks& landmarks) {
  std::string text;
  try {
    text = ljson_to_text(landmarks);
  } catch (const InputError&) {
    throw InputError("Cannot write the LJSON file '" + path + "': a landmark is not finite or an index is out of range.");
  }
  write_file_atomically(path, text);
}

LjsonLandmarks ljson_from_text(const std::string& text, const std::string& where) { return LjsonReader(where).read(text); }

LjsonLandmarks read_ljson(const std::string& path) { return ljson_from_text(read_text_file(path, "LJSON file"), path); }

bool is_ljson_path(const std::string& path) {
  if (path.size() < 6) return false;
  std::string tail = path.substr(path.size() - 6);
  std::transform(tail.begin(), tail.end(), tail.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return tail == ".ljson";
}

}  // namespace candide
