precision highp float;
varying vec3 v_position;
void main() {
    vec3 c = v_position * 0.25 + 0.5;
    gl_FragColor = gl_FrontFacing ? vec4(c, 1.0) : vec4(1.0 - c, 1.0);
}
