attribute vec3 a_position;
attribute vec3 a_normal;
attribute vec2 a_uv;
uniform mat4 u_mvp;
varying float v_f;
varying vec2 v_v2;
varying vec3 v_v3;
varying vec4 v_v4;
varying mat2 v_m2;
varying vec2 v_arr[2];
void main() {
    v_f = a_position.y * 0.5 + 0.5;
    v_v2 = a_uv;
    v_v3 = a_normal * 0.5 + 0.5;
    v_v4 = vec4(a_position * 0.25 + 0.5, 1.0);
    v_m2 = mat2(a_uv.x, a_uv.y, 1.0 - a_uv.x, 0.5);
    v_arr[0] = a_uv.yx;
    v_arr[1] = vec2(a_normal.z, a_position.x) * 0.5 + 0.5;
    gl_Position = u_mvp * vec4(a_position, 1.0);
}
