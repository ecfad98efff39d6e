// Vectors brought to unit length as the canonical shader does (`normalize`, the default).
#define UNIT(v) normalize(v)
