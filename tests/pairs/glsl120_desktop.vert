#version 120
attribute vec3 position;
attribute vec3 normal;
uniform mat4 mvp;
varying vec3 vNormal;
void main() {
    vNormal = normal;
    gl_Position = mvp * vec4(position, 1.0);
}
