precision highp float;
uniform vec3 u_palette[4];
uniform float u_weights[4];
varying vec3 v_position;
void main() {
    vec3 c = vec3(0.0);
    for (int i = 0; i < 4; i++) {
        float w = u_weights[i] * (0.5 + 0.5 * sin(float(i + 1) * v_position.x * 3.0 + v_position.y));
        c += u_palette[i] * w;
    }
    gl_FragColor = vec4(c, 1.0);
}
