attribute vec2 a_position;
attribute vec3 a_color;
varying vec3 v_color;
void main() {
    v_color = a_color;
    gl_PointSize = 10.0;
    gl_Position = vec4(a_position, 0.0, 1.0);
}
