precision highp float;
uniform mat4 u_invProj;
varying vec4 v_clip;
void main() {
    vec4 view = u_invProj * v_clip;
    gl_FragColor = vec4(fract(-view.z * 0.5), abs(view.x) * 0.5, abs(view.y) * 0.5, 1.0);
}
