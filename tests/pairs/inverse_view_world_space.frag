precision highp float;
uniform mat4 u_cameraToWorld;
varying vec3 v_worldPos;
varying vec3 v_normal;
void main() {
    vec3 eye = (u_cameraToWorld * vec4(0.0, 0.0, 0.0, 1.0)).xyz;
    vec3 v = normalize(eye - v_worldPos);
    vec3 n = normalize(v_normal);
    float rim = pow(1.0 - max(dot(n, v), 0.0), 2.0);
    gl_FragColor = vec4(vec3(0.2, 0.5, 0.3) + rim, 1.0);
}
