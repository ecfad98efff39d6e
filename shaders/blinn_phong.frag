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
//
// Variants (`halfway variants`): the `HALFWAY_*` macros below choose other forms of the same
// model; none is defined in the canonical shader. halfway's variant mechanism
// (src/variant/) sets them, and its f64 reference follows each form's arithmetic:
//   HALFWAY_SPEC_EXP2          specular power as exp2(s * log2(x))
//   HALFWAY_SPEC_SCHLICK       Schlick's rational approximation x / (s - s*x + x)
//   HALFWAY_SPEC_SQUARINGS=k   x squared k times, x^(2^k); only where s = 2^k
//   HALFWAY_NORM_RSQRT         v * inversesqrt(dot(v, v)) in place of normalize(v)
//   HALFWAY_NO_RENORM          the interpolated normal used as it arrives
//   HALFWAY_GAMMA_SQRT         gamma 2.0 as sqrt(c)
//   HALFWAY_GAMMA_LINEAR       no gamma in the shader: an sRGB attachment encodes
//   HALFWAY_FLAT               a constant colour: the benchmark's floor
//   HALFWAY_STABLE             defined everywhere: scaled, zero-safe unit vectors, a guarded
//                              pow, a falloff clamped at 0.01 units, radiance clamped to 65504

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
#ifdef HALFWAY_FLAT
    gl_FragColor = vec4(0.5, 0.25, 0.125, 1.0);
#else
#ifdef HALFWAY_NO_RENORM
    vec3 normal = normalInterp;
#else
    vec3 normal = UNIT(normalInterp);
#endif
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
    vec3 colorGammaCorrected = sqrt(colorLinear);
#elif defined(HALFWAY_GAMMA_LINEAR)
    vec3 colorGammaCorrected = colorLinear;
#else
    vec3 colorGammaCorrected = pow(colorLinear, vec3(1.0 / screenGamma));
#endif
    gl_FragColor = vec4(colorGammaCorrected, 1.0);
#endif
}
