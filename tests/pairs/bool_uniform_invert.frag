precision highp float;
uniform bool u_invert;
uniform bvec2 u_flip;
varying vec2 v_texcoord;
void main() {
    vec2 t = v_texcoord;
    if (u_flip.x) t.x = 1.0 - t.x;
    if (u_flip.y) t.y = 1.0 - t.y;
    vec3 c = vec3(t, 0.5);
    gl_FragColor = vec4(u_invert ? 1.0 - c : c, 1.0);
}
