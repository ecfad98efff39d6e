attribute vec3 a_position;
attribute vec2 a_uv;
uniform mat4 u_mvp;
uniform mat2 u_rotation;
varying vec2 v_uv;
void main() {
    v_uv = u_rotation * (a_uv - 0.5) + 0.5;
    gl_Position = u_mvp * vec4(a_position, 1.0);
}
