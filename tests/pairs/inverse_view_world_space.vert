attribute vec3 a_position;
attribute vec3 a_normal;
uniform mat4 u_mvp;
uniform mat4 u_cameraToWorld;
varying vec3 v_worldPos;
varying vec3 v_normal;
void main() {
    v_worldPos = a_position;
    v_normal = a_normal;
    gl_Position = u_mvp * vec4(a_position, 1.0);
}
