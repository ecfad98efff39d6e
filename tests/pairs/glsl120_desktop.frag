#version 120
uniform float gain = 0.75;
uniform vec3 base = vec3(0.2, 0.1, 0.4);
varying vec3 vNormal;
void main() {
    vec3 n = normalize(vNormal);
    gl_FragColor = vec4(base + gain * max(n.y, 0.0) * vec3(1.0, 0.9, 0.7), 1.0);
}
