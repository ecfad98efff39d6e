attribute vec3 a_position;
attribute vec3 a_normal;
uniform mat4 u_mvp;
uniform vec3 u_worldCameraPosition;
varying vec3 v_reflect;
void main() {
    vec3 i = normalize(a_position - u_worldCameraPosition);
    v_reflect = reflect(i, normalize(a_normal));
    gl_Position = u_mvp * vec4(a_position, 1.0);
}
