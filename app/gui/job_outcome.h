#pragma once
// How a background job (background_job.h) ended: a kind the UI branches on and a text for
// the status line. The UI once compared sentences ("found no face" against the job's "found
// no face (…)"), so a branch could become unreachable without a word from the compiler.
#include <string>

namespace candide::gui {

struct JobOutcome {
  enum class Kind {
    done,       // did what it was asked; `text` says what ("reached key frame 80", "found the face at …")
    no_face,    // a detection or check found no face on the frame; `text` says why
    cancelled,  // Esc, or a prompt that stopped the run
    failed,     // an error; `text` is its sentence
  };
  Kind kind = Kind::done;
  std::string text;

  static JobOutcome done(std::string text) { return {Kind::done, std::move(text)}; }
  static JobOutcome no_face(std::string why) { return {Kind::no_face, std::move(why)}; }
  static JobOutcome cancelled() { return {Kind::cancelled, "cancelled"}; }
  static JobOutcome failed(std::string why) { return {Kind::failed, "failed: " + std::move(why)}; }
};

}  // namespace candide::gui
