// halfway canonical shader: blinn_phong.frag
//
// GLSL ES 1.00 / GLSL 1.10 (WebGL1-style) fragment stage: Blinn–Phong per fragment, with
// the halfway vector H = normalize(L + V), and a Phong mode for comparison.
//
// Conventions (from the classic WebGL1 example on Wikipedia's "Blinn–Phong reflection
// model" page):
// - Everything is in view space: the eye is at the origin, so V = normalize(-vertPos).
// - `lightPos` is a point light; its contribution falls off with the inverse square of the
//   distance (`lightPower / distance²`).
// - `mode` 0 is Blinn–Phong: (N·H)^shininess. `mode` 1 is Phong: (R·V)^(shininess/4) with
//   R = reflect(-L, N); the quarter exponent makes the two highlights about the same size.
// - Dot products are clamped at zero, and there is no specular term where N·L <= 0 (the
//   light is behind the surface).
// - The colours are linear; the result is gamma-corrected with 1/screenGamma.
//
// GLSL ES 1.00 allows no initializers on uniforms, so the defaults live with the host (the
// classic values, which halfway's scenes use unless told otherwise):
//   lightPos (1, 1, 1), lightColor (1, 1, 1), lightPower 40, ambientColor (0.1, 0, 0),
//   diffuseColor (0.5, 0, 0), specColor (1, 1, 1), shininess 16, screenGamma 2.2, mode 0.

#ifdef GL_ES
precision mediump float;
#endif

varying vec3 normalInterp;
varying vec3 vertPos;

uniform int mode;
uniform vec3 lightPos;
uniform vec3 lightColor;
uniform float lightPower;
uniform vec3 ambientColor;
uniform vec3 diffuseColor;
uniform vec3 specColor;
uniform float shininess;
uniform float screenGamma;

void main() {
    vec3 normal = normalize(normalInterp);
    vec3 lightDir = lightPos - vertPos;
    float distance = dot(lightDir, lightDir);
    lightDir = normalize(lightDir);

    float lambertian = max(dot(lightDir, normal), 0.0);
    float specular = 0.0;

    if (lambertian > 0.0) {
        vec3 viewDir = normalize(-vertPos);
        if (mode == 1) {
            vec3 reflectDir = reflect(-lightDir, normal);
            float specAngle = max(dot(reflectDir, viewDir), 0.0);
            specular = pow(specAngle, shininess / 4.0);
        } else {
            vec3 halfDir = normalize(lightDir + viewDir);
            float specAngle = max(dot(halfDir, normal), 0.0);
            specular = pow(specAngle, shininess);
        }
    }

    vec3 colorLinear = ambientColor
        + diffuseColor * lambertian * lightColor * lightPower / distance
        + specColor * specular * lightColor * lightPower / distance;
    vec3 colorGammaCorrected = pow(colorLinear, vec3(1.0 / screenGamma));
    gl_FragColor = vec4(colorGammaCorrected, 1.0);
}
