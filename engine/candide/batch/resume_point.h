#pragma once
// Resuming a track (`candide track --list`, or --resume): where a video's earlier run got to, read
// from what it saved. A task killed or pre-empted part-way leaves its project saved every
// --save-every frames; the next run starts from the last saved frame instead of the start,
// and a video whose track had finished is left alone, so re-running a whole job array only
// does what is missing.
#include <vector>

#include "candide/io/project_file.h"

namespace candide {

struct ResumePoint {
  enum Kind {
    fresh,     // nothing saved for this range: track from the start
    resume,    // saved up to `frame`: propagate on from there
    complete,  // the saved track reached its end, a key frame, or a lost frame that ended it
  } kind = fresh;
  int frame = -1;  // resume: the last saved frame of the track
};

// The track runs from `start` toward `stop` (inclusive, by +1 or −1, as propagate() does).
// Walks the saved frames from `start`: the track is complete when it reaches `stop`, a key
// frame after the start (a person's fit, where a track stops), or — when `lost_ends_track`
// (track --stop-on-lost) — a frame marked lost; otherwise a lost frame is one the track went
// on past, re-detecting (the project keeps lost frames, with or without a fit). It resumes
// from the last saved frame when the walk meets an unsaved frame first. `frames` need not
// be sorted.
ResumePoint resume_point(const std::vector<ProjectFrame>& frames, int start, int stop, bool lost_ends_track);

}  // namespace candide
