// `gamma_fit`: pow(c, 1/2.2) as a cubic in the fourth root of c: two sqrt and three
// multiply-adds in place of pow's log2 and exp2. The coefficients and the error bound (0.314
// of an 8-bit code over all of [0, 1]) are halfway::variant::gamma_fit's, which
// tests/core/gamma_fit.rs derives again. c is clamped to [0, 1] first: the UNORM attachment
// clamps the stored colour anyway, and the cubic holds on [0, 1] only. The host refuses a
// scene whose screenGamma is not 2.2.
vec3 gammaFit(vec3 c) {
    vec3 x = sqrt(sqrt(clamp(c, 0.0, 1.0)));
    return x * (0.05495555598947743 + x * (1.0978292012251072 + x * (-0.1540115826907699)));
}
#define ENCODE_GAMMA(c) gammaFit(c)
