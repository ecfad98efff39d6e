precision highp float;
varying vec3 worldPos;
void main() {
    gl_FragColor = vec4(fract(worldPos * 1.5), 1.0);
}
