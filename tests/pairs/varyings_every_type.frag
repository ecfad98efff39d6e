precision highp float;
varying float v_f;
varying vec2 v_v2;
varying vec3 v_v3;
varying vec4 v_v4;
varying mat2 v_m2;
varying vec2 v_arr[2];
void main() {
    vec2 m = v_m2 * vec2(0.5, 0.25);
    gl_FragColor = vec4(v_f * 0.2 + v_v2.x * 0.2 + v_v3.r * 0.3 + v_arr[0].x * 0.3,
                        v_v2.y * 0.3 + v_v4.g * 0.3 + m.x * 0.4,
                        v_v3.b * 0.3 + v_v4.b * 0.3 + m.y * 0.2 + v_arr[1].y * 0.2,
                        1.0);
}
