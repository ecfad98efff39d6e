attribute vec3 aPos;
attribute vec3 aNormal;
uniform mat4 uMVP;
varying vec3 Normal;
void main() {
    Normal = aNormal;
    gl_Position = uMVP * vec4(aPos, 1.0);
}
