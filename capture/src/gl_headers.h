// The system GL/GLX/EGL headers, for types and enum names only: the shim
// links none of these libraries (real entry points come from resolve.cpp).
#pragma once

#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/glx.h>
#include <EGL/egl.h>
#include <EGL/eglext.h>
