// `exp2`: the specular power x^s as exp2(s * log2(x)), what pow is usually lowered to.
#define SPECULAR_POWER(x, s) exp2((s) * log2(x))
