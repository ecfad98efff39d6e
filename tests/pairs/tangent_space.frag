precision highp float;
varying vec3 vTangent;
varying vec3 vBitangent;
varying vec2 vUv;
void main() {
    vec3 c = abs(vTangent) * 0.6 + abs(vBitangent) * 0.3 + vec3(vUv, 0.0) * 0.1;
    gl_FragColor = vec4(c, 1.0);
}
