// halfway canonical shader: blinn_phong_gouraud.vert
//
// GLSL 1.10 / GLSL ES 1.00 (WebGL1-style) vertex stage: Blinn–Phong per vertex (Gouraud).
// blinn_phong.frag's model once per vertex, as OpenGL's fixed-function pipeline lit: the
// rasterizer interpolates the gamma-encoded colour. The transforms are blinn_phong.vert's;
// from `lightDir` to the linear colour, main is blinn_phong.frag's lighting, line for line
// (tests/core/variants.rs holds the two equal, and the variants write the same forms into
// both). The host sets the uniforms, by default to blinn_phong.frag's classic values.

attribute vec3 inputPosition;
attribute vec3 inputNormal;

uniform mat4 projection, modelview, normalMat;

uniform int mode;
uniform vec3 lightPos;
uniform vec3 lightColor;
uniform float lightPower;
uniform vec3 ambientColor;
uniform vec3 diffuseColor;
uniform vec3 specColor;
uniform float shininess;
uniform float screenGamma;

varying vec3 color;

void main() {
    vec4 vertPos4 = modelview * vec4(inputPosition, 1.0);
    vec3 vertPos = vec3(vertPos4) / vertPos4.w;
    vec3 normal = normalize(vec3(normalMat * vec4(inputNormal, 0.0)));
    gl_Position = projection * vertPos4;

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
    color = pow(colorLinear, vec3(1.0 / screenGamma));

}
