#version 110
attribute vec4 vertex;
attribute vec3 normal;
uniform mat4 modelViewProjectionMatrix;
varying vec3 n;
void main() {
    n = normal;
    gl_Position = modelViewProjectionMatrix * vertex;
}
