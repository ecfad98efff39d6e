attribute vec3 a_position;
attribute vec3 a_normal;
uniform mat4 u_mvp;
uniform vec4 u_eye;
varying vec3 v_toEye;
varying vec3 v_normal;
void main() {
    v_toEye = u_eye.xyz / u_eye.w - a_position;
    v_normal = a_normal;
    gl_Position = u_mvp * vec4(a_position, 1.0);
}
