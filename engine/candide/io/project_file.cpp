#include "candide/io/project_file.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <exception>
#include <optional>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <string_view>

#include "candide/core/adapter_names.h"
#include "candide/io/atomic_file.h"
#include "candide/io/fit_json.h"
#include "candide/io/project_fast_scan.h"
#include "candide/util/input_error.h"
#include "candide/util/text.h"

namespace candide {

using nlohmann::json;
namespace fs = std::filesystem;

// ---- SHA-256 (FIPS 180-4). Small and local: the project needs only file identities, and
// no crypto library is among the project's dependencies.
namespace {
class Sha256 {
 public:
  void update(const unsigned char* p, size_t n) {
    for (size_t i = 0; i < n; ++i) {
      block_[fill_++] = p[i];
      if (fill_ == 64) compress(), fill_ = 0;
    }
    bits_ += 8ull * n;
  }
  std::string hex() {
    const uint64_t bits = bits_;
    unsigned char pad = 0x80;
    update(&pad, 1);
    pad = 0;
    while (fill_ != 56) update(&pad, 1);
    unsigned char len[8];
    for (int i = 0; i < 8; ++i) len[i] = static_cast<unsigned char>(bits >> (56 - 8 * i));
    update(len, 8);
    static const char* digits = "0123456789abcdef";
    std::string out;
    for (uint32_t w : h_)
      for (int s = 28; s >= 0; s -= 4) out += digits[(w >> s) & 15];
    return out;
  }

 private:
  static uint32_t rotr(uint32_t x, int n) { return (x >> n) | (x << (32 - n)); }
  void compress() {
    static const uint32_t k[64] = {
        0x428a2f98, 0x71374491, 0xb5c0fbcf, 0xe9b5dba5, 0x3956c25b, 0x59f111f1, 0x923f82a4, 0xab1c5ed5,
        0xd807aa98, 0x12835b01, 0x243185be, 0x550c7dc3, 0x72be5d74, 0x80deb1fe, 0x9bdc06a7, 0xc19bf174,
        0xe49b69c1, 0xefbe4786, 0x0fc19dc6, 0x240ca1cc, 0x2de92c6f, 0x4a7484aa, 0x5cb0a9dc, 0x76f988da,
        0x983e5152, 0xa831c66d, 0xb00327c8, 0xbf597fc7, 0xc6e00bf3, 0xd5a79147, 0x06ca6351, 0x14292967,
        0x27b70a85, 0x2e1b2138, 0x4d2c6dfc, 0x53380d13, 0x650a7354, 0x766a0abb, 0x81c2c92e, 0x92722c85,
        0xa2bfe8a1, 0xa81a664b, 0xc24b8b70, 0xc76c51a3, 0xd192e819, 0xd6990624, 0xf40e3585, 0x106aa070,
        0x19a4c116, 0x1e376c08, 0x2748774c, 0x34b0bcb5, 0x391c0cb3, 0x4ed8aa4a, 0x5b9cca4f, 0x682e6ff3,
        0x748f82ee, 0x78a5636f, 0x84c87814, 0x8cc70208, 0x90befffa, 0xa4506ceb, 0xbef9a3f7, 0xc67178f2};
    uint32_t w[64];
    for (int i = 0; i < 16; ++i)
      w[i] = uint32_t(block_[4 * i]) << 24 | uint32_t(block_[4 * i + 1]) << 16 | uint32_t(block_[4 * i + 2]) << 8 |
             uint32_t(block_[4 * i + 3]);
    for (int i = 16; i < 64; ++i) {
      const uint32_t s0 = rotr(w[i - 15], 7) ^ rotr(w[i - 15], 18) ^ (w[i - 15] >> 3);
      const uint32_t s1 = rotr(w[i - 2], 17) ^ rotr(w[i - 2], 19) ^ (w[i - 2] >> 10);
      w[i] = w[i - 16] + s0 + w[i - 7] + s1;
    }
    std::array<uint32_t, 8> v = h_;
    for (int i = 0; i < 64; ++i) {
      const uint32_t S1 = rotr(v[4], 6) ^ rotr(v[4], 11) ^ rotr(v[4], 25);
      const uint32_t ch = (v[4] & v[5]) ^ (~v[4] & v[6]);
      const uint32_t t1 = v[7] + S1 + ch + k[i] + w[i];
      const uint32_t S0 = rotr(v[0], 2) ^ rotr(v[0], 13) ^ rotr(v[0], 22);
      const uint32_t maj = (v[0] & v[1]) ^ (v[0] & v[2]) ^ (v[1] & v[2]);
      const uint32_t t2 = S0 + maj;
      v = {t1 + t2, v[0], v[1], v[2], v[3] + t1, v[4], v[5], v[6]};
    }
    for (int i = 0; i < 8; ++i) h_[i] += v[i];
  }
  std::array<uint32_t, 8> h_{0x6a09e667, 0xbb67ae85, 0x3c6ef372, 0xa54ff53a,
                             0x510e527f, 0x9b05688c, 0x1f83d9ab, 0x5be0cd19};
  unsigned char block_[64] = {};
  size_t fill_ = 0;
  uint64_t bits_ = 0;
};

// Hashes at most `limit` bytes of a file (all when limit is 0).
std::string hash_file(const std::string& path, size_t limit) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("Cannot read '" + path + "' to hash it.");
  Sha256 h;
  std::vector<char> buf(1 << 16);
  size_t total = 0;
  while (in && (limit == 0 || total < limit)) {
    const size_t want = limit == 0 ? buf.size() : std::min(buf.size(), limit - total);
    in.read(buf.data(), static_cast<std::streamsize>(want));
    const auto got = static_cast<size_t>(in.gcount());
    if (got == 0) break;
    h.update(reinterpret_cast<const unsigned char*>(buf.data()), got);
    total += got;
  }
  return h.hex();
}
}  // namespace

std::string sha256_hex(const std::string& bytes) {
  Sha256 h;
  h.update(reinterpret_cast<const unsigned char*>(bytes.data()), bytes.size());
  return h.hex();
}

std::string sha256_of_file(const std::string& path) { return hash_file(path, 0); }

std::string media_content_hash(const std::string& path) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) {
    std::vector<std::string> lines;
    for (const auto& e : fs::directory_iterator(path, ec))
      if (e.is_regular_file(ec)) lines.push_back(e.path().filename().string() + ":" + std::to_string(e.file_size(ec)));
    std::sort(lines.begin(), lines.end());
    std::string all;
    for (const auto& l : lines) all += l + "\n";
    return "sha256-names:" + sha256_hex(all);
  }
  const auto size = fs::file_size(path, ec);
  if (ec) throw InputError("Cannot read '" + path + "' to hash it.");
  return "sha256-1mib:" + hash_file(path, 1 << 20) + ":" + std::to_string(size);
}

bool is_project_path(const std::string& path) {
  const std::string ext = fs::path(path).extension().string();
  return ext == ".json" || ext == ".JSON";
}

// ---- writing (project_to_json_text is in project_writer.cpp)

void save_project(const std::string& path, const Project& project) {
  std::string text;
  try {
    text = project_to_json_text(project);
  } catch (const InputError& e) {
    std::string why = e.what();
    if (!why.empty()) why[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(why[0])));
    throw InputError("The project '" + path + "' was not saved: " + why);
  }
  write_file_atomically(path, text, /*keep_backup=*/true);
}

// ---- reading, every field checked

namespace {
struct Reader {
  std::string where;
  [[noreturn]] void fail(const std::string& what) const {
    throw InputError("The project '" + where + "' " + what + ".");
  }
  // One lookup per field (find, not contains + at): a 100 000-frame project has millions.
  const json& field(const json& o, const char* name, const std::string& in) const {
    if (!o.is_object()) fail("has no '" + in + name + "'");
    const auto it = o.find(name);
    if (it == o.end()) fail("has no '" + in + name + "'");
    return *it;
  }
  std::string text(const json& o, const char* name, const std::string& in) const {
    const json& v = field(o, name, in);
    if (!v.is_string()) fail("has a '" + in + name + "' that is not a string");
    return v.get<std::string>();
  }
  double number(const json& v, const std::string& name) const {
    if (!v.is_number()) fail("has a '" + name + "' that is not a number");
    const double d = v.get<double>();
    if (!std::isfinite(d)) fail("has a '" + name + "' that is not finite");
    return d;
  }
  int integer(const json& o, const char* name, const std::string& in) const {
    const json& v = field(o, name, in);
    // get<int> of 4294967296 would wrap to 0: anything outside int is not an integer here.
    const bool fits = v.is_number_unsigned() ? v.get<uint64_t>() <= uint64_t(INT32_MAX)
                                             : v.is_number_integer() && v.get<int64_t>() >= INT32_MIN &&
                                                   v.get<int64_t>() <= INT32_MAX;
    if (!fits) fail("has a '" + in + name + "' that is not an integer");
    return v.get<int>();
  }
};

// The GUI's "session" block (ProjectView); frames and the current frame are checked against
// the media once its frame count is known (media_frame_count is read before this).
void read_view(const Reader& r, const json& v, Project& p) {
  if (!v.is_object()) r.fail("has a 'session' that is not an object");
  ProjectView& view = p.view;
  view.present = true;
  const auto in_media = [&](int f) { return f >= 0 && (p.media_frame_count <= 0 || f < p.media_frame_count); };
  view.current_frame = r.integer(v, "current_frame", "session.");
  if (!in_media(view.current_frame)) r.fail("has a session.current_frame outside the media");
  view.range = r.text(v, "range", "session.");
  if (view.range != "frames" && view.range != "next_key" && view.range != "end")
    r.fail("has a session.range '" + view.range + "' that is not frames, next_key or end");
  view.range_frames = r.integer(v, "range_frames", "session.");
  if (view.range_frames < 1) r.fail("has a session.range_frames below 1");
  // Optional: projects saved before the GUI offered the choice re-detect, as it does now.
  if (const auto s = v.find("stop_on_lost"); s != v.end()) {
    if (!s->is_boolean()) r.fail("has a session.stop_on_lost that is not true or false");
    view.stop_on_lost = s->get<bool>();
  }
  const json& pins = r.field(v, "pins", "session.");
  if (!pins.is_array()) r.fail("has a session.pins that is not an array");
  for (const json& pin : pins) {
    const int f = r.integer(pin, "frame", "session.pins[].");
    if (!in_media(f)) r.fail("pins vertices on frame " + std::to_string(f) + ", outside the media");
    const json& vertices = r.field(pin, "vertices", "session.pins[].");
    if (!vertices.is_array()) r.fail("has a session.pins[].vertices that is not an array");
    std::vector<int>& out = view.pins[f];
    for (const json& vertex : vertices) {
      const json one = {{"v", vertex}};
      const int n = r.integer(one, "v", "session.pins[].vertices ");
      if (n < 0) r.fail("pins a negative vertex number");
      out.push_back(n);
    }
  }
}

// The first element of "frames" that is refused: its place, whether its number was read
// (its range and repetition are checked first, as a whole-DOM reader would), and why.
struct FrameProblem {
  size_t index = 0;
  bool has_number = false;
  std::exception_ptr error;
};

// One element of "frames", checked field by field into `pf`; its number's range and
// repetition are checked later, once the media's frame count is known (it comes after
// "frames" in the file). Returns false, filling `problem`, when refused.
bool read_frame(const Reader& r, const json& f, ProjectFrame& pf, FrameProblem& problem) {
  try {
    pf.frame = r.integer(f, "frame", "frames[].");
    problem.has_number = true;
    const std::string at = "frame " + std::to_string(pf.frame);
    const std::string at_dot = at + ".";
    const std::string status = r.text(f, "status", at_dot);
    try {
      pf.status = frame_status_from_string(status);
    } catch (const InputError&) {
      r.fail("gives " + at + " an unknown status '" + status + "'");
    }
    const std::string source = r.text(f, "source", at_dot);
    const std::optional<RecordSource> parsed = parse_record_source(source);
    if (!parsed) r.fail("gives " + at + " an unknown source '" + to_utf8(source.substr(0, 40)) + "'");
    pf.source = *parsed;
    const json& e = r.field(f, "error", at_dot);
    if (!e.is_null()) pf.error = r.number(e, at + ".error");
    if (const auto it = f.find("review"); it != f.end() && !it->is_null()) {
      pf.review = r.number(*it, at + ".review");
      if (pf.review < 0) r.fail("gives " + at + " a negative review distance");
    }
    if (const auto it = f.find("lost_threshold"); it != f.end() && !it->is_null()) {
      pf.lost_threshold = r.number(*it, at + ".lost_threshold");
      if (!(pf.lost_threshold > 0) || !std::isfinite(pf.lost_threshold))
        r.fail("gives " + at + " a lost threshold that is not a positive finite number");
    }
    // fit_from_json's own sentence, naming the project and the frame. Only a lost frame may
    // have none (null): the track decided it but found nothing to fit.
    const json& fit = r.field(f, "fit", at_dot);
    if (fit.is_null()) {
      if (pf.status != FrameStatus::lost) r.fail("gives " + at + " no fit, but only a lost frame may have none");
      pf.has_fit = false;
    } else {
      pf.fit = fit_from_json(fit, r.where + " " + at);
    }
    return true;
  } catch (...) {  // rethrown when its turn comes, after the header's checks
    problem.error = std::current_exception();
    return false;
  }
}

}  // namespace

// The checks of a parsed project: `j` is the document without the elements of "frames"
// (which must still be an array), `frames` those elements in file order (moved into the
// project), `problem` the first refused one if any. Messages and their order are those of
// checking a whole DOM: the header's problems first, then the frames' in order.
static Project checked_project(const Reader& r, const json& j, std::vector<ProjectFrame>& frames,
                               const std::optional<FrameProblem>& problem) {
  if (!j.is_object()) r.fail("is not a JSON object");
  Project p;
  const int version = r.integer(j, "format_version", "");
  if (version != Project::kFormatVersion)
    r.fail("has format version " + std::to_string(version) + ", but this build reads version " +
           std::to_string(Project::kFormatVersion));

  const json& media = r.field(j, "media", "");
  p.media_path = r.text(media, "path", "media.");
  p.media_frame_count = r.integer(media, "frame_count", "media.");
  if (p.media_frame_count < 0) r.fail("has a negative media.frame_count");
  p.media_hash = r.text(media, "hash", "media.");

  const json& model = r.field(j, "model", "");
  p.model_path = r.text(model, "path", "model.");
  p.model_sha256 = r.text(model, "sha256", "model.");
  const bool hex64 = p.model_sha256.size() == 64 &&
                     std::all_of(p.model_sha256.begin(), p.model_sha256.end(),
                                 [](char c) { return std::isxdigit(static_cast<unsigned char>(c)) != 0; });
  if (!p.model_sha256.empty() && !hex64) r.fail("has a model.sha256 that is not 64 hex digits");

  if (j.contains("sigma")) {
    const json& s = j.at("sigma");
    if (!s.is_object()) r.fail("has a 'sigma' that is not an object of unit: value");
    for (auto it = s.begin(); it != s.end(); ++it) p.sigma[it.key()] = r.number(it.value(), "sigma." + it.key());
  }

  const json& adapter = r.field(j, "adapter", "");
  const std::string method = r.text(adapter, "method", "adapter.");
  if (const auto m = parse_method(method)) {
    p.adapter.method = *m;
  } else {
    r.fail("names an unknown adapter '" + method + "' (aam, exhaustive or decoupled)");
  }
  p.adapter.error = r.text(adapter, "error", "adapter.");
  if (p.adapter.error != "pca" && p.adapter.error != "previous")
    r.fail("names an unknown error '" + p.adapter.error + "' (pca or previous)");
  if (adapter.contains("search")) {
    p.adapter.search = r.text(adapter, "search", "adapter.");
    if (p.adapter.search != "default" && p.adapter.search != "paper")
      r.fail("names an unknown search '" + p.adapter.search + "' (default or paper)");
  }
  if (adapter.contains("decoupled")) {
    const json& d = adapter.at("decoupled");
    if (!d.is_object()) r.fail("has an adapter.decoupled that is not an object");
    if (d.contains("features")) p.adapter.features = r.integer(d, "features", "adapter.decoupled.");
    if (d.contains("ransac_iterations"))
      p.adapter.ransac_iterations = r.integer(d, "ransac_iterations", "adapter.decoupled.");
    if (d.contains("ransac_threshold_px"))
      p.adapter.ransac_threshold_px = r.number(d.at("ransac_threshold_px"), "adapter.decoupled.ransac_threshold_px");
    if (d.contains("texture_term")) {
      if (!d.at("texture_term").is_boolean()) r.fail("has an adapter.decoupled.texture_term that is not true or false");
      p.adapter.texture_term = d.at("texture_term").get<bool>();
    }
    if (p.adapter.features < 4 || p.adapter.features > 2000)
      r.fail("has an adapter.decoupled.features outside 4…2000");
    if (p.adapter.ransac_iterations < 1 || p.adapter.ransac_iterations > 100000)
      r.fail("has an adapter.decoupled.ransac_iterations outside 1…100000");
    if (!(p.adapter.ransac_threshold_px > 0)) r.fail("has an adapter.decoupled.ransac_threshold_px that is not positive");
  }
  if (adapter.contains("free_units")) {
    const json& u = adapter.at("free_units");
    if (!u.is_array()) r.fail("has an adapter.free_units that is not an array of unit names");
    for (const auto& name : u) {
      if (!name.is_string()) r.fail("has an adapter.free_units entry that is not a string");
      p.adapter.free_units.push_back(name.get<std::string>());
    }
  }
  if (j.contains("trained_models_dir")) p.trained_models_dir = r.text(j, "trained_models_dir", "");
  if (j.contains("session")) read_view(r, j.at("session"), p);

  // "frames" is still in the DOM, emptied of the elements taken above.
  const json& frames_member = r.field(j, "frames", "");
  if (!frames_member.is_array()) r.fail("has a 'frames' that is not an array");
  std::vector<char> seen(static_cast<size_t>(p.media_frame_count), 0);
  std::set<int> seen_unbounded;  // a project of unknown length (frame_count 0)
  const size_t checked = problem ? problem->index + 1 : frames.size();
  for (size_t i = 0; i < checked; ++i) {
    const bool refused_here = problem && problem->index == i;
    if (!refused_here || problem->has_number) {
      const int f = frames[i].frame;
      if (f < 0 || (p.media_frame_count > 0 && f >= p.media_frame_count))
        r.fail("has frame " + std::to_string(f) + ", outside the media's " + std::to_string(p.media_frame_count) +
               " frames");
      const bool repeated = p.media_frame_count > 0 ? seen[f]++ != 0 : !seen_unbounded.insert(f).second;
      if (repeated) r.fail("lists frame " + std::to_string(f) + " twice");
    }
    if (refused_here) std::rethrow_exception(problem->error);
  }
  p.frames = std::move(frames);
  if (!std::is_sorted(p.frames.begin(), p.frames.end(), [](const auto& a, const auto& b) { return a.frame < b.frame; }))
    std::sort(p.frames.begin(), p.frames.end(), [](const auto& a, const auto& b) { return a.frame < b.frame; });
  return p;
}

// Two ways in, one set of checks. A project as our writer (or any tidy JSON writer) leaves
// it takes the one-pass scan (io/project_fast_scan.h): no DOM, about 3× faster on a
// 100 000-frame project. Anything else is parsed by nlohmann with a callback that hands over
// each element of "frames" as soon as it is complete and drops its DOM, so even then the
// whole document is never held as a DOM.
Project project_from_json_view(std::string_view text, const std::string& where) {
  const Reader r{where};
  {
    json header;
    std::vector<ProjectFrame> frames;
    if (scan_project_text(text, header, frames)) return checked_project(r, header, frames, std::nullopt);
  }
  std::vector<ProjectFrame> read;
  std::optional<FrameProblem> problem;
  std::string top_key;
  bool in_frames = false;
  const json::parser_callback_t take_frames = [&](int depth, json::parse_event_t event, json& parsed) {
    if (depth == 1) {
      if (event == json::parse_event_t::key) {
        top_key = parsed.get<std::string>();
      } else if (event == json::parse_event_t::array_start && top_key == "frames") {
        in_frames = true;
        read.clear();  // a repeated "frames": the last one counts, as in a DOM
        problem.reset();
      } else if (event == json::parse_event_t::array_end) {
        in_frames = false;
      }
      return true;
    }
    if (depth == 2 && in_frames &&
        (event == json::parse_event_t::object_end || event == json::parse_event_t::array_end ||
         event == json::parse_event_t::value)) {
      FrameProblem why;
      why.index = read.size();
      read.emplace_back();
      if (!read_frame(r, parsed, read.back(), why) && !problem) problem = why;
      return false;  // not kept in the DOM
    }
    return true;
  };
  json j;
  try {
    j = json::parse(text.begin(), text.end(), take_frames);
  } catch (const json::parse_error& e) {
    r.fail("is not valid JSON (byte " + std::to_string(e.byte) + ")");
  } catch (const json::exception&) {  // out_of_range: a number too large for a double (1e999)
    r.fail("is not valid JSON (a number is too large)");
  }
  return checked_project(r, j, read, problem);
}

Project project_from_json_text(const std::string& text, const std::string& where) {
  return project_from_json_view(text, where);
}

// The file is mapped rather than copied into a string: copying a 50 MB project cost about
// as much as scanning it. Saves replace the file by a rename (io/atomic_file.h), so the
// mapped file is never changed under the reader. Anything unusual (a folder, no access, an
// empty or special file) goes through read_text_file, whose sentences name the problem.
Project load_project(const std::string& path) {
  std::error_code ec;
  const int fd = fs::is_regular_file(path, ec) ? ::open(path.c_str(), O_RDONLY | O_CLOEXEC) : -1;
  struct stat st {};
  if (fd < 0 || ::fstat(fd, &st) != 0 || st.st_size <= 0) {
    if (fd >= 0) ::close(fd);
    return project_from_json_text(read_text_file(path, "project"), path);
  }
  const auto size = static_cast<size_t>(st.st_size);
  void* map = ::mmap(nullptr, size, PROT_READ, MAP_PRIVATE, fd, 0);
  ::close(fd);
  if (map == MAP_FAILED) return project_from_json_text(read_text_file(path, "project"), path);
  struct Unmap {
    void* at;
    size_t n;
    ~Unmap() { ::munmap(at, n); }
  } unmap{map, size};
  ::madvise(map, size, MADV_SEQUENTIAL);
  return project_from_json_view(std::string_view(static_cast<const char*>(map), size), path);
}

std::string trained_models_path(const Project& project, const std::string& project_path) {
  if (project.trained_models_dir.empty()) return {};
  const fs::path dir(project.trained_models_dir);
  if (dir.is_absolute()) return dir.string();
  return (fs::absolute(project_path).parent_path() / dir).lexically_normal().string();
}

}  // namespace candide
