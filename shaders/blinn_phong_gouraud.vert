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

#if defined(HALFWAY_STABLE)
// Scaled by 4 / (the largest component) before squaring (no overflow or underflow in the
// dot product; 4/m is a normal float for every m in [2^-125, 2^128), one division in place of
// three); smaller vectors (which a GPU may flush to zero) become the zero vector, and it
// stays zero: normalize(0) and inversesqrt(0) are undefined.
vec3 safeUnit(vec3 v) {
    float m = max(max(abs(v.x), abs(v.y)), abs(v.z));
    if (m > 2.3509887e-38) { // 2^-125 (in f16 it is 0: there the test is m > 0)
        vec3 w = v * (4.0 / m);
        return w * inversesqrt(dot(w, w));
    }
    return vec3(0.0);
}
#define UNIT(v) safeUnit(v)
// L + V of two unit (or zero) vectors is at most 2 long: only its zero needs a guard.
#define HALF_UNIT(v) ((v) * inversesqrt(max(dot(v, v), 1e-30)))
// pow(x, s) is undefined for x = 0 and s <= 0 (GLSL ES 1.00, 8.2): x^0 is 1, 0^s is 0.
#define GUARDED_POWER(x, s) ((s) > 0.0 ? ((x) > 0.0 ? SPECULAR_POWER(min(x, 1.0), s) : 0.0) : 1.0)
#elif defined(HALFWAY_NORM_RSQRT)
#define UNIT(v) ((v) * inversesqrt(dot(v, v)))
#else
#define UNIT(v) normalize(v)
#endif
#ifndef HALFWAY_STABLE
#define GUARDED_POWER(x, s) SPECULAR_POWER(x, s)
#define HALF_UNIT(v) UNIT(v)
#endif

void main() {
    vec4 vertPos4 = modelview * vec4(inputPosition, 1.0);
    vec3 vertPos = vec3(vertPos4) / vertPos4.w;
    vec3 normal = UNIT(vec3(normalMat * vec4(inputNormal, 0.0)));
    gl_Position = projection * vertPos4;

    vec3 lightDir = lightPos - vertPos;
#ifdef HALFWAY_STABLE
    // The falloff without squaring a large distance: lightPower / reach^2 / |d / reach|^2,
    // with reach (the largest component) at least 0.01 and the power at most 65504; the
    // scaled vector is also the one normalised (zero below the smallest normal float).
    float reach = max(max(max(abs(lightDir.x), abs(lightDir.y)), abs(lightDir.z)), 0.01);
    float inverseReach = 1.0 / reach;
    vec3 scaled = lightDir * inverseReach;
    float scaled2 = dot(scaled, scaled);
    float falloff = min(lightPower, 65504.0) * inverseReach * inverseReach / max(scaled2, 1.0);
    lightDir = scaled2 > 1.1754942e-38 ? scaled * inversesqrt(scaled2) : vec3(0.0);
#else
    float distance = dot(lightDir, lightDir);
    lightDir = UNIT(lightDir);
#endif

    float lambertian = max(dot(lightDir, normal), 0.0);
    float specular = 0.0;

    if (lambertian > 0.0) {
        vec3 viewDir = UNIT(-vertPos);
        if (mode == 1) {
            vec3 reflectDir = reflect(-lightDir, normal);
            float specAngle = max(dot(reflectDir, viewDir), 0.0);
            specular = GUARDED_POWER(specAngle, shininess / 4.0);
        } else {
            vec3 halfDir = HALF_UNIT(lightDir + viewDir);
            float specAngle = max(dot(halfDir, normal), 0.0);
            specular = GUARDED_POWER(specAngle, shininess);
        }
    }

#ifdef HALFWAY_STABLE
    // Colours at most 65504, the scalar factors first, the sum clamped to [0, 65504].
    vec3 big = vec3(65504.0);
    vec3 lightBounded = min(lightColor, big);
    vec3 colorLinear = clamp(min(ambientColor, big)
        + min(diffuseColor, big) * lightBounded * (lambertian * falloff)
        + min(specColor, big) * lightBounded * (specular * falloff), 0.0, 65504.0);
#else
    vec3 colorLinear = ambientColor
        + diffuseColor * lambertian * lightColor * lightPower / distance
        + specColor * specular * lightColor * lightPower / distance;
#endif
#if defined(HALFWAY_GAMMA_SQRT)
    color = sqrt(colorLinear);
#elif defined(HALFWAY_GAMMA_LINEAR)
    color = colorLinear;
#else
    color = pow(colorLinear, vec3(1.0 / screenGamma));
#endif
}
