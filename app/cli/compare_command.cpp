// `candide compare A.png B.png`: how far two pictures are apart (largest and mean absolute
// difference per channel value, PSNR), exiting 1 when the largest is past --tolerance — the
// check a CI pipeline runs on rendered regressions.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "cli/commands.h"
#include "candide/io/codecs_module.h"
#include "candide/io/image_file.h"
#include "candide/io/output_guard.h"
#include "candide/render/image_compare.h"
#include "candide/util/input_error.h"

namespace candide::cli {

namespace {
cv::Mat read_picture(const std::string& path) {
  if (!std::filesystem::exists(path)) throw InputError("There is no image at '" + path + "'.");
  const cv::Mat img = codecs_module().read_image(path, cv::IMREAD_UNCHANGED);
  if (img.empty()) throw InputError("'" + path + "' is not an image OpenCV can read.");
  if (img.depth() != CV_8U && img.depth() != CV_16U)
    throw InputError("'" + path + "' holds " + std::to_string(img.elemSize1() * 8) +
                     "-bit values; compare reads 8- and 16-bit images.");
  return img;
}

// Grey against colour compares as colour (a grey PNG of a grey picture is the same picture);
// an alpha channel must be on both sides, or the comparison would ignore it.
void match_channels(cv::Mat& a, cv::Mat& b, const std::string& pa, const std::string& pb) {
  if (a.channels() == b.channels()) return;
  auto colour = [](cv::Mat& m) {
    if (m.channels() == 1) cv::cvtColor(m, m, cv::COLOR_GRAY2BGR);
  };
  colour(a), colour(b);
  if (a.channels() != b.channels())
    throw InputError("'" + pa + "' has " + std::to_string(a.channels()) + " channels and '" + pb + "' has " +
                     std::to_string(b.channels()) + ": one has transparency, the other not.");
}
}  // namespace

Runner add_compare_command(CLI::App& app) {
  struct Options {
    std::string a, b, diff;
    double tolerance = 0;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("compare", "Compare two images: max and mean difference, PSNR; exit 1 past the tolerance.");
  cmd->add_option("A", o->a, "First image")->required();
  cmd->add_option("B", o->b, "Second image")->required();
  cmd->add_option("--tolerance", o->tolerance, "Largest difference per channel value that still passes")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--diff", o->diff, "Write where they differ (black: equal; white: the largest difference)");
  return [o]() {
    if (!o->diff.empty()) {
      check_output(o->diff, {o->a, o->b}, "--diff");
      check_image_extension(o->diff, "the difference image");
    }
    cv::Mat a = read_picture(o->a), b = read_picture(o->b);
    if (a.size() != b.size())
      throw InputError("'" + o->a + "' is " + std::to_string(a.cols) + "×" + std::to_string(a.rows) + " but '" + o->b +
                       "' is " + std::to_string(b.cols) + "×" + std::to_string(b.rows) + ".");
    if (a.depth() != b.depth())
      throw InputError("'" + o->a + "' and '" + o->b + "' differ in bit depth (8 and 16 bits).");
    match_channels(a, b, o->a, o->b);
    const ImageDifference d = compare_images(a, b);
    if (!o->diff.empty()) write_image_file(o->diff, difference_image(a, b), "the difference image");
    char psnr[32];
    if (std::isinf(d.psnr))
      std::snprintf(psnr, sizeof psnr, "inf");
    else
      std::snprintf(psnr, sizeof psnr, "%.2f", d.psnr);
    char line[256];
    std::snprintf(line, sizeof line, "max %g  mean %.6g  psnr %s dB  differing pixels %ld of %ld", d.max, d.mean, psnr,
                  d.differing_pixels, static_cast<long>(a.total()));
    std::cout << line << "\n";
    if (d.max > o->tolerance) {
      std::cout << "different: max " << d.max << " is past the tolerance " << o->tolerance << "\n";
      return 1;
    }
    return 0;
  };
}

}  // namespace candide::cli
