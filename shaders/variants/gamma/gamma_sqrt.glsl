// `gamma_sqrt`: gamma 2.0 as sqrt(c), in place of pow(c, 1/screenGamma).
#define ENCODE_GAMMA(c) sqrt(c)
