// `squaring`: x squared k times, x^(2^k), exact arithmetic and no transcendental; only where
// the exponent s is 2^k, and HALFWAY_SPEC_SQUARINGS is that k (the host checks both).
float squarings(float x) {
    float p = x;
    for (int i = 0; i < HALFWAY_SPEC_SQUARINGS; i++) {
        p = p * p;
    }
    return p;
}
#define SPECULAR_POWER(x, s) squarings(x)
