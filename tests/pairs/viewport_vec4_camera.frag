precision highp float;
varying vec3 v_toEye;
varying vec3 v_normal;
void main() {
    float k = max(dot(normalize(v_toEye), normalize(v_normal)), 0.0);
    gl_FragColor = vec4(k, k * k, 0.3, 1.0);
}
