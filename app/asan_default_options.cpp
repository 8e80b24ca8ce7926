// This executable's built-in AddressSanitizer options (render/asan_default_options.h says why).
#include "candide/render/asan_default_options.h"

CANDIDE_DEFINE_ASAN_DEFAULT_OPTIONS
