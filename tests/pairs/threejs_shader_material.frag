precision highp float;
varying vec2 vUv;
varying vec3 vNormal;
void main() {
    vec3 n = normalize(vNormal);
    gl_FragColor = vec4(n * 0.5 + 0.5, 1.0) * vec4(vUv, 1.0, 1.0);
}
