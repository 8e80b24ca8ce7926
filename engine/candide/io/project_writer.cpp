// Writing the project file (engine/README.md, "The project file") straight into one string, one
// frame a line. Building a nlohmann::json DOM of a 100 000-frame project and dumping it took about
// two seconds (tests/bench/project_bench.cpp); this writer makes the same JSON (same keys, in the
// same sorted order, numbers that read back exactly) in a fraction of that, and a line per frame
// keeps the file diffable.
#include <charconv>
#include <cmath>

#include "candide/io/project_file.h"
#include "candide/util/input_error.h"

namespace candide {
namespace {

class ProjectWriter {
 public:
  explicit ProjectWriter(size_t frames) { out_.reserve(1024 + frames * 560); }

  std::string take() { return std::move(out_); }

  ProjectWriter& raw(const char* s) {
    out_.append(s);
    return *this;
  }

  // A JSON string: quotes, backslashes and control characters escaped. Bytes that are not
  // UTF-8 are refused, because a JSON reader would refuse the whole file when reopened.
  ProjectWriter& string(const std::string& s) {
    out_.push_back('"');
    // Most strings (statuses, sources, unit names) need no escape: appended whole.
    bool plain = true;
    for (const char ch : s) {
      const auto c = static_cast<unsigned char>(ch);
      plain = plain && c >= 0x20 && c < 0x80 && c != '"' && c != '\\';
    }
    if (plain) {
      out_.append(s);
      out_.push_back('"');
      return *this;
    }
    for (size_t i = 0; i < s.size(); ++i) {
      const auto c = static_cast<unsigned char>(s[i]);
      if (c == '"' || c == '\\') {
        out_.push_back('\\');
        out_.push_back(static_cast<char>(c));
      } else if (c < 0x20) {
        static const char* hex = "0123456789abcdef";
        const char esc[] = {'\\', 'u', '0', '0', hex[c >> 4], hex[c & 15]};
        out_.append(esc, sizeof esc);
      } else if (c < 0x80) {
        out_.push_back(static_cast<char>(c));
      } else {
        const size_t n = utf8_length(s, i);
        if (n == 0) throw InputError("The text '" + printable(s) + "' is not valid UTF-8, so it cannot go into a project.");
        out_.append(s, i, n);
        i += n - 1;
      }
    }
    out_.push_back('"');
    return *this;
  }

  // The shortest decimal that reads back as the same double; integral values keep a ".0"
  // so every reader sees a floating-point number, as nlohmann's dump writes them.
  // `frame` and `what` only name the value in the message (frame −1: not a frame's).
  ProjectWriter& number(double v, int frame, const char* what) {
    if (!std::isfinite(v))
      throw InputError((frame >= 0 ? "Frame " + std::to_string(frame) + "'s " : std::string()) + what +
                       " is not a finite number, so the project cannot be saved.");
    char buf[40];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    out_.append(buf, r.ptr);
    bool integral = true;
    for (const char* p = buf; p != r.ptr; ++p) integral = integral && (*p == '-' || (*p >= '0' && *p <= '9'));
    if (integral) out_.append(".0");
    return *this;
  }

  ProjectWriter& integer(long v) {
    char buf[24];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    out_.append(buf, r.ptr);
    return *this;
  }

  // {"name": value, …} of unit values, keys in map (sorted) order.
  ProjectWriter& units(const std::map<std::string, double>& m, int frame) {
    out_.push_back('{');
    bool first = true;
    for (const auto& [name, value] : m) {
      if (!first) out_.append(", ");
      first = false;
      string(name).raw(": ").number(value, frame, name.c_str());
    }
    out_.push_back('}');
    return *this;
  }

 private:
  // Length of the valid UTF-8 sequence starting at s[i] (a lead byte ≥ 0x80), 0 if invalid.
  static size_t utf8_length(const std::string& s, size_t i) {
    const auto c = static_cast<unsigned char>(s[i]);
    size_t n = c >= 0xF0 && c <= 0xF4 ? 4 : c >= 0xE0 ? 3 : c >= 0xC2 && c < 0xE0 ? 2 : 0;
    if (n == 0 || i + n > s.size()) return 0;
    for (size_t k = 1; k < n; ++k)
      if ((static_cast<unsigned char>(s[i + k]) & 0xC0) != 0x80) return 0;
    const auto c1 = static_cast<unsigned char>(s[i + 1]);
    if ((c == 0xE0 && c1 < 0xA0) || (c == 0xED && c1 >= 0xA0) || (c == 0xF0 && c1 < 0x90) || (c == 0xF4 && c1 >= 0x90))
      return 0;  // overlong, surrogate or beyond U+10FFFF
    return n;
  }
  static std::string printable(const std::string& s) {
    std::string p;
    for (char c : s.substr(0, 40)) p.push_back(static_cast<unsigned char>(c) < 0x80 && c >= 0x20 ? c : '?');
    return p;
  }

  std::string out_;
};

}  // namespace

std::string project_to_json_text(const Project& p) {
  ProjectWriter w(p.frames.size());
  w.raw("{\n \"adapter\": {\"decoupled\": {\"features\": ").integer(p.adapter.features);
  w.raw(", \"ransac_iterations\": ").integer(p.adapter.ransac_iterations);
  w.raw(", \"ransac_threshold_px\": ").number(p.adapter.ransac_threshold_px, -1, "RANSAC threshold");
  w.raw(", \"texture_term\": ").raw(p.adapter.texture_term ? "true" : "false");
  w.raw("}, \"error\": ").string(p.adapter.error).raw(", \"free_units\": [");
  for (size_t i = 0; i < p.adapter.free_units.size(); ++i) w.raw(i ? ", " : "").string(p.adapter.free_units[i]);
  w.raw("], \"method\": ").string(to_string(p.adapter.method)).raw(", \"search\": ").string(p.adapter.search).raw("},\n");
  w.raw(" \"format_version\": ").integer(Project::kFormatVersion).raw(",\n");
  w.raw(" \"frames\": [");
  for (size_t i = 0; i < p.frames.size(); ++i) {
    const ProjectFrame& f = p.frames[i];
    const int n = f.frame;
    w.raw(i ? ",\n  {\"error\": " : "\n  {\"error\": ");
    if (std::isnan(f.error)) {
      w.raw("null");  // not scored
    } else {
      w.number(f.error, n, "error");
    }
    if (!f.has_fit) {
      w.raw(", \"fit\": null");  // a lost frame the track gave no fit
    } else {
      w.raw(", \"fit\": {\"au\": ").units(f.fit.au, n);
      w.raw(", \"rotation_deg\": [").number(f.fit.pose.rx, n, "rotation").raw(", ");
      w.number(f.fit.pose.ry, n, "rotation").raw(", ").number(f.fit.pose.rz, n, "rotation");
      w.raw("], \"scale\": ").number(f.fit.pose.scale, n, "scale");
      w.raw(", \"translation_px\": [").number(f.fit.pose.tx, n, "translation").raw(", ");
      w.number(f.fit.pose.ty, n, "translation").raw("]}");
    }
    w.raw(", \"frame\": ").integer(f.frame);
    if (!std::isnan(f.lost_threshold)) w.raw(", \"lost_threshold\": ").number(f.lost_threshold, n, "lost threshold");
    if (!std::isnan(f.review)) w.raw(", \"review\": ").number(f.review, n, "review");  // only where checked
    w.raw(", \"source\": ").string(to_string(f.source));
    w.raw(", \"status\": ").string(to_string(f.status)).raw("}");
  }
  w.raw(p.frames.empty() ? "],\n" : "\n ],\n");
  w.raw(" \"media\": {\"frame_count\": ").integer(p.media_frame_count).raw(", \"hash\": ").string(p.media_hash);
  w.raw(", \"path\": ").string(p.media_path).raw("},\n");
  w.raw(" \"model\": {\"path\": ").string(p.model_path).raw(", \"sha256\": ").string(p.model_sha256).raw("},\n");
  if (p.view.present) {
    w.raw(" \"session\": {\"current_frame\": ").integer(p.view.current_frame).raw(", \"pins\": [");
    bool first = true;
    for (const auto& [frame, vertices] : p.view.pins) {
      w.raw(first ? "" : ", ").raw("{\"frame\": ").integer(frame).raw(", \"vertices\": [");
      for (size_t i = 0; i < vertices.size(); ++i) w.raw(i ? ", " : "").integer(vertices[i]);
      w.raw("]}");
      first = false;
    }
    w.raw("], \"range\": ").string(p.view.range).raw(", \"range_frames\": ").integer(p.view.range_frames)
        .raw(", \"stop_on_lost\": ").raw(p.view.stop_on_lost ? "true" : "false").raw("},\n");
  }
  w.raw(" \"sigma\": ").units(p.sigma, -1).raw(",\n");
  w.raw(" \"trained_models_dir\": ").string(p.trained_models_dir).raw("\n}\n");
  return w.take();
}

}  // namespace candide
