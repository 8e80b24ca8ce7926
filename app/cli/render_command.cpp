// `candide render`: the per-frame fits drawn over the media, headless (OSMesa, no display
// needed), to a video or a folder of PNGs. Styles: the wireframe coloured by status, the
// textured model (the face of a reference frame carried onto every fit, so a slipping track
// shows as a face that no longer matches the video), or both.
#include <chrono>
#include <iostream>
#include <map>
#include <memory>
#include <opencv2/imgproc.hpp>
#include <regex>

#include "cli/cli_support.h"
#include "cli/commands.h"
#include "candide/geometry/fit.h"
#include "candide/geometry/projection.h"
#include "candide/io/frame_table.h"
#include "candide/io/output_guard.h"
#include "candide/model/shape_basis.h"
#include "candide/io/wfm_reader.h"
#include "candide/render/frame_writer.h"
#include "candide/render/mesh_depth.h"
#include "candide/render/osmesa_context.h"
#include "candide/render/scene_renderer.h"
#include "candide/track/frame_source.h"
#include "candide/util/input_error.h"

namespace candide::cli {

namespace {
cv::Size parse_size(const std::string& text) {
  std::smatch m;
  static const std::regex pattern(R"(\s*(\d{1,5})\s*[xX×]\s*(\d{1,5})\s*)");
  if (!std::regex_match(text, m, pattern) || std::stoi(m[1]) < 1 || std::stoi(m[2]) < 1 || std::stoi(m[1]) > 8192 ||
      std::stoi(m[2]) > 8192)
    throw InputError("--size '" + text + "' is not a size like 640x480 (1 to 8192 each way).");
  return {std::stoi(m[1]), std::stoi(m[2])};
}

// Landmarks from media pixels to output pixels (both in pixel-centre coordinates).
Eigen::Matrix2Xd scaled(const Eigen::Matrix2Xd& p, double sx, double sy) {
  Eigen::Matrix2Xd q(2, p.cols());
  q.row(0) = (p.row(0).array() + 0.5) * sx - 0.5;
  q.row(1) = (p.row(1).array() + 0.5) * sy - 0.5;
  return q;
}

// A row of the table and its vertex columns (the file's: its σ is not in the table).
struct FitRow {
  const FrameRecord* rec = nullptr;
  const Eigen::Matrix2Xd* vertices = nullptr;
};

bool has_fit(const FitRow& r) { return r.vertices && r.vertices->cols() > 0; }

// The face that the textured style carries: a frame's image and its landmarks.
struct TextureSource {
  cv::Mat image;
  Eigen::Matrix2Xd points;
};

// Every row of the table by its frame (the reader keeps them in increasing frame order), each
// fitted one checked to have the model's vertex count.
std::map<int, FitRow> fits_by_frame(const FrameTable& table, const Model& model, const std::string& fits) {
  std::map<int, FitRow> by_frame;
  for (size_t i = 0; i < table.rows.size(); ++i) {
    const FitRow r{&table.rows[i], &table.vertices[i]};
    if (has_fit(r) && r.vertices->cols() != model.vertex_count())
      throw InputError(fits + " has " + std::to_string(r.vertices->cols()) + " landmarks per frame, but the model has " +
                       std::to_string(model.vertex_count()) + " vertices.");
    by_frame[r.rec->frame] = r;
  }
  return by_frame;
}

// The face the textured style carries: frame `wanted`'s (≥ 0), else the first key frame's,
// else the first fitted frame's.
TextureSource texture_source(FrameSource& media, const std::map<int, FitRow>& by_frame, int wanted,
                             const std::string& fits) {
  FitRow pick;
  if (wanted >= 0) {
    const auto it = by_frame.find(wanted);
    if (it != by_frame.end() && has_fit(it->second)) pick = it->second;
  } else {
    for (const auto& [frame, r] : by_frame) {
      if (!has_fit(r)) continue;
      if (!pick.rec) pick = r;  // the first fitted one, should no frame be a key
      if (r.rec->status == FrameStatus::key) {
        pick = r;
        break;
      }
    }
  }
  if (!pick.rec)
    throw InputError(wanted >= 0 ? "--texture-frame " + std::to_string(wanted) + " has no fit in " + fits + "."
                                 : fits + " has no fitted frame to take the texture from.");
  TextureSource s;
  if (!media.read(pick.rec->frame, s.image))
    throw InputError("Frame " + std::to_string(pick.rec->frame) + " of " + media.path() + " cannot be decoded.");
  s.points = *pick.vertices;
  return s;
}

// How a frame's fit is drawn: the styles chosen, the scale to the output, the carried face.
struct FitDrawing {
  SceneRenderer& renderer;
  const ShapeBasis& basis;
  double sx, sy;
  bool wire, textured, onion;
  WireStyle style;
  const TextureSource* face;
  GlTexture* face_texture;
};

// Frame f's fit over the picture already drawn (nothing when f has no fit).
void draw_fit(const FitDrawing& d, const std::map<int, FitRow>& by_frame, int f) {
  const auto it = by_frame.find(f);
  if (it == by_frame.end() || !has_fit(it->second)) return;
  const FrameRecord* rec = it->second.rec;
  const Eigen::Matrix2Xd points = scaled(*it->second.vertices, d.sx, d.sy);
  if (d.textured) {
    // Depth from the row's pose and AUs (σ is not in the table: the mean shape's depth).
    Eigen::VectorXd depth = Eigen::VectorXd::Zero(d.basis.vertex_count());
    if (rec->b.size() == kPoseParams + d.basis.free_count())
      depth = vertex_depth(pose_of(rec->b), d.basis.shape(rec->b.tail(d.basis.free_count())));
    d.renderer.draw_textured_model(*d.face_texture, d.face->points, points, depth);
  }
  if (d.wire) {
    const auto prev = by_frame.find(f - 1);
    if (d.onion && prev != by_frame.end() && has_fit(prev->second))
      d.renderer.draw_onion_skin(scaled(*prev->second.vertices, d.sx, d.sy), prev->second.rec->status, d.style);
    d.renderer.draw_wireframe(points, rec->status, d.style);
  }
}

// Frames `range` of the media, each scaled to `out_size` with its fit drawn over it, written
// to `output` (complete only at the end), with a progress bar and the time per frame.
void render_frames(FrameSource& media, const FrameRange& range, cv::Size out_size, const FitDrawing& d,
                   const std::map<int, FitRow>& by_frame, const std::string& output) {
  FrameWriter writer(output, media.fps(), out_size);
  auto progress = std::make_unique<ProgressBar>("render");
  const auto start = std::chrono::steady_clock::now();
  cv::Mat frame, sized, picture;
  int done = 0;
  const int total = range.end >= 0 ? range.end - range.begin : -1;
  for (int f = range.begin; range.end < 0 || f < range.end; ++f) {
    if (!media.read(f, frame)) {
      if (range.end < 0) break;  // unknown length: the end of the media
      throw InputError(frame_read_failure(media, f));
    }
    if (frame.size() != out_size)
      cv::resize(frame, sized, out_size, 0, 0, cv::INTER_AREA);
    else
      sized = frame;
    d.renderer.begin_frame(out_size);
    d.renderer.draw_frame(sized);
    draw_fit(d, by_frame, f);
    d.renderer.read_back(picture);
    writer.write(picture, f);
    ++done;
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    progress->update(done, total > 0 ? total : done, done / std::max(seconds, 1e-9));
  }
  writer.finish();  // the output appears only now, complete
  progress.reset();  // ends the bar's line before the summary
  const double ms = 1e3 * std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << "rendered " << done << " frames to " << output << " (" << (done ? ms / done : 0.0) << " ms per frame)\n";
}

struct RenderOptions {
  std::string media, fits, output, frames = "0:", style = "wireframe", size, model;
  int texture_frame = -1;
  bool onion = false;
};

int run_render(const RenderOptions& o) {
  auto media = open_frame_source(o.media);
  const FrameTable table = read_frame_table(o.fits);
  const std::string model_path = resolve_model_path(o.model);
  const Model model = read_model_file(model_path);
  const bool to_folder = !o.output.empty() && o.output.back() == '/';
  check_output(o.output, {o.media, o.fits, model_path}, "-o", to_folder ? OutputKind::folder : OutputKind::file);
  check_fits_match_media(table, o.fits, media->frame_count(), o.media);
  const std::map<int, FitRow> by_frame = fits_by_frame(table, model, o.fits);
  const FrameRange range = clip(parse_frame_range(o.frames), media->frame_count());
  const cv::Size media_size = media->size();
  const cv::Size out_size = o.size.empty() ? media_size : parse_size(o.size);
  const double sx = double(out_size.width) / media_size.width, sy = double(out_size.height) / media_size.height;
  const bool wire = o.style != "textured", textured = o.style != "wireframe";
  const ShapeBasis basis(model, table.au_codes);  // for the textured style's depth

  try {
    pin_deterministic_gl_driver();  // the same frames on every run
    OsmesaContext context;
    SceneRenderer renderer(model);
    TextureSource face;
    GlTexture face_texture;
    if (textured) {
      face = texture_source(*media, by_frame, o.texture_frame, o.fits);
      face_texture.upload(face.image);
    }
    const WireStyle style = wire_style_for(out_size);
    const FitDrawing drawing{renderer, basis, sx, sy, wire, textured, o.onion, style, &face, &face_texture};
    render_frames(*media, range, out_size, drawing, by_frame, o.output);
  } catch (const RenderError& e) {
    throw InputError(std::string("Cannot render: ") + e.what());
  }
  return 0;
}

}  // namespace

Runner add_render_command(CLI::App& app) {
  auto o = std::make_shared<RenderOptions>();
  CLI::App* cmd = app.add_subcommand("render", "Draw the per-frame fits over a video or image folder, headless.");
  cmd->add_option("MEDIA", o->media, "Video file or folder of images")->required();
  cmd->add_option("--fits", o->fits, "Per-frame CSV (from candide track)")->required();
  cmd->add_option("--frames", o->frames, "Frames A:B to render (A included, B not; default all)")->capture_default_str();
  cmd->add_option("--style", o->style, "wireframe, textured or both")
      ->check(CLI::IsMember({"wireframe", "textured", "both"}))
      ->capture_default_str();
  cmd->add_option("--size", o->size, "Output size WxH (default: the media's)");
  cmd->add_option("--texture-frame", o->texture_frame, "Frame whose face the textured style uses (default: first key)");
  cmd->add_flag("--onion", o->onion, "Also draw the previous frame's fit, faint");
  cmd->add_option("--model", o->model, "Candide-3 .wfm file (default: $CANDIDE_MODEL or assets/candide3.wfm)");
  cmd->add_option("-o,--output", o->output, "Video to write (.mp4), or a folder ending in / for PNG frames")->required();
  return [o]() { return run_render(*o); };
}

}  // namespace candide::cli
