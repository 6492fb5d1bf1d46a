// The one place the renderer includes OpenGL.
//
// How GL functions are loaded: they are not loaded at all. We link GLVND's libOpenGL.so
// (CMake's OpenGL::OpenGL) and call the core-profile entry points it exports directly, declared
// by the Khronos header GL/glcorearb.h with GL_GLEXT_PROTOTYPES. libOpenGL exports every GL 4.6
// core function and forwards each call to the vendor library of the context that is current on
// the calling thread (Mesa here, whether the context came from EGL or, in the desktop viewer,
// from GLX/GLFW). That is simpler and more robust than a hand-written eglGetProcAddress loader:
// no function-pointer tables, no static state, and a missing symbol is a link error, not a null
// call at run time. glcorearb.h declares only core-profile API, so a deprecated call (glBegin,
// fixed-function state) does not even compile.
#pragma once

#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/glcorearb.h>
