#include "candide/synth/span_degradation.h"

#include <cmath>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <stdexcept>

#include "candide/util/input_error.h"
#include "candide/util/text.h"

namespace candide {

namespace {

bool in_any(const std::vector<FrameSpan>& spans, int f) {
  for (const FrameSpan& s : spans)
    if (s.contains(f)) return true;
  return false;
}

nlohmann::json spans_json(const std::vector<FrameSpan>& spans) {
  nlohmann::json out = nlohmann::json::array();
  for (const FrameSpan& s : spans) out.push_back({s.begin, s.end});
  return out;
}

std::vector<FrameSpan> spans_of(const nlohmann::json& settings, const char* key) {
  std::vector<FrameSpan> out;
  if (!settings.contains(key)) return out;
  try {
    for (const auto& pair : settings.at(key)) {
      const FrameSpan s{pair.at(0).get<int>(), pair.at(1).get<int>()};
      if (pair.size() != 2 || s.begin < 0 || s.end <= s.begin) throw std::out_of_range("span");
      out.push_back(s);
    }
  } catch (const std::exception&) {
    throw InputError(std::string("synth.json's \"") + key + "\" is not a list of [A, B] frame spans with 0 ≤ A < B.");
  }
  return out;
}

}  // namespace

bool SpanDegradation::is_black(int f) const { return in_any(black, f); }
bool SpanDegradation::is_occluded(int f) const { return in_any(occluded, f); }

std::vector<FrameSpan> parse_frame_spans(const std::string& text, const std::string& option, int frames) {
  std::vector<FrameSpan> out;
  std::stringstream in(text);
  const std::string wants = option + " wants spans A:B,… (frames A to B−1) within the " + std::to_string(frames) +
                            " frames, got '" + text + "'.";
  for (std::string item; std::getline(in, item, ',');) {
    const size_t colon = item.find(':');
    if (colon == std::string::npos) throw InputError(wants);
    const auto a = parse_int(trim(std::string_view(item).substr(0, colon)));
    const auto b = parse_int(trim(std::string_view(item).substr(colon + 1)));
    if (!a || !b || *a < 0 || *b <= *a || *b > frames) throw InputError(wants);
    out.push_back({static_cast<int>(*a), static_cast<int>(*b)});
  }
  if (out.empty() || text.back() == ',') throw InputError(wants);
  return out;
}

cv::Rect occluder_box(const Eigen::Matrix2Xd& vertices) {
  const Eigen::Vector2d lo = vertices.rowwise().minCoeff(), hi = vertices.rowwise().maxCoeff();
  const double height = hi.y() - lo.y();
  const int x0 = static_cast<int>(std::floor(lo.x())), x1 = static_cast<int>(std::ceil(hi.x()));
  const int y0 = static_cast<int>(std::floor(lo.y() + 0.55 * height));
  const int y1 = static_cast<int>(std::ceil(hi.y() + 0.05 * height));
  return {x0, y0, std::max(0, x1 - x0), std::max(0, y1 - y0)};
}

void occlude_face(const Eigen::Matrix2Xd& vertices, cv::Mat& image) {
  const cv::Rect box = occluder_box(vertices) & cv::Rect(0, 0, image.cols, image.rows);
  if (box.area() > 0) image(box).setTo(cv::Scalar::all(128));
}

void write_spans(const SpanDegradation& s, nlohmann::json& settings) {
  settings["black_frames"] = spans_json(s.black);
  settings["occluded_frames"] = spans_json(s.occluded);
}

SpanDegradation spans_from_settings(const nlohmann::json& settings) {
  SpanDegradation s;
  s.black = spans_of(settings, "black_frames");
  s.occluded = spans_of(settings, "occluded_frames");
  return s;
}

}  // namespace candide
