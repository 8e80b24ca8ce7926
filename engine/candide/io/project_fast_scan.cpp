#include "candide/io/project_fast_scan.h"

#include <charconv>
#include <cmath>
#include <cstring>
#include <optional>

namespace candide {
namespace {

constexpr double kMaxFitMagnitude = 1e6;  // fit_from_json refuses larger values

// A cursor over the text; every method returns false where the fast path gives up.
class Scanner {
 public:
  explicit Scanner(std::string_view t) : p_(t.data()), end_(t.data() + t.size()) {}

  void space() {
    while (p_ != end_ && (*p_ == ' ' || *p_ == '\n' || *p_ == '\r' || *p_ == '\t')) ++p_;
  }
  bool at(char c) {
    space();
    return p_ != end_ && *p_ == c;
  }
  bool eat(char c) {
    if (!at(c)) return false;
    ++p_;
    return true;
  }
  bool done() {
    space();
    return p_ == end_;
  }
  // A string of printable ASCII without escapes (all the project's keys, statuses, sources
  // and unit names); anything else is the checked reader's.
  bool string(std::string_view& out) {
    if (!eat('"')) return false;
    const char* start = p_;
    while (p_ != end_ && *p_ != '"') {
      const auto c = static_cast<unsigned char>(*p_);
      if (c < 0x20 || c >= 0x80 || c == '\\') return false;
      ++p_;
    }
    if (p_ == end_) return false;
    out = std::string_view(start, static_cast<size_t>(p_ - start));
    ++p_;
    return true;
  }
  // A JSON number (the grammar checked, as from_chars alone would take "01" or "1."),
  // correctly rounded as nlohmann's reader rounds it.
  bool number(double& out, bool* integral = nullptr) {
    space();
    const char* s = p_;
    const char* q = p_;
    if (q != end_ && *q == '-') ++q;
    if (q == end_ || !digit(*q)) return false;
    if (*q == '0') {
      ++q;
    } else {
      while (q != end_ && digit(*q)) ++q;
    }
    bool is_int = true;
    if (q != end_ && *q == '.') {
      is_int = false;
      ++q;
      if (q == end_ || !digit(*q)) return false;
      while (q != end_ && digit(*q)) ++q;
    }
    if (q != end_ && (*q == 'e' || *q == 'E')) {
      is_int = false;
      ++q;
      if (q != end_ && (*q == '+' || *q == '-')) ++q;
      if (q == end_ || !digit(*q)) return false;
      while (q != end_ && digit(*q)) ++q;
    }
    const auto r = std::from_chars(s, q, out);
    if (r.ec != std::errc() || r.ptr != q || !std::isfinite(out)) return false;
    if (integral) *integral = is_int;
    p_ = q;
    return true;
  }
  bool literal(const char* word) {
    space();
    const size_t n = std::strlen(word);
    if (static_cast<size_t>(end_ - p_) < n || std::memcmp(p_, word, n) != 0) return false;
    p_ += n;
    return true;
  }
  // Skips one JSON value, just far enough to find its end: the caller parses the span
  // strictly (a span that is not JSON sends the text to the checked reader).
  bool skip_value() {
    space();
    if (p_ == end_) return false;
    if (*p_ == '"') return skip_string();
    if (*p_ != '{' && *p_ != '[') {
      const char* s = p_;
      while (p_ != end_ && !stop(*p_) && !is_space(*p_)) ++p_;
      return p_ != s;
    }
    int depth = 0;
    while (p_ != end_) {
      const char c = *p_;
      if (c == '"') {
        if (!skip_string()) return false;
        continue;
      }
      if (c == '{' || c == '[') {
        ++depth;
      } else if ((c == '}' || c == ']') && --depth == 0) {
        ++p_;
        return true;
      }
      ++p_;
    }
    return false;
  }
  const char* pos() const { return p_; }

 private:
  bool skip_string() {
    ++p_;
    while (p_ != end_ && *p_ != '"') p_ += (*p_ == '\\' && p_ + 1 != end_) ? 2 : 1;
    if (p_ == end_) return false;
    ++p_;
    return true;
  }
  static bool digit(char c) { return c >= '0' && c <= '9'; }
  static bool is_space(char c) { return c == ' ' || c == '\n' || c == '\r' || c == '\t'; }
  static bool stop(char c) { return c == ',' || c == '}' || c == ']'; }
  const char* p_;
  const char* end_;
};

bool fit_number(Scanner& s, double& v) { return s.number(v) && std::abs(v) <= kMaxFitMagnitude; }

bool numbers(Scanner& s, double* out, int n) {
  if (!s.eat('[')) return false;
  for (int i = 0; i < n; ++i)
    if ((i > 0 && !s.eat(',')) || !fit_number(s, out[i])) return false;
  return s.eat(']');
}

bool units(Scanner& s, std::map<std::string, double>& out) {
  if (!s.eat('{')) return false;
  if (s.eat('}')) return true;
  do {
    std::string_view name;
    double v = 0;
    if (!s.string(name) || !s.eat(':') || !fit_number(s, v)) return false;
    if (!out.emplace(std::string(name), v).second) return false;  // repeated: the checked reader's
  } while (s.eat(','));
  return s.eat('}');
}

bool fit(Scanner& s, Fit& f) {
  if (!s.eat('{')) return false;
  bool rot = false, trans = false, scale = false, au = false, su = false;
  double r[3], t[2];
  if (!s.at('}')) do {
      std::string_view key;
      if (!s.string(key) || !s.eat(':')) return false;
      if (key == "rotation_deg" && !rot) {
        rot = numbers(s, r, 3);
        if (!rot) return false;
      } else if (key == "translation_px" && !trans) {
        trans = numbers(s, t, 2);
        if (!trans) return false;
      } else if (key == "scale" && !scale) {
        if (!fit_number(s, f.pose.scale) || f.pose.scale <= 0) return false;
        scale = true;
      } else if (key == "au" && !au) {
        if (!units(s, f.au)) return false;
        au = true;
      } else if (key == "su" && !su) {
        if (!units(s, f.su)) return false;
        su = true;
      } else {
        return false;
      }
    } while (s.eat(','));
  if (!s.eat('}') || !rot || !trans || !scale) return false;
  f.pose.rx = r[0], f.pose.ry = r[1], f.pose.rz = r[2], f.pose.tx = t[0], f.pose.ty = t[1];
  return true;
}

bool frame(Scanner& s, ProjectFrame& pf) {
  if (!s.eat('{')) return false;
  bool number = false, status = false, source = false, error = false, has_fit = false, review = false,
       threshold = false;
  if (!s.at('}')) do {
      std::string_view key;
      if (!s.string(key) || !s.eat(':')) return false;
      if (key == "frame" && !number) {
        double v = 0;
        bool integral = false;
        if (!s.number(v, &integral) || !integral || v < -2147483648.0 || v > 2147483647.0) return false;
        pf.frame = static_cast<int>(v);
        number = true;
      } else if (key == "status" && !status) {
        std::string_view word;
        if (!s.string(word)) return false;
        const std::optional<FrameStatus> parsed = parse_frame_status(word);
        if (!parsed) return false;  // the checked reader names the unknown status
        pf.status = *parsed;
        status = true;
      } else if (key == "source" && !source) {
        std::string_view word;
        if (!s.string(word)) return false;
        const std::optional<RecordSource> parsed = parse_record_source(word);
        if (!parsed) return false;  // the checked reader names the unknown source
        pf.source = *parsed;
        source = true;
      } else if (key == "error" && !error) {
        if (!s.literal("null") && !s.number(pf.error)) return false;
        error = true;
      } else if (key == "review" && !review) {  // written only where the review check ran
        if (!s.literal("null") && (!s.number(pf.review) || pf.review < 0)) return false;
        review = true;
      } else if (key == "lost_threshold" && !threshold) {  // written only where a run scored the fit
        if (!s.literal("null") && (!s.number(pf.lost_threshold) || !(pf.lost_threshold > 0) || !std::isfinite(pf.lost_threshold)))
          return false;
        threshold = true;
      } else if (key == "fit" && !has_fit) {
        if (s.literal("null")) pf.has_fit = false;  // a lost frame without a fit
        else if (!fit(s, pf.fit)) return false;
        has_fit = true;
      } else {
        return false;
      }
    } while (s.eat(','));
  // A frame without a fit that is not lost: the checked reader says so.
  return s.eat('}') && number && status && source && error && has_fit && (pf.has_fit || pf.status == FrameStatus::lost);
}

}  // namespace

bool scan_project_text(std::string_view text, nlohmann::json& header, std::vector<ProjectFrame>& frames) {
  Scanner s(text);
  header = nlohmann::json::object();
  frames.clear();
  bool have_frames = false;
  if (!s.eat('{')) return false;
  if (!s.at('}')) do {
      std::string_view key;
      if (!s.string(key) || !s.eat(':')) return false;
      if (key == "frames") {
        if (have_frames || !s.eat('[')) return false;
        have_frames = true;
        frames.reserve(text.size() / 400);
        if (!s.at(']')) do {
            ProjectFrame pf;
            if (!frame(s, pf)) return false;
            frames.push_back(std::move(pf));
          } while (s.eat(','));
        if (!s.eat(']')) return false;
        header["frames"] = nlohmann::json::array();
      } else {
        if (header.contains(std::string(key))) return false;
        s.space();
        const char* start = s.pos();
        if (!s.skip_value()) return false;
        nlohmann::json value = nlohmann::json::parse(start, s.pos(), nullptr, /*allow_exceptions=*/false);
        if (value.is_discarded()) return false;
        header[std::string(key)] = std::move(value);
      }
    } while (s.eat(','));
  return s.eat('}') && s.done() && have_frames;
}

}  // namespace candide
