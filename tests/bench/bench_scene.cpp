#include "bench_scene.h"

namespace candide::bench {

const BenchmarkScene& scene() {
  static const BenchmarkScene s([] {
    BenchmarkSceneSettings settings;
    settings.model_path = std::string(CANDIDE_ASSETS_DIR) + "/candide3.wfm";
    settings.media_path = std::string(CANDIDE_ASSETS_DIR) + "/media/franck.mp4";
    return settings;
  }());
  return s;
}

}  // namespace candide::bench
