precision highp float;
uniform vec3 u_colorA;
uniform vec3 u_colorB;
uniform float u_scale;
varying vec2 v_uv;
void main() {
    // Anti-aliased by hand (ESSL 1.00 has no fwidth without an extension): soft edges.
    vec2 s = smoothstep(0.35, 0.65, abs(fract(v_uv * u_scale * 0.5) * 2.0 - 1.0));
    float k = s.x + s.y - 2.0 * s.x * s.y;
    gl_FragColor = vec4(mix(u_colorA, u_colorB, k), 1.0);
}
