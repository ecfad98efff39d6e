#version 110
varying vec3 n;
void main() {
    gl_FragColor = vec4(normalize(n).zyx * 0.5 + 0.5, 1.0);
}
