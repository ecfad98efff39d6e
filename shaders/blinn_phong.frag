// halfway canonical shader: blinn_phong.frag
//
// GLSL ES 1.00 / GLSL 1.10 (WebGL1-style) fragment stage: Blinn–Phong per fragment.
// The classic WebGL1 example of Wikipedia's "Blinn–Phong reflection model" page: view space
// (the eye at the origin), a point light whose power falls off with the squared distance,
// the halfway vector H = normalize(L + V), linear colours gamma-encoded with 1/screenGamma;
// `mode` 1 is Phong, (R·V)^(shininess/4), for comparison. The host sets the uniforms, by
// default to the classic lightPos (1, 1, 1), lightColor (1, 1, 1), lightPower 40,
// ambientColor (0.1, 0, 0), diffuseColor (0.5, 0, 0), specColor (1, 1, 1), shininess 16,
// screenGamma 2.2, mode 0. The variants' forms of the same model: shaders/variants/.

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
    // The interpolated normal is no longer of unit length.
    vec3 normal = normalize(normalInterp);

    vec3 lightDir = lightPos - vertPos;
    // Its squared length for the inverse-square falloff, then its direction.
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
    // The colours are linear: gamma-encode the sum.
    vec3 colorGammaCorrected = pow(colorLinear, vec3(1.0 / screenGamma));

    gl_FragColor = vec4(colorGammaCorrected, 1.0);

}
