precision highp float;
varying vec3 ex_Colour;
void main() {
    gl_FragColor = vec4(ex_Colour.bgr, 1.0);
}
