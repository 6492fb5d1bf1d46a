// GLSL 330 core sources of the renderer's programs and a small compile/link helper.
#pragma once

#include <string>

#include "gl.hpp"
#include "hyposcope/base/result.hpp"

namespace hyposcope::render {

// The line vertex shader without its "#version" line: prefix "#version 330 core\n", and
// "#define HS_QUADS\n" for the triangle-strip variant.
extern const char* const kLineBody;
extern const char* const kLineFs;
extern const char* const kMarkerVs;
extern const char* const kMarkerFs;
extern const char* const kTriangleVs;
extern const char* const kTriangleFs;
extern const char* const kImageVs;
extern const char* const kImageFs;
extern const char* const kGlyphVs;
extern const char* const kGlyphFs;

// Compiles and links; the error carries the program name and the driver's info log.
[[nodiscard]] Result<GLuint> buildProgram(const std::string& name, const char* vs, const char* fs);
// "GL_INVALID_OPERATION" etc. for glGetError codes.
[[nodiscard]] std::string glErrorName(GLenum e);

}  // namespace hyposcope::render
