precision highp float;
varying vec3 vWorldNormal;
varying vec3 vViewDir;
void main() {
    float f = 1.0 - max(dot(normalize(vWorldNormal), normalize(vViewDir)), 0.0);
    gl_FragColor = vec4(vec3(0.1, 0.2, 0.6) + vec3(f * f * f), 1.0);
}
