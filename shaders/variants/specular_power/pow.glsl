// The specular power x^s as the canonical shader computes it (`pow`, the default).
#define SPECULAR_POWER(x, s) pow(x, s)
