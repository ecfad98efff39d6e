precision highp float;
uniform samplerCube u_env;
varying vec3 v_reflect;
void main() {
    gl_FragColor = textureCube(u_env, v_reflect);
}
