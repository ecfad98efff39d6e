attribute vec3 a_position;
attribute vec3 a_normal;
uniform mat4 u_worldView;
uniform mat4 u_projection;
varying float v_depth;
varying vec3 v_normal;
void main() {
    vec4 p = u_worldView * vec4(a_position, 1.0);
    v_depth = -p.z;
    v_normal = a_normal;
    gl_Position = u_projection * p;
}
