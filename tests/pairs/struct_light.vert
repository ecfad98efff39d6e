attribute vec3 a_position;
attribute vec3 a_normal;
uniform mat4 u_modelView;
uniform mat4 u_projection;
uniform mat3 u_normalMatrix;
varying vec3 v_normal;
varying vec3 v_viewPos;
void main() {
    vec4 p = u_modelView * vec4(a_position, 1.0);
    v_viewPos = p.xyz;
    v_normal = u_normalMatrix * a_normal;
    gl_Position = u_projection * p;
}
