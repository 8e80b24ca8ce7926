// The one description of a project frame (io/project_frame_fields.h) against what uses it:
// for every described field, frames holding distinctive values come back the same through
// the writer and the fast scan, through the writer and the checked reader, and through
// FrameRecord and back; a plain JSON reader (nlohmann's DOM) sees each key holding its
// member's value as the description says; and every member FrameRecord and ProjectFrame
// share has exactly one line.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>
#include <type_traits>
#include <vector>

#include "candide/io/fit_json.h"
#include "candide/io/project_fast_scan.h"
#include "candide/io/project_file.h"
#include "candide/io/project_frame_fields.h"
#include "candide/model/shape_basis.h"
#include "candide/project/project_frames.h"
#include "project_frames_golden.h"
#include "test_support.h"

namespace candide {
namespace {

namespace ff = frame_fields;

constexpr int kFrames = 30;  // every status and every source at least twice

// ---- each kind's distinctive value on the k-th frame, and its comparison

void set_distinctive(const ff::FrameNumber& field, ProjectFrame& f, int k, size_t) { f.*field.member = 2 * k + 1; }

// The set's words in turn: E(0), E(1), … while a word reads back as its value.
template <class Enum>
std::vector<Enum> every_value(const ff::Word<Enum>& field) {
  std::vector<Enum> out;
  for (int i = 0;; ++i) {
    const auto e = static_cast<Enum>(i);
    const std::optional<Enum> back = field.parse(field.word(e));
    if (!back || *back != e) return out;
    out.push_back(e);
  }
}
template <class Enum>
void set_distinctive(const ff::Word<Enum>& field, ProjectFrame& f, int k, size_t) {
  const std::vector<Enum> all = every_value(field);
  f.*field.member = all[static_cast<size_t>(k) % all.size()];
}

// Unknown on every fifth frame, 0 where the range allows it, else a value of all its digits
// that no other field or frame holds.
void set_distinctive(const ff::Measure& field, ProjectFrame& f, int k, size_t place) {
  if (k % 5 == 4) return;  // NaN
  const double v = k % 5 == 3 ? 0.0 : double(10 * place + 100 * k) + 1.0 / 7;
  f.*field.member = ff::in_range(field, v) ? v : 1.0 / 3 + k;
}

// Every other frame that may lack a fit has none (the status is set first: kFields' order).
void set_distinctive(const ff::FitField& field, ProjectFrame& f, int k, size_t) {
  if (ff::lacks_fit_allowed(f) && k % 2) {
    f.*field.present = false;
    return;
  }
  f.*field.member = test::golden_fit(k);
}

bool same(const ff::Measure& field, const ProjectFrame& a, const ProjectFrame& b) {
  const double x = a.*field.member, y = b.*field.member;
  return (std::isnan(x) && std::isnan(y)) || x == y;
}
bool same_fit(const Fit& x, const Fit& y) {
  return x.pose.rx == y.pose.rx && x.pose.ry == y.pose.ry && x.pose.rz == y.pose.rz && x.pose.tx == y.pose.tx &&
         x.pose.ty == y.pose.ty && x.pose.scale == y.pose.scale && x.au == y.au && x.su == y.su;
}
bool same(const ff::FitField& field, const ProjectFrame& a, const ProjectFrame& b) {
  return a.*field.present == b.*field.present && (!(a.*field.present) || same_fit(a.*field.member, b.*field.member));
}
template <class Field>
bool same(const Field& field, const ProjectFrame& a, const ProjectFrame& b) {
  return a.*field.member == b.*field.member;
}

// ---- how a plain JSON reader sees each kind: `o` is the frame's object

bool spelled(const ff::FrameNumber& field, const nlohmann::json& o, const ProjectFrame& f) {
  return o.contains(field.key) && o.at(field.key).is_number_integer() && o.at(field.key) == f.*field.member;
}
template <class Enum>
bool spelled(const ff::Word<Enum>& field, const nlohmann::json& o, const ProjectFrame& f) {
  return o.contains(field.key) && o.at(field.key) == field.word(f.*field.member);
}
bool spelled(const ff::Measure& field, const nlohmann::json& o, const ProjectFrame& f) {
  const double v = f.*field.member;
  if (std::isnan(v))
    return field.unknown == ff::Unknown::null ? o.contains(field.key) && o.at(field.key).is_null() : !o.contains(field.key);
  return o.contains(field.key) && o.at(field.key).is_number_float() && o.at(field.key).get<double>() == v;
}
bool spelled(const ff::FitField& field, const nlohmann::json& o, const ProjectFrame& f) {
  if (!o.contains(field.key)) return false;
  if (!(f.*field.present)) return o.at(field.key).is_null();
  return !o.at(field.key).contains("su") && same_fit(fit_from_json(o.at(field.key), "the test"), f.*field.member);
}

Project distinctive_project() {
  Project p = test::golden_header();
  p.media_frame_count = 2 * kFrames + 1;
  for (int k = 0; k < kFrames; ++k) {
    ProjectFrame f;
    size_t place = 0;
    ff::for_each([&](const auto& field) { set_distinctive(field, f, k, place++); });
    p.frames.push_back(f);
  }
  return p;
}

// Each described field of each frame of `read` against `written`, naming field and frame.
void expect_same_fields(const std::vector<ProjectFrame>& written, const std::vector<ProjectFrame>& read,
                        const char* path) {
  ASSERT_EQ(read.size(), written.size()) << path;
  for (size_t i = 0; i < written.size(); ++i)
    ff::for_each([&](const auto& field) {
      EXPECT_TRUE(same(field, written[i], read[i])) << path << ": '" << field.key << "' of frame " << written[i].frame;
    });
}

// The frames of a project text as the checked reader reads them: the first frame's status
// word with its first letter as a JSON escape ("\u006b" for "k") is the same project, but a
// string the fast scan hands on to the checked reader.
std::vector<ProjectFrame> read_by_the_checked_reader(std::string text) {
  const std::string status = "\"status\": \"";
  const size_t at = text.find(status, text.find("\"frames\""));
  EXPECT_NE(at, std::string::npos);
  if (at == std::string::npos) return {};
  char escape[8];
  std::snprintf(escape, sizeof escape, "\\u%04x", static_cast<unsigned char>(text[at + status.size()]));
  text.replace(at + status.size(), 1, escape);
  nlohmann::json header;
  std::vector<ProjectFrame> scanned;
  EXPECT_FALSE(scan_project_text(text, header, scanned)) << "the escape sends the text to the checked reader";
  return project_from_json_text(text, "p.json").frames;
}

TEST(ProjectFrameFields, EveryFieldComesBackThroughTheWriterAndBothReaders) {
  const Project p = distinctive_project();
  const std::string text = project_to_json_text(p);

  nlohmann::json header;
  std::vector<ProjectFrame> scanned;
  ASSERT_TRUE(scan_project_text(text, header, scanned)) << "the writer's text takes the fast scan";
  expect_same_fields(p.frames, scanned, "writer → fast scan");

  expect_same_fields(p.frames, read_by_the_checked_reader(text), "writer → checked reader");

  // The text means what the description says, to a reader that is none of ours.
  const nlohmann::json j = nlohmann::json::parse(text);
  ASSERT_EQ(j.at("frames").size(), p.frames.size());
  for (size_t i = 0; i < p.frames.size(); ++i) {
    const nlohmann::json& o = j.at("frames")[i];
    for (auto it = o.begin(); it != o.end(); ++it)
      EXPECT_TRUE(ff::with_key(it.key(), [](const auto&, size_t) { return true; })) << "undescribed key " << it.key();
    ff::for_each([&](const auto& field) {
      EXPECT_TRUE(spelled(field, o, p.frames[i])) << "'" << field.key << "' of frame " << p.frames[i].frame << ": "
                                                  << o.dump();
    });
  }
}

TEST(ProjectFrameFields, EveryFieldComesBackThroughAFrameRecord) {
  const ShapeBasis basis(test::real_model(), default_animation_units());
  std::vector<ProjectFrame> back;
  for (const ProjectFrame& f : distinctive_project().frames)
    back.push_back(project_frame_from_record(record_from_project_frame(f, basis), basis));
  const std::vector<ProjectFrame> written = distinctive_project().frames;
  for (size_t i = 0; i < written.size(); ++i)
    ff::for_each([&](const auto& field) {
      if constexpr (std::is_same_v<std::decay_t<decltype(field)>, ff::FitField>) {  // the fit goes through b
        EXPECT_EQ(written[i].*field.present, back[i].*field.present) << "whether frame " << written[i].frame << " has a fit";
      } else {
        EXPECT_TRUE(same(field, written[i], back[i])) << "'" << field.key << "' of frame " << written[i].frame;
      }
    });
}

// The bytes main's writer wrote for these projects before the fields were described once
// (tests/unit/project_frames_golden.h), and both readers giving back what was written.
TEST(ProjectFrameFields, TheWriterWritesTheBytesItWroteBeforeTheDescription) {
  const std::pair<const char*, Project> cases[] = {{"every_field.json", test::golden_every_field()},
                                                   {"unknowns.json", test::golden_unknowns()}};
  for (const auto& [name, project] : cases) {
    const std::string golden = test::read_text(std::string(CANDIDE_TEST_DATA) + "/project/" + name);
    const std::string text = project_to_json_text(project);
    EXPECT_EQ(text, golden) << name;
    nlohmann::json header;
    std::vector<ProjectFrame> scanned;
    ASSERT_TRUE(scan_project_text(golden, header, scanned)) << name;
    expect_same_fields(project.frames, scanned, name);
    expect_same_fields(project.frames, read_by_the_checked_reader(golden), name);
  }
}

// C++17 cannot list a struct's members, but an aggregate of n members takes at most n
// values in braces: the most `Anything`s FrameFields{…} accepts is its member count.
struct Anything {
  template <class T>
  operator T() const;  // only named in unevaluated braces, never called
};
template <class T, size_t... I>
constexpr auto takes(std::index_sequence<I...>) -> decltype(T{(void(I), Anything{})...}, true) {
  return true;
}
template <class T>
constexpr bool takes(...) {
  return false;
}
template <class T, size_t N = 0>
constexpr size_t member_count() {
  if constexpr (takes<T>(std::make_index_sequence<N + 1>{})) {
    return member_count<T, N + 1>();
  } else {
    return N;
  }
}

TEST(ProjectFrameFields, EveryMemberFrameRecordAndProjectFrameShareHasOneLine) {
  size_t lines = 0;  // the lines filling a FrameFields member: all but the fit, ProjectFrame's own
  ff::for_each([&](const auto& field) { lines += !std::is_same_v<std::decay_t<decltype(field)>, ff::FitField>; });
  EXPECT_EQ(member_count<FrameFields>(), lines) << "a member of FrameFields without its line in kFields";
  // …and no member has two.
  int shared = 0;
  ff::for_each([&](const auto& a) {
    ff::for_each([&](const auto& b) {
      if constexpr (std::is_same_v<decltype(a.member), decltype(b.member)>) {
        shared += static_cast<const void*>(&a) != static_cast<const void*>(&b) && a.member == b.member;
      }
    });
  });
  EXPECT_EQ(shared, 0) << "two lines fill the same member";
}

}  // namespace
}  // namespace candide
