attribute vec3 a_position;
attribute vec3 a_normal;
attribute vec4 a_tint;
uniform mat4 u_mvp;
varying vec4 v_tint;
varying vec3 v_normal;
void main() {
    v_tint = a_tint;
    v_normal = a_normal;
    gl_Position = u_mvp * vec4(a_position, 1.0);
}
