attribute vec2 a_position;
attribute float a_size;
attribute vec2 a_offset;
varying vec2 v_offset;
void main() {
    v_offset = a_offset;
    gl_PointSize = a_size;
    gl_Position = vec4(a_position + a_offset * 0.1, 0.0, 1.0);
}
