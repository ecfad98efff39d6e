precision highp float;
uniform vec3 u_fogColor;
uniform float u_fogNear;
uniform float u_fogFar;
varying float v_depth;
varying vec3 v_normal;
void main() {
    vec3 c = normalize(v_normal) * 0.5 + 0.5;
    float f = smoothstep(u_fogNear, u_fogFar, v_depth);
    gl_FragColor = vec4(mix(c, u_fogColor, f), 1.0);
}
