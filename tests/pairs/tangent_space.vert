attribute vec3 position;
attribute vec3 normal;
attribute vec4 tangent;
attribute vec2 uv;
uniform mat4 modelViewMatrix;
uniform mat4 projectionMatrix;
varying vec3 vTangent;
varying vec3 vBitangent;
varying vec2 vUv;
void main() {
    vTangent = tangent.xyz;
    vBitangent = cross(normal, tangent.xyz) * tangent.w;
    vUv = uv;
    gl_Position = projectionMatrix * modelViewMatrix * vec4(position, 1.0);
}
