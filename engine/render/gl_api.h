// The OpenGL 3.3 core API as periskin's renderer calls it.
//
// Entry points come from libOpenGL (glvnd), which dispatches to whichever context is current
// (EGL for the eye cameras, GLX/GLFW for a viewer), so no loader is needed. Include this
// header instead of <GL/gl*.h> in renderer sources; it is not part of the public API.
#pragma once

#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/glcorearb.h>
