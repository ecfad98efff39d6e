// The canonical code (the default), undefined where GLSL says so: normalize(0), pow(0, s <= 0).
// The half vector and both highlights take the forms chosen above as they are.
#define HALF_UNIT(v) UNIT(v)
#define GUARDED_POWER(x, s) SPECULAR_POWER(x, s)
#define HIGHLIGHT(x, n, h, s) GUARDED_POWER(x, s)
