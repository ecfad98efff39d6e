precision highp float;
varying float vDiffuse;
void main() {
    gl_FragColor = vec4(vec3(0.15, 0.1, 0.05) + vDiffuse * vec3(0.8, 0.6, 0.3), 1.0);
}
