// halfway canonical shader: blinn_phong.vert
//
// GLSL 1.10 / GLSL ES 1.00 (WebGL1-style) vertex stage for per-fragment ("Phong shading")
// Blinn–Phong. It does no lighting itself: it hands the view-space position and the
// view-space normal to the fragment stage, which interpolates them and shades each pixel.
//
// Conventions (from the classic WebGL1 Blinn–Phong example, as on Wikipedia's
// "Blinn–Phong reflection model" page):
// - `modelview` takes object space to view space (the camera looks down -Z from the origin),
//   `projection` takes view space to GL clip space (z in [-1, 1], y up).
// - `normalMat` is the inverse transpose of `modelview` (a mat4, as WebGL1 has no mat3
//   uniform helper in the classic code); normals are transformed with w = 0.
// - No `#version`: valid as GLSL 1.10 and as GLSL ES 1.00 (which needs no precision
//   statement in the vertex stage, where float defaults to highp).

attribute vec3 inputPosition;
attribute vec3 inputNormal;

uniform mat4 projection, modelview, normalMat;

varying vec3 normalInterp;
varying vec3 vertPos;

void main() {
    vec4 vertPos4 = modelview * vec4(inputPosition, 1.0);
    vertPos = vec3(vertPos4) / vertPos4.w;
    normalInterp = vec3(normalMat * vec4(inputNormal, 0.0));
    gl_Position = projection * vertPos4;
}
