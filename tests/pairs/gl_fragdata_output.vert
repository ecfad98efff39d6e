attribute vec3 a_position;
attribute vec2 a_st;
uniform mat4 u_mvp;
varying vec2 v_st;
void main() {
    v_st = a_st;
    gl_Position = u_mvp * vec4(a_position, 1.0);
}
