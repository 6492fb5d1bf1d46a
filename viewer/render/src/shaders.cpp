#include "shaders.hpp"

#include <algorithm>
#include <vector>

namespace hyposcope::render {

// All vertex shaders take PIXEL positions (x right, y down) and the framebuffer size.
#define HS_PIXEL_TO_NDC \
  "uniform vec2 uFramebuffer;\n" \
  "vec4 toNdc(vec2 p) { return vec4(p.x / uFramebuffer.x * 2.0 - 1.0, 1.0 - p.y / uFramebuffer.y * 2.0, 0.0, 1.0); }\n"

const char* const kSegmentVs = "#version 330 core\n" HS_PIXEL_TO_NDC R"(
layout(location = 0) in vec2 aPos;   // already expanded to the quad's corner (draw_lists.cpp)
layout(location = 1) in float aDist;
layout(location = 2) in vec4 aColor;
out vec4 vColor;
out float vDist;
void main() {
  vDist = aDist;
  vColor = aColor;
  gl_Position = toNdc(aPos);
}
)";

const char* const kSegmentFs = R"(#version 330 core
uniform vec2 uDash;  // on, off in pixels; on <= 0: solid
in vec4 vColor;
in float vDist;
out vec4 fragColor;
void main() {
  if (uDash.x > 0.0 && mod(max(vDist, 0.0), uDash.x + uDash.y) > uDash.x) discard;
  fragColor = vColor;
}
)";

const char* const kMarkerVs = "#version 330 core\n" HS_PIXEL_TO_NDC R"(
layout(location = 0) in vec2 aCorner;  // -1..1
layout(location = 1) in vec4 aPosRadius;  // x, y, radius, outline width
layout(location = 2) in vec4 aFill;
layout(location = 3) in vec4 aOutline;
layout(location = 4) in float aShape;
out vec2 vLocal;
flat out float vRadius;
flat out float vOutlineWidth;
flat out vec4 vFill;
flat out vec4 vOutlineColor;
flat out int vShape;
void main() {
  float extent = aPosRadius.z + 1.5;  // room for the antialiased edge
  vLocal = aCorner * extent;
  vRadius = aPosRadius.z;
  vOutlineWidth = aPosRadius.w;
  vFill = aFill;
  vOutlineColor = aOutline;
  vShape = int(aShape + 0.5);
  gl_Position = toNdc(aPosRadius.xy + vLocal);
}
)";

const char* const kMarkerFs = R"(#version 330 core
in vec2 vLocal;
flat in float vRadius;
flat in float vOutlineWidth;
flat in vec4 vFill;
flat in vec4 vOutlineColor;
flat in int vShape;
out vec4 fragColor;
float sdBox(vec2 p, vec2 b) {
  vec2 d = abs(p) - b;
  return length(max(d, 0.0)) + min(max(d.x, d.y), 0.0);
}
void main() {
  vec2 q = vLocal;
  float r = vRadius;
  float sd;
  if (vShape == 0) {
    sd = length(q) - r;
  } else if (vShape == 1) {
    sd = sdBox(q, vec2(r));
  } else if (vShape == 2) {  // an X: two bars along the diagonals, arms reaching the radius
    vec2 p = mat2(0.70710678, -0.70710678, 0.70710678, 0.70710678) * q;
    float hw = max(0.75, 0.2 * r);
    sd = min(sdBox(p, vec2(r, hw)), sdBox(p, vec2(hw, r)));
  } else {
    sd = (abs(q.x) + abs(q.y) - r) * 0.70710678;
  }
  float coverage = clamp(0.5 - sd, 0.0, 1.0);
  if (coverage <= 0.0) discard;
  vec4 c = vFill;
  if (vOutlineWidth > 0.0 && vShape != 2) c = mix(vFill, vOutlineColor, clamp(sd + vOutlineWidth + 0.5, 0.0, 1.0));
  fragColor = vec4(c.rgb, c.a * coverage);
}
)";

const char* const kTriangleVs = "#version 330 core\n" HS_PIXEL_TO_NDC R"(
layout(location = 0) in vec2 aPos;
layout(location = 1) in vec4 aColor;
out vec4 vColor;
void main() { vColor = aColor; gl_Position = toNdc(aPos); }
)";

const char* const kTriangleFs = R"(#version 330 core
in vec4 vColor;
out vec4 fragColor;
void main() { fragColor = vColor; }
)";

const char* const kImageVs = "#version 330 core\n" HS_PIXEL_TO_NDC R"(
layout(location = 0) in vec2 aPos;
layout(location = 1) in vec2 aUv;
out vec2 vUv;
void main() { vUv = aUv; gl_Position = toNdc(aPos); }
)";

const char* const kImageFs = R"(#version 330 core
uniform sampler2D uImage;
in vec2 vUv;
out vec4 fragColor;
void main() { fragColor = texture(uImage, vUv); }
)";

const char* const kGlyphVs = "#version 330 core\n" HS_PIXEL_TO_NDC R"(
layout(location = 0) in vec2 aCorner;  // 0..1
layout(location = 1) in vec4 aGlyph;   // x, y, scale, glyph index
layout(location = 2) in vec4 aColor;
out vec2 vCell;  // position inside the 6x8 cell in font texels
flat out int vGlyph;
flat out vec4 vColor;
void main() {
  vCell = aCorner * vec2(6.0, 8.0);
  vGlyph = int(aGlyph.w + 0.5);
  vColor = aColor;
  gl_Position = toNdc(aGlyph.xy + vCell * aGlyph.z);
}
)";

const char* const kGlyphFs = R"(#version 330 core
uniform sampler2D uAtlas;
in vec2 vCell;
flat in int vGlyph;
flat in vec4 vColor;
out vec4 fragColor;
void main() {
  ivec2 t = ivec2(clamp(floor(vCell), vec2(0.0), vec2(5.0, 7.0)));
  if (texelFetch(uAtlas, ivec2(vGlyph * 6 + t.x, t.y), 0).r < 0.5) discard;
  fragColor = vColor;
}
)";

#undef HS_PIXEL_TO_NDC

namespace {
Result<GLuint> compile(const std::string& name, GLenum type, const char* src) {
  const GLuint s = glCreateShader(type);
  glShaderSource(s, 1, &src, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    GLint len = 0;
    glGetShaderiv(s, GL_INFO_LOG_LENGTH, &len);
    std::vector<char> log(static_cast<std::size_t>(std::max(len, 1)));
    glGetShaderInfoLog(s, len, nullptr, log.data());
    glDeleteShader(s);
    return makeError(ErrorKind::Unsupported, name + (type == GL_VERTEX_SHADER ? " vertex" : " fragment") +
                                                 " shader does not compile: " + log.data());
  }
  return s;
}
}  // namespace

Result<GLuint> buildProgram(const std::string& name, const char* vs, const char* fs) {
  auto v = compile(name, GL_VERTEX_SHADER, vs);
  if (!v) return v.error();
  auto f = compile(name, GL_FRAGMENT_SHADER, fs);
  if (!f) {
    glDeleteShader(*v);
    return f.error();
  }
  const GLuint p = glCreateProgram();
  glAttachShader(p, *v);
  glAttachShader(p, *f);
  glLinkProgram(p);
  glDeleteShader(*v);
  glDeleteShader(*f);
  GLint ok = 0;
  glGetProgramiv(p, GL_LINK_STATUS, &ok);
  if (!ok) {
    GLint len = 0;
    glGetProgramiv(p, GL_INFO_LOG_LENGTH, &len);
    std::vector<char> log(static_cast<std::size_t>(std::max(len, 1)));
    glGetProgramInfoLog(p, len, nullptr, log.data());
    glDeleteProgram(p);
    return makeError(ErrorKind::Unsupported, name + " program does not link: " + log.data());
  }
  return p;
}

std::string glErrorName(GLenum e) {
  switch (e) {
    case GL_NO_ERROR: return "GL_NO_ERROR";
    case GL_INVALID_ENUM: return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE: return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION: return "GL_INVALID_OPERATION";
    case GL_INVALID_FRAMEBUFFER_OPERATION: return "GL_INVALID_FRAMEBUFFER_OPERATION";
    case GL_OUT_OF_MEMORY: return "GL_OUT_OF_MEMORY";
    default: return "GL error 0x" + std::to_string(e);
  }
}

}  // namespace hyposcope::render
