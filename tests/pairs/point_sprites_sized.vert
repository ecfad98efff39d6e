attribute vec3 position;
uniform float u_pointSize;
varying float v_shade;
void main() {
    v_shade = position.x * 0.5 + 0.5;
    gl_PointSize = u_pointSize;
    gl_Position = vec4(position, 1.0);
}
