precision highp float;
uniform vec3 u_lightPos;
uniform vec3 u_diffuse;
uniform float u_shininess;
varying vec3 fragNormal;
varying vec3 fragPos;
void main() {
    vec3 n = normalize(fragNormal);
    vec3 l = normalize(u_lightPos - fragPos);
    vec3 r = reflect(-l, n);
    vec3 v = normalize(-fragPos);
    float d = max(dot(n, l), 0.0);
    float s = pow(max(dot(r, v), 0.0), u_shininess);
    gl_FragColor = vec4(u_diffuse * d + vec3(s), 1.0);
}
