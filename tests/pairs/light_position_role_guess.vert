attribute vec3 position;
attribute vec3 normal;
uniform mat4 modelViewMatrix;
uniform mat4 projectionMatrix;
uniform mat3 normalMatrix;
uniform vec3 lightPosition;
varying float vDiffuse;
void main() {
    vec4 p = modelViewMatrix * vec4(position, 1.0);
    vec3 n = normalize(normalMatrix * normal);
    vDiffuse = max(dot(n, normalize(lightPosition - p.xyz)), 0.0);
    gl_Position = projectionMatrix * p;
}
