// halfway canonical shader: blinn_phong_gouraud.vert
//
// GLSL 1.10 / GLSL ES 1.00 (WebGL1-style) vertex stage for Gouraud shading: the same
// Blinn–Phong model as blinn_phong.frag (same uniforms, same defaults, same Phong `mode`,
// same inverse-square falloff and gamma), evaluated once per vertex. The rasterizer
// interpolates the gamma-corrected colour, as OpenGL's fixed-function pipeline did.
//
// The lighting uniforms have no initializers (GLSL ES 1.00 allows none); the host sets the
// classic defaults: lightPos (1, 1, 1), lightColor (1, 1, 1), lightPower 40,
// ambientColor (0.1, 0, 0), diffuseColor (0.5, 0, 0), specColor (1, 1, 1), shininess 16,
// screenGamma 2.2, mode 0 (Blinn–Phong; 1 is Phong).
//
// Variants: the same `HALFWAY_*` macros as blinn_phong.frag (see there), except
// HALFWAY_NO_RENORM and HALFWAY_FLAT, which concern the fragment stage only.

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

// The specular power x^s, x in [0, 1].
float specularPower(float x, float s) {
#if defined(HALFWAY_SPEC_EXP2)
    return exp2(s * log2(x));
#elif defined(HALFWAY_SPEC_SCHLICK)
    return x / (s - s * x + x);
#elif defined(HALFWAY_SPEC_SQUARINGS)
    float p = x;
    for (int i = 0; i < HALFWAY_SPEC_SQUARINGS; i++) {
        p = p * p;
    }
    return p;
#else
    return pow(x, s);
#endif
}

vec3 unit(vec3 v) {
#ifdef HALFWAY_NORM_RSQRT
    return v * inversesqrt(dot(v, v));
#else
    return normalize(v);
#endif
}

void main() {
    vec4 vertPos4 = modelview * vec4(inputPosition, 1.0);
    vec3 vertPos = vec3(vertPos4) / vertPos4.w;
    vec3 normal = unit(vec3(normalMat * vec4(inputNormal, 0.0)));
    gl_Position = projection * vertPos4;

    vec3 lightDir = lightPos - vertPos;
    float distance = dot(lightDir, lightDir);
    lightDir = unit(lightDir);

    float lambertian = max(dot(lightDir, normal), 0.0);
    float specular = 0.0;

    if (lambertian > 0.0) {
        vec3 viewDir = unit(-vertPos);
        if (mode == 1) {
            vec3 reflectDir = reflect(-lightDir, normal);
            float specAngle = max(dot(reflectDir, viewDir), 0.0);
            specular = specularPower(specAngle, shininess / 4.0);
        } else {
            vec3 halfDir = unit(lightDir + viewDir);
            float specAngle = max(dot(halfDir, normal), 0.0);
            specular = specularPower(specAngle, shininess);
        }
    }

    vec3 colorLinear = ambientColor
        + diffuseColor * lambertian * lightColor * lightPower / distance
        + specColor * specular * lightColor * lightPower / distance;
#if defined(HALFWAY_GAMMA_SQRT)
    color = sqrt(colorLinear);
#elif defined(HALFWAY_GAMMA_LINEAR)
    color = colorLinear;
#else
    color = pow(colorLinear, vec3(1.0 / screenGamma));
#endif
}
