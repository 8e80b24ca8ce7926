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
    complete,  // the saved track reached its end, a lost frame or a key frame
  } kind = fresh;
  int frame = -1;  // resume: the last saved frame of the track
};

// The track runs from `start` toward `stop` (inclusive, by +1 or −1, as propagate() does).
// Walks the saved frames from `start`: the track is complete when it reaches `stop`, a
// frame marked lost (the track stopped there), or a key frame after the start (a person's
// fit, where a track stops); it resumes from the last saved frame when the walk meets a
// frame without a fit first. `frames` need not be sorted.
ResumePoint resume_point(const std::vector<ProjectFrame>& frames, int start, int stop);

}  // namespace candide
