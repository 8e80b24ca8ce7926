#include "candide/track/frame_source_hash.h"

#include <cstring>

namespace candide {
namespace {

constexpr uint64_t kOffset = 1469598103934665603ull;  // FNV-1a's 64-bit offset basis and prime
constexpr uint64_t kPrime = 1099511628211ull;

// FNV-1a over 8-byte words, with a shift so high bits mix down (without it a flip of bit 63
// passes through the multiply unchanged, and two such flips cancel). Each step, the xor with
// the word, the odd multiply and the xor-shift, is invertible, so one changed word always
// changes the result. One chain is a serial multiply per word (about 110 µs for a 400×300
// frame); 32 chains over interleaved words run side by side (and as vectors where the CPU
// has AVX2), about a fifth of that, and are folded into one at the end.
uint64_t mix(uint64_t h, uint64_t w) {
  h = (h ^ w) * kPrime;
  return h ^ (h >> 29);
}

__attribute__((target_clones("avx2", "default"))) uint64_t span_hash(uint64_t seed, const unsigned char* p,
                                                                     size_t bytes) {
  constexpr int kLanes = 32;
  uint64_t lane[kLanes];
  for (int k = 0; k < kLanes; ++k) lane[k] = seed + k;
  size_t i = 0;
  for (; i + 8 * kLanes <= bytes; i += 8 * kLanes)
    for (int k = 0; k < kLanes; ++k) {
      uint64_t w;
      std::memcpy(&w, p + i + 8 * k, 8);
      lane[k] = mix(lane[k], w);
    }
  uint64_t h = seed;
  for (int k = 0; k < kLanes; ++k) h = mix(h, lane[k]);
  for (; i < bytes; ++i) h = mix(h, p[i]);
  return h;
}

}  // namespace

uint64_t frame_source_hash(const cv::Mat& image) {
  uint64_t h = kOffset;
  if (image.isContinuous()) return span_hash(h, image.ptr(), image.total() * image.elemSize());
  for (int r = 0; r < image.rows; ++r) h = span_hash(h, image.ptr(r), image.cols * image.elemSize());
  return h;
}

}  // namespace candide
