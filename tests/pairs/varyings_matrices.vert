attribute vec3 a_position;
attribute vec3 a_normal;
uniform mat4 u_mvp;
varying mat3 v_basis;
varying mat4 v_frame;
void main() {
    vec3 n = normalize(a_normal);
    vec3 t = normalize(cross(n, vec3(0.3, 1.0, 0.2)));
    v_basis = mat3(t, cross(n, t), n);
    v_frame = mat4(vec4(a_position, 1.0), vec4(n, 0.0), vec4(0.25), vec4(0.0, 0.5, 1.0, 1.0));
    gl_Position = u_mvp * vec4(a_position, 1.0);
}
