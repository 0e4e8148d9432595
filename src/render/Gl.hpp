// Private: the one place render/ includes GL. Desktop builds load functions
// through libepoxy; a WebGL2 build would include <GLES3/gl3.h> here instead.
// Only symbols in OpenGL 3.3 core ∩ OpenGL ES 3.0 may be used.
#pragma once

#if defined(__EMSCRIPTEN__)
#include <GLES3/gl3.h>
#else
#include <epoxy/gl.h>
#endif
