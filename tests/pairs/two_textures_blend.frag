precision highp float;
uniform sampler2D u_image0;
uniform sampler2D u_image1;
uniform float u_mix;
varying vec2 v_texCoord;
void main() {
    vec4 a = texture2D(u_image0, v_texCoord);
    vec4 b = texture2D(u_image1, v_texCoord * 2.0);
    gl_FragColor = mix(a, b, u_mix);
}
