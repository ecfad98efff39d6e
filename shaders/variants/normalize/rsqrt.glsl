// `rsqrt`: v * inversesqrt(dot(v, v)) in place of normalize(v).
#define UNIT(v) ((v) * inversesqrt(dot(v, v)))
