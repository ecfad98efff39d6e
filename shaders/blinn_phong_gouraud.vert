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

// The variant forms, as macros so that the canonical code reads as it always has.
// SPECULAR_POWER(x, s) is x^s for x in [0, 1]; UNIT(v) brings v to unit length.
#if defined(HALFWAY_SPEC_EXP2)
#define SPECULAR_POWER(x, s) exp2((s) * log2(x))
#elif defined(HALFWAY_SPEC_SCHLICK)
#define SPECULAR_POWER(x, s) ((x) / ((s) - (s) * (x) + (x)))
#elif defined(HALFWAY_SPEC_SQUARINGS)
float squarings(float x) {
    float p = x;
    for (int i = 0; i < HALFWAY_SPEC_SQUARINGS; i++) {
        p = p * p;
    }
    return p;
}
#define SPECULAR_POWER(x, s) squarings(x)
#else
#define SPECULAR_POWER(x, s) pow(x, s)
#endif

#ifdef HALFWAY_NORM_RSQRT
#define UNIT(v) ((v) * inversesqrt(dot(v, v)))
#else
#define UNIT(v) normalize(v)
#endif

void main() {
    vec4 vertPos4 = modelview * vec4(inputPosition, 1.0);
    vec3 vertPos = vec3(vertPos4) / vertPos4.w;
    vec3 normal = UNIT(vec3(normalMat * vec4(inputNormal, 0.0)));
    gl_Position = projection * vertPos4;

    vec3 lightDir = lightPos - vertPos;
    float distance = dot(lightDir, lightDir);
    lightDir = UNIT(lightDir);

    float lambertian = max(dot(lightDir, normal), 0.0);
    float specular = 0.0;

    if (lambertian > 0.0) {
        vec3 viewDir = UNIT(-vertPos);
        if (mode == 1) {
            vec3 reflectDir = reflect(-lightDir, normal);
            float specAngle = max(dot(reflectDir, viewDir), 0.0);
            specular = SPECULAR_POWER(specAngle, shininess / 4.0);
        } else {
            vec3 halfDir = UNIT(lightDir + viewDir);
            float specAngle = max(dot(halfDir, normal), 0.0);
            specular = SPECULAR_POWER(specAngle, shininess);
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
