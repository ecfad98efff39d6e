attribute vec3 p;
attribute vec3 n;
uniform mat4 xf;
uniform mat4 mv;
varying vec3 vn;
void main() {
    vn = mat3(mv) * n;
    gl_Position = xf * vec4(p, 1.0);
}
