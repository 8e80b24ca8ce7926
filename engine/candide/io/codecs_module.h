#pragma once
// The codecs module (io/codecs_table.h), opened with dlopen on first use, so that a process that
// reads no image and writes no image or video never loads OpenCV's imgcodecs and videoio
// (issue 26: ~0.11 s of CPU at every start, measured).
//
// Where it is looked for, relative to the running executable (/proc/self/exe), as $ORIGIN would
// be: the build tree keeps the install's layout (<build>/lib/candide beside build/candide and
// build/tests/), and an installed bin/candide finds <prefix>/lib/candide. A program outside the
// project, linking the installed engine, finds it in the configured prefix's lib/candide.
#include "candide/io/codecs_table.h"

namespace candide {

// The module's table, loaded on the first call (thread-safe). Throws InputError with one
// sentence naming the places looked in, or the file that did not load, when it cannot.
const CodecsTable& codecs_module();

}  // namespace candide
