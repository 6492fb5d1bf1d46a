#include "shaders.hpp"

#include <algorithm>
#include <vector>

namespace hyposcope::render {

// All vertex shaders take PIXEL positions (x right, y down) and the framebuffer size.
#define HS_PIXEL_TO_NDC \
  "uniform vec2 uFramebuffer;\n" \
  "vec4 toNdc(vec2 p) { return vec4(p.x / uFramebuffer.x * 2.0 - 1.0, 1.0 - p.y / uFramebuffer.y * 2.0, 0.0, 1.0); }\n"

// Thick lines with analytic antialiasing. Each segment is one SegmentRecord (draw_lists.hpp),
// stored twice; the vertex shader places it in pixels (uOrigin + end * uScale) and emits a
// footprint that holds every pixel the segment touches, either as a wide GL line (HS_QUADS
// undefined: vertex 2k is the start, 2k+1 the end, each reading its own copy of the record) or
// as an instanced triangle strip (HS_QUADS defined, for drivers without wide lines).
//
// The fragment shader computes the exact fraction of its pixel (a unit square) that lies inside
// the segment's infinite strip of width 2 hw, times the fraction between its ends, and blends
// with that alpha: smooth edges with no MSAA. Projected on a direction with absolute components
// (M, m), M >= m, a pixel spreads over a trapezoid of support s = M + m (1 along the axes,
// sqrt(2) on the diagonals); pixelCdf integrates it. Because the exact coverages of the pixels
// tiling the plane add up to the strip's area, a line's ink per unit length is the same at every
// angle and sub-pixel offset (a box filter of width 1 would make a 1-px line at 45 degrees
// ripple by +-10 % along its length). A square cap ends the segment hw past its end point, with
// the same antialiased edge; at a mitre joint a pixel belongs to this segment when its centre
// lies on this side of the bisector (no antialiasing needed inside a polyline).
//
// Footprint: coverage is non-zero up to r = hw + s/2 across the line, r past a capped end, and
// r |tan(turn / 2)| past a mitred one. GL rasterises an aliased wide line as a parallelogram cut
// along its major axis, whose extent across the line is (width/2) M; the renderer sets
// glLineWidth to 2 sqrt(2) hw + 2 for the widest record (enough up to 45 degrees), and the shader
// lengthens each end by what the slanted cut loses, r m/M, plus half a pixel for the
// rasteriser's end rule.
const char* const kLineBody = HS_PIXEL_TO_NDC R"(
uniform vec2 uOrigin;  // pixel position of the records' origin
uniform vec2 uScale;   // pixels per record unit in x and y (y < 0 for world units)
layout(location = 0) in vec4 aEnds;   // x0, y0, x1, y1 relative to the origin
layout(location = 1) in vec3 aJoins;  // dash phase at (x0, y0) in record units; start, end joins
layout(location = 2) in float aHalfWidth;  // pixels
layout(location = 3) in vec4 aColor;
out vec4 vLine;    // start (px) and unit direction: the same at every vertex, so interpolation keeps them
out vec4 vParams;  // length (px), half width, start join, end join (tan(turn / 2) in pixels' frame, or a cap)
out float vDist;   // dash phase at the start (px)
out vec4 vColor;
const float kCap = 500.0;  // a join at least this large is a square cap (kCapJoin = 1000)
void main() {
  vec2 a = uOrigin + aEnds.xy * uScale;
  vec2 b = uOrigin + aEnds.zw * uScale;
  vec2 d = b - a;
  float len = length(d);
  vec2 u = len > 1e-4 ? d / len : vec2(1.0, 0.0);
  float hw = aHalfWidth;
  float bigger = max(abs(u.x), abs(u.y)), smaller = min(abs(u.x), abs(u.y));
  float r = hw + 0.5 * (bigger + smaller);
  // Joins were measured in the records' frame; a mirroring transform (world y up -> pixels y
  // down) turns them the other way.
  float mirror = sign(uScale.x * uScale.y);
  vec2 joins = vec2(abs(aJoins.y) >= kCap ? kCap : aJoins.y * mirror, abs(aJoins.z) >= kCap ? kCap : aJoins.z * mirror);
  float extA = joins.x >= kCap ? r : r * abs(joins.x);
  float extB = joins.y >= kCap ? r : r * abs(joins.y);
#ifdef HS_QUADS
  vec2 n = vec2(-u.y, u.x) * r;
  vec2 p = gl_VertexID < 2 ? a - u * extA : b + u * extB;
  p += (gl_VertexID & 1) == 0 ? -n : n;
#else
  float slant = r * smaller / bigger + 0.5;
  vec2 p = (gl_VertexID & 1) == 0 ? a - u * (extA + slant) : b + u * (extB + slant);
#endif
  vLine = vec4(a, u);
  vParams = vec4(len, hw, joins);
  vDist = aJoins.x * abs(uScale.x);
  vColor = aColor;
  gl_Position = toNdc(p);
}
)";

const char* const kLineFs = R"(#version 330 core
uniform vec2 uFramebuffer;
uniform vec2 uDash;  // on, off in pixels; on <= 0: solid
in vec4 vLine;
in vec4 vParams;
in float vDist;
in vec4 vColor;
out vec4 fragColor;
const float kCap = 500.0;
// The fraction of the pixel below x, measured from its centre along a direction with absolute
// components (big, small): the integral of a trapezoid of support big + small.
float pixelCdf(float x, float big, float small) {
  float s = big + small;
  float t = clamp(x + 0.5 * s, 0.0, s);
  float k = 0.5 / (big * small);
  float v = s - t;
  return t < small ? t * t * k : (t > big ? 1.0 - v * v * k : (t - 0.5 * small) / big);
}
void main() {
  vec2 p = vec2(gl_FragCoord.x, uFramebuffer.y - gl_FragCoord.y);  // pixel centre, y down
  vec2 q = p - vLine.xy;
  vec2 u = vLine.zw;
  float along = dot(q, u);
  float side = u.x * q.y - u.y * q.x;  // signed distance from the centre line
  float big = max(abs(u.x), abs(u.y)), small = max(min(abs(u.x), abs(u.y)), 1e-3);
  float len = vParams.x, hw = vParams.y;
  float across = pixelCdf(hw - abs(side), big, small) - pixelCdf(-hw - abs(side), big, small);
  // The parts of the pixel past the start and before the end.
  float pastStart = vParams.z >= kCap ? pixelCdf(along + hw, big, small) : float(along - side * vParams.z >= 0.0);
  float beforeEnd = vParams.w >= kCap ? 1.0 - pixelCdf(along - len - hw, big, small)
                                      : float(along - len + side * vParams.w < 0.0);
  float coverage = across * max(pastStart + beforeEnd - 1.0, 0.0);
  float phase = vDist + along;  // distance along the polyline; a start cap (phase < 0) is on
  if (uDash.x > 0.0 && phase > 0.0) {  // this dash's and the next dash's share of the pixel
    float period = uDash.x + uDash.y, f = mod(phase, period);
    coverage *= clamp(min(f + 0.5, uDash.x + 0.5 - f), 0.0, 1.0) + clamp(f - period + 0.5, 0.0, 1.0);
  }
  if (coverage <= 0.0) discard;
  fragColor = vec4(vColor.rgb, vColor.a * coverage);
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
layout(location = 1) in vec4 aRect;    // x, y, width, height in pixels
layout(location = 2) in vec2 aUv;      // atlas texel at the top-left
layout(location = 3) in vec4 aColor;
out vec2 vTexel;
flat out vec4 vColor;
void main() {
  vTexel = aUv + aCorner * aRect.zw;
  vColor = aColor;
  gl_Position = toNdc(aRect.xy + aCorner * aRect.zw);
}
)";

const char* const kGlyphFs = R"(#version 330 core
uniform sampler2D uAtlas;
in vec2 vTexel;
flat in vec4 vColor;
out vec4 fragColor;
void main() {
  // Quads sit on whole pixels, so each fragment reads exactly one texel of coverage.
  float coverage = texelFetch(uAtlas, ivec2(floor(vTexel)), 0).r;
  fragColor = vec4(vColor.rgb, vColor.a * coverage);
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
