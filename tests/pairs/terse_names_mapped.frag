precision highp float;
varying vec3 vn;
void main() {
    gl_FragColor = vec4(normalize(vn) * 0.5 + 0.5, 1.0);
}
