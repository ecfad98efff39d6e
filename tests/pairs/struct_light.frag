precision highp float;
struct Light {
    vec3 position;
    vec3 color;
    float intensity;
};
uniform Light u_light;
varying vec3 v_normal;
varying vec3 v_viewPos;
void main() {
    vec3 n = normalize(v_normal);
    vec3 l = normalize(u_light.position - v_viewPos);
    float d = max(dot(n, l), 0.0);
    gl_FragColor = vec4(u_light.color * d * u_light.intensity + 0.05, 1.0);
}
