#pragma once
// A sequence where the face goes away: frames 0–39 of franck.mp4 as an image folder, frames
// 15–19 black. The track recovery tests (command line and GUI) both run on it, so that their
// lost and re-detected frames can be compared one for one.
#include <string>

namespace candide::test {

inline constexpr int kBlackSpanFrames = 40;                     // frames 0 … 39
inline constexpr int kBlackSpanBegin = 15, kBlackSpanEnd = 20;  // black: 15 … 19

// Writes DIR/frames/000000.png … 000039.png and returns that folder.
std::string folder_with_black_span(const std::string& dir);

}  // namespace candide::test
