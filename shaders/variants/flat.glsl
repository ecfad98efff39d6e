// The benchmark's floor (HALFWAY_FLAT): the same program, writing a constant colour.
//@ in place of:
//@     vec3 normal = normalize(normalInterp);
//@     ...
//@     gl_FragColor = vec4(colorGammaCorrected, 1.0);
//@ write:
    gl_FragColor = vec4(0.5, 0.25, 0.125, 1.0);
//@ end
