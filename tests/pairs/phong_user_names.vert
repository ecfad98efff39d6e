attribute vec3 inPos;
attribute vec3 inNormal;
uniform mat4 u_modelViewMatrix;
uniform mat4 u_projectionMatrix;
uniform mat3 u_normalMatrix;
varying vec3 fragNormal;
varying vec3 fragPos;
void main() {
    vec4 p = u_modelViewMatrix * vec4(inPos, 1.0);
    fragPos = p.xyz;
    fragNormal = u_normalMatrix * inNormal;
    gl_Position = u_projectionMatrix * p;
}
