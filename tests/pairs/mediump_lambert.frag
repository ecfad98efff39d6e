precision mediump float;
uniform vec3 u_lightDir;
varying vec3 v_normal;
void main() {
    float d = max(dot(normalize(v_normal), normalize(u_lightDir)), 0.0);
    gl_FragColor = vec4(vec3(0.1) + d * vec3(0.9, 0.7, 0.5), 1.0);
}
