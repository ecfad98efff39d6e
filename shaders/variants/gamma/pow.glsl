// The linear colour gamma-encoded as the canonical shader does (`pow`, the default).
#define ENCODE_GAMMA(c) pow(c, vec3(1.0 / screenGamma))
