attribute vec3 a_position;
uniform mat4 u_mvp;
varying vec4 v_clip;
void main() {
    gl_Position = u_mvp * vec4(a_position, 1.0);
    v_clip = gl_Position;
}
