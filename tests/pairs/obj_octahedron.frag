precision highp float;
varying vec3 vNormal;
varying vec2 vUv;
void main() {
    vec3 n = normalize(vNormal);
    float light = 0.3 + 0.7 * max(dot(n, normalize(vec3(0.4, 0.8, 0.6))), 0.0);
    gl_FragColor = vec4(vec3(vUv, 0.6) * light, 1.0);
}
