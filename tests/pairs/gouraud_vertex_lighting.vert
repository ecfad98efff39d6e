attribute vec3 aPosition;
attribute vec3 aNormal;
uniform mat4 uModelView;
uniform mat4 uProjection;
uniform mat3 uNormalMatrix;
uniform vec3 uLightPos;
varying vec3 vColor;
void main() {
    vec4 p = uModelView * vec4(aPosition, 1.0);
    vec3 n = normalize(uNormalMatrix * aNormal);
    vec3 l = normalize(uLightPos - p.xyz);
    vec3 v = normalize(-p.xyz);
    vec3 h = normalize(l + v);
    float diff = max(dot(n, l), 0.0);
    float spec = diff > 0.0 ? pow(max(dot(n, h), 0.0), 32.0) : 0.0;
    vColor = vec3(0.05, 0.05, 0.1) + diff * vec3(0.2, 0.5, 0.8) + spec * vec3(1.0);
    gl_Position = uProjection * p;
}
