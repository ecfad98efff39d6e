// `no_renorm`: the interpolated normal used as it arrives, shorter than 1 between the
// vertices; every other vector is normalised as in the canonical shader (normalize.glsl).
// The per-fragment program only: the Gouraud one normalises per vertex.
//@ in place of:
//@     vec3 normal = normalize(normalInterp);
//@ write:
    // The interpolated normal as it arrives.
    vec3 normal = normalInterp;
//@ end
