// Everything the generated wrappers (capture/gen/gen_wrappers.py) include.
#pragma once

#include "gltape/api_model.h"
#include "hooks.h"
#include "shim.h"
#include "sizes.h"
#include "gl_headers.h"  // last: X11 macros (Bool, None, Status) must not reach our headers
