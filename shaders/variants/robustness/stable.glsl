// `stable` (HALFWAY_STABLE), and `fp16_safe` (HALFWAY_STABLE with HALFWAY_FP16_SAFE): the same
// model defined everywhere. Scaled, zero-safe unit vectors in place of normalize (whose zero
// GLSL leaves undefined), a guarded pow, a falloff clamped at 0.01 units and radiance clamped
// to 65504; fp16_safe sizes the floors and bounds for f16 and takes the highlight from
// 1 - N.H = |N x H|^2 / (1 + N.H). Where the guards depend on the specular form, they test
// its define (HALFWAY_SPEC_*).
//
// The floors and bounds of the guarded code, sized for f32, or with HALFWAY_FP16_SAFE for
// f16 (where 2^-125 and 1e-30 round to 0 and the product of two 65504s overflows):
//   SAFE_TINY        vectors whose largest component is at most this become zero;
//   SAFE_HALF_FLOOR  |L + V|^2 at most this: no half vector (L = -V);
//   SAFE_COLOR       the bound of every colour;
//   SAFE_BOUND(c)    each colour at most SAFE_COLOR before it is multiplied (f16), or left
//                    (f32: the products below are bounded, the sum is clamped);
//   SAFE_CLAMP(x)    each product of the falloff saturates at 65504 (f16) or is left (f32);
//   SAFE_PAIR(c, l)  colour times light colour, at most 255 in f16 (255 * 255 < 65504), at
//                    most 65504 in f32 (a product of two finite colours may be Inf: the
//                    bound makes it finite, and Inf times a zero factor would be NaN);
//   INVERSE_LENGTH(q) 1 / sqrt(q) for a length^2 q, shared by the light vector and the
//                    falloff (f32: q floored at 2^-126, the smallest normal float, so a zero
//                    vector stays zero without a comparison; f16: 0 at or below the largest
//                    f32 subnormal, which f16 rounds to 0: the test is q > 0);
//   SAFE_FACTOR(x)   lambertian or highlight times falloff, at most 85 in f16, so that the
//                    ambient and two terms of 255 * 85 stay below 65504.
#if defined(HALFWAY_FP16_SAFE)
#define SAFE_TINY 6.1035156e-5
#define SAFE_HALF_FLOOR 6.1035156e-5
#define SAFE_COLOR 255.0
#define SAFE_BOUND(c) min(c, vec3(SAFE_COLOR))
#define SAFE_CLAMP(x) min(x, 65504.0)
#define SAFE_PAIR(c, l) min((c) * (l), 255.0)
#define INVERSE_LENGTH(q) ((q) > 1.1754942e-38 ? inversesqrt(q) : 0.0)
#define SAFE_FACTOR(x) min(x, 85.0)
#else
#define SAFE_TINY 2.3509887e-38
#define SAFE_HALF_FLOOR 1e-30
#define SAFE_COLOR 65504.0
#define SAFE_BOUND(c) (c)
#define SAFE_CLAMP(x) (x)
#define SAFE_PAIR(c, l) min((c) * (l), vec3(SAFE_COLOR))
#define INVERSE_LENGTH(q) inversesqrt(max(q, 1.1754944e-38))
#define SAFE_FACTOR(x) (x)
#endif
// Scaled by 4 / (the largest component) before squaring (no overflow or underflow in the
// dot product; 4/m is a normal float for every m in (SAFE_TINY, the largest float), one
// division in place of three); smaller vectors (which a GPU may flush to zero) become the
// zero vector, and it stays zero: normalize(0) and inversesqrt(0) are undefined. (f32's
// 2^-125 is 0 in f16: there the test is m > 0.) Branch-free: a scaled vector's largest
// component is 4, so |w|^2 >= 16 and the floor of 1 only ever acts on the zero vector.
vec3 safeUnit(vec3 v) {
    float m = max(max(abs(v.x), abs(v.y)), abs(v.z));
    vec3 w = v * (m > SAFE_TINY ? 4.0 / m : 0.0);
    return w * inversesqrt(max(dot(w, w), 1.0));
}
#define UNIT(v) safeUnit(v)
#if defined(HALFWAY_FP16_SAFE)
// L + V of two unit (or zero) vectors is at most 2 long; near zero there is no half vector
// (a shortened one would make 1 - N.H from the cross product wrong).
vec3 halfUnit(vec3 v) {
    float h2 = dot(v, v);
    return h2 > SAFE_HALF_FLOOR ? v * inversesqrt(h2) : vec3(0.0);
}
#define HALF_UNIT(v) halfUnit(v)
// The highlight (N.H)^s from t = 1 - N.H = |N x H|^2 / (1 + N.H) (Filament's half-precision
// specular lobe): near the highlight N.H lies within an f16 rounding of 1, an error that the
// exponent multiplies, while the cross product keeps t's relative precision. The lobe is then
// computed from t without forming N.H again, in the variant's specular form:
#if defined(HALFWAY_SPEC_SCHLICK)
// x / (s - s*x + x) with x = 1 - t.
#define LOBE_FROM_T(t, s) ((1.0 - (t)) / ((s) * (t) + (1.0 - (t))))
#elif defined(HALFWAY_SPEC_SQUARINGS)
// (1 - t)^2 = 1 - t(2 - t), k times.
float lobeFromT(float t) {
    float u = t;
    for (int i = 0; i < HALFWAY_SPEC_SQUARINGS; i++) {
        u = u * (2.0 - u);
    }
    return 1.0 - u;
}
#define LOBE_FROM_T(t, s) lobeFromT(t)
#else
// exp2(s * log2(1 - t)), with log(1 - t) = -2 atanh(t / (2 - t)) by four terms of its series
// below t = 1/2 (truncation under 2e-5 relative); from 1/2 on, 1 - t is exact.
float lobeFromT(float t, float s) {
    if (t < 0.5) {
        float u = t / (2.0 - t);
        float u2 = u * u;
        float lnx = -2.0 * u * (1.0 + u2 * (0.33333334 + u2 * (0.2 + u2 * 0.14285715)));
        return exp2(s * (lnx * 1.44269504));
    }
    return SPECULAR_POWER(1.0 - t, s);
}
#define LOBE_FROM_T(t, s) lobeFromT(t, s)
#endif
// GUARDED_POWER's cases: x^0 is 1, 0^s is 0. HIGHLIGHT(x, n, h, s) is the Blinn-Phong
// highlight of x = max(N.H, 0): here from n and h, which fp16_safe reads in place of x.
float halfLobe(vec3 n, vec3 h, float s) {
    if (!(s > 0.0)) {
        return 1.0;
    }
    float nh = dot(n, h);
    if (!(nh > 0.0)) {
        return 0.0;
    }
    vec3 c = cross(n, h);
    return LOBE_FROM_T(min(dot(c, c) / (1.0 + nh), 1.0), s);
}
#define HIGHLIGHT(x, n, h, s) halfLobe(n, h, s)
#else
// L + V of two unit (or zero) vectors is at most 2 long: only its zero needs a guard.
#define HALF_UNIT(v) ((v) * inversesqrt(max(dot(v, v), SAFE_HALF_FLOOR)))
#define HIGHLIGHT(x, n, h, s) GUARDED_POWER(x, s)
#endif
// pow(x, s) is undefined for x = 0 and s <= 0 (GLSL ES 1.00, 8.2): x^0 is 1. For s > 0,
// pow(0, s), Schlick's form and the squarings give 0^s = 0 as they stand; only
// exp2(s * log2(x)) needs x > 0 (log2 is undefined for x <= 0).
#if defined(HALFWAY_SPEC_EXP2)
#define GUARDED_POWER(x, s) ((s) > 0.0 ? ((x) > 0.0 ? SPECULAR_POWER(min(x, 1.0), s) : 0.0) : 1.0)
#else
#define GUARDED_POWER(x, s) ((s) > 0.0 ? SPECULAR_POWER(min(x, 1.0), s) : 1.0)
#endif

//@ in place of:
//@     float distance = dot(lightDir, lightDir);
//@     lightDir = normalize(lightDir);
//@ write:
    // The falloff without squaring a large distance: lightPower / reach^2 / |d / reach|^2,
    // with reach (the largest component) at least 0.01 and the power at most 65504; the
    // scaled vector is also the one normalised, and 1 / |d / reach|^2 (at most 1: it is 1
    // where reach is the floor) is the square of its inverse length. (Where the light vector
    // is zero, lambertian and specular are 0 and the falloff does not matter.)
    float reach = max(max(max(abs(lightDir.x), abs(lightDir.y)), abs(lightDir.z)), 0.01);
    float inverseReach = 1.0 / reach;
    vec3 scaled = lightDir * inverseReach;
    float scaled2 = dot(scaled, scaled);
    float inverseLength = INVERSE_LENGTH(scaled2);
    float falloff = SAFE_CLAMP(SAFE_CLAMP(min(lightPower, 65504.0) * inverseReach) * inverseReach)
        * min(inverseLength * inverseLength, 1.0);
    lightDir = scaled * inverseLength;
//@ end

//@ in place of:
//@     vec3 colorLinear = ambientColor
//@         + diffuseColor * lambertian * lightColor * lightPower / distance
//@         + specColor * specular * lightColor * lightPower / distance;
//@ write:
    // Colours and their products bounded, the scalar factors first, the sum clamped to
    // [0, 65504].
    vec3 lightBounded = SAFE_BOUND(lightColor);
    vec3 colorLinear = clamp(SAFE_BOUND(ambientColor)
        + SAFE_PAIR(SAFE_BOUND(diffuseColor), lightBounded) * SAFE_FACTOR(lambertian * falloff)
        + SAFE_PAIR(SAFE_BOUND(specColor), lightBounded) * SAFE_FACTOR(specular * falloff),
        0.0, 65504.0);
//@ end
