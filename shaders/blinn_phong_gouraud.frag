// halfway canonical shader: blinn_phong_gouraud.frag
//
// GLSL ES 1.00 / GLSL 1.10 (WebGL1-style) fragment stage for Gouraud shading: it writes the
// colour that blinn_phong_gouraud.vert lit per vertex and the rasterizer interpolated.

#ifdef GL_ES
precision mediump float;
#endif

varying vec3 color;

void main() {
    gl_FragColor = vec4(color, 1.0);
}
