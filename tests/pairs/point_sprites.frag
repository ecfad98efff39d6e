precision highp float;
varying vec3 v_color;
void main() {
    vec2 d = gl_PointCoord - vec2(0.5);
    if (dot(d, d) > 0.25) discard;
    gl_FragColor = vec4(v_color * (1.0 - 2.0 * length(d)), 1.0);
}
