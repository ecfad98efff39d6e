precision highp float;
uniform int u_octaves;
varying vec2 v_uv;
void main() {
    float v = 0.0;
    float amp = 0.5;
    vec2 p = v_uv * 4.0;
    for (int i = 0; i < 8; i++) {
        if (i >= u_octaves) break;
        v += amp * (0.5 + 0.5 * sin(p.x) * cos(p.y));
        p *= 2.0;
        amp *= 0.5;
    }
    gl_FragColor = vec4(v, v * v, 1.0 - v, 1.0);
}
