precision highp float;
struct Lamp {
    vec3 direction;
    vec3 color;
};
uniform Lamp u_lamps[2];
varying vec3 v_normal;
void main() {
    vec3 n = normalize(v_normal);
    vec3 c = vec3(0.02);
    for (int i = 0; i < 2; i++) {
        c += u_lamps[i].color * max(dot(n, normalize(u_lamps[i].direction)), 0.0);
    }
    gl_FragColor = vec4(c, 1.0);
}
