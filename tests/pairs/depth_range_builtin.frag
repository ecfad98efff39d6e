precision highp float;
void main() {
    float d = (gl_FragCoord.z - gl_DepthRange.near) / gl_DepthRange.diff;
    gl_FragColor = vec4(fract(d * 20.0), gl_DepthRange.far * 0.5, d, 1.0);
}
