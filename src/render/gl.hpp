// OpenGL 3.3 core entry points. GLVND's libOpenGL exports every core function and dispatches
// to whichever context is current, made by GLX (the GLFW window) or EGL (offscreen), so no
// loader is needed.
#pragma once

#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/gl.h>
#include <GL/glext.h>
