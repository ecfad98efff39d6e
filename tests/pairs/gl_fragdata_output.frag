precision highp float;
varying vec2 v_st;
void main() {
    gl_FragData[0] = vec4(v_st, length(v_st - 0.5), 1.0);
}
