#pragma once
// The one description of a frame's entry in the project file (engine/README.md, "The project
// file"): each field's key, the ProjectFrame member it fills and its kind. The writer
// (project_writer.cpp), the checked reader (project_file.cpp) and the fast scan
// (project_fast_scan.cpp) each handle a kind once and walk this table, so no codec spells a
// field; a FrameRecord holds the same members (FrameFields, core/frame_record.h), so the
// conversion between the two (project/project_frames.h) copies them whole.
//
// A new per-frame field: a member of FrameFields saying what it means, and its line in
// kFields. One of a new kind also needs that kind's function in each codec (the compiler
// asks for them), and tests/unit/project_frame_fields_test.cpp a distinctive value of it.
#include <array>
#include <cstddef>
#include <optional>
#include <string_view>
#include <tuple>
#include <type_traits>
#include <utility>

#include "candide/io/project_file.h"

namespace candide::frame_fields {

// The frame's number: an integer, required; read first, as the other fields' messages name it.
struct FrameNumber {
  const char* key;
  int ProjectFrame::*member;
};

// A word from a closed set, required: the enum, its parse (nothing for a word outside the
// set) and its word.
template <class Enum>
struct Word {
  const char* key;
  Enum ProjectFrame::*member;
  std::optional<Enum> (*parse)(std::string_view);
  const char* (*word)(Enum);
};

// A finite number that may be unknown (NaN). Unknown is written as null with the key always
// there, or by leaving the key out (and then a null is read as unknown too).
enum class Unknown { null, left_out };
enum class Range { any, non_negative, positive };
struct Measure {
  const char* key;
  double ProjectFrame::*member;
  Unknown unknown;
  Range range;
  const char* name;  // as messages say it: "gives frame 3 a negative review distance"
};

// The fit: pose and AUs as a fit file spells them (io/fit_json.h), without su (the shape
// units are project-wide, Project::sigma); required, but null when the frame has none
// (`present` false), which only a lost frame may (lacks_fit_allowed).
struct FitField {
  const char* key;
  Fit ProjectFrame::*member;
  bool ProjectFrame::*present;
};

// Whether a frame may be without a fit: only a lost one, which the track decided but found
// nothing to fit. Checked once the frame's status is read.
inline bool lacks_fit_allowed(const ProjectFrame& f) { return f.status == FrameStatus::lost; }

// In the order the checked reader checks them (its message names the first problem found);
// the writer writes them in key order (kKeyOrder), as a JSON writer sorting its keys would.
inline constexpr auto kFields = std::make_tuple(
    FrameNumber{"frame", &ProjectFrame::frame},
    Word<FrameStatus>{"status", &ProjectFrame::status, parse_frame_status, to_string},
    Word<RecordSource>{"source", &ProjectFrame::source, parse_record_source, to_string},
    Measure{"error", &ProjectFrame::error, Unknown::null, Range::any, "error"},
    Measure{"review", &ProjectFrame::review, Unknown::left_out, Range::non_negative, "review distance"},
    Measure{"lost_threshold", &ProjectFrame::lost_threshold, Unknown::left_out, Range::positive, "lost threshold"},
    FitField{"fit", &ProjectFrame::fit, &ProjectFrame::has_fit});

constexpr size_t kCount = std::tuple_size_v<std::remove_const_t<decltype(kFields)>>;
static_assert(std::is_same_v<std::tuple_element_t<0, std::remove_const_t<decltype(kFields)>>, FrameNumber>,
              "the frame's number comes first: the other fields' messages name the frame");

// Whether a frame without the key is refused.
constexpr bool required(const Measure& m) { return m.unknown == Unknown::null; }
template <class Kind>
constexpr bool required(const Kind&) {
  return true;
}

// Whether a finite value is one the field may hold.
constexpr bool in_range(const Measure& m, double v) {
  return m.range == Range::any || (m.range == Range::non_negative ? v >= 0 : v > 0);
}

// f(field) for every field, in kFields' order.
template <class F>
constexpr void for_each(F&& f) {
  std::apply([&](const auto&... field) { (f(field), ...); }, kFields);
}

namespace detail {
constexpr std::array<std::string_view, kCount> keys() {
  std::array<std::string_view, kCount> out{};
  size_t n = 0;
  for_each([&](const auto& field) { out[n++] = field.key; });
  return out;
}
constexpr std::array<size_t, kCount> sorted_by_key() {
  const std::array<std::string_view, kCount> k = keys();
  std::array<size_t, kCount> order{};
  for (size_t i = 0; i < kCount; ++i) order[i] = i;
  for (size_t i = 1; i < kCount; ++i)  // insertion sort: a handful of keys, at compile time
    for (size_t j = i; j > 0 && k[order[j]] < k[order[j - 1]]; --j) {
      const size_t t = order[j];  // std::swap is not constexpr before C++20
      order[j] = order[j - 1];
      order[j - 1] = t;
    }
  return order;
}
constexpr bool keys_unique() {
  const std::array<std::string_view, kCount> k = keys();
  const std::array<size_t, kCount> order = sorted_by_key();
  for (size_t i = 1; i < kCount; ++i)
    if (k[order[i]] == k[order[i - 1]]) return false;
  return true;
}
}  // namespace detail
static_assert(detail::keys_unique(), "two fields share a key");

// The fields' places in kFields, in the order of their keys.
inline constexpr std::array<size_t, kCount> kKeyOrder = detail::sorted_by_key();

// f(field) for every field, in key order (the file's).
template <class F, size_t... I>
void for_each_in_key_order(F&& f, std::index_sequence<I...>) {
  (f(std::get<kKeyOrder[I]>(kFields)), ...);
}
template <class F>
void for_each_in_key_order(F&& f) {
  for_each_in_key_order(f, std::make_index_sequence<kCount>{});
}

// f(field, place) for the field whose key is `key`, and its answer; false when no field has it.
template <class F, size_t... I>
bool with_key(std::string_view key, F&& f, std::index_sequence<I...>) {
  bool answer = false;
  (void)((key == std::get<I>(kFields).key && (answer = f(std::get<I>(kFields), I), true)) || ...);
  return answer;
}
template <class F>
bool with_key(std::string_view key, F&& f) {
  return with_key(key, f, std::make_index_sequence<kCount>{});
}

// One bit a field (its place in kFields): those a frame must have.
constexpr unsigned required_mask() {
  unsigned mask = 0, bit = 1;
  for_each([&](const auto& field) {
    if (required(field)) mask |= bit;
    bit <<= 1;
  });
  return mask;
}
static_assert(kCount <= 32, "the fast scan keeps one bit a field");

}  // namespace candide::frame_fields
