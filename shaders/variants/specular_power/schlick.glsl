// `schlick`: Schlick's rational approximation of x^s (Graphics Gems IV, 1994).
#define SPECULAR_POWER(x, s) ((x) / ((s) - (s) * (x) + (x)))
