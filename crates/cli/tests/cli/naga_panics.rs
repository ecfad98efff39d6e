//! The inputs on which naga itself panicked, each fixed by a patch to the vendored naga
//! (`vendor/README.md`): they must now end as naga's own errors, never as a panic that
//! `halfway::guard::isolate` caught.

use halfway::FrontOptions;

use crate::robustness::{assert_stored_input, read, translate, Expected};
use crate::robustness::{ES300, HLSL, MSL, SPV, WGSL};
use crate::tools;

/// The two inputs on which naga's GLSL front end panicked (an index looked up in the wrong
/// arena, an `unwrap` on a layout error) are errors with spans in the vendored naga
/// (vendor/patches/naga/0002): located, for every target, with naga's own message and no
/// caught panic (`assert_stored_input` refuses one).
#[test]
fn former_naga_glsl_panics_are_located_errors() {
    let cases: &[(&str, Expected)] = &[
        (
            "contained_naga_index_oob.frag",
            Some(((4, 17), "Cannot access the type")),
        ),
        (
            "contained_naga_layout_unwrap.frag",
            Some(((1, 1), "Array type is too large: Size exceeds limit")),
        ),
    ];
    for &(name, expected) in cases {
        for target in [WGSL, SPV, MSL, ES300, HLSL] {
            assert_stored_input(name, target, expected);
        }
    }
}

/// naga's SPIR-V reader panicked on these mutants (`fuzz_spirv`, seeds 1, 5 and 7, then cut
/// down instruction by instruction): a block that a second conditional branch targets though
/// it merges nothing (a `debug_assert!`), an `OpFunctionCall` of an id that no `OpFunction`
/// defines, and an `OpSampledImage` whose sampler is loaded from an output variable (two
/// `unwrap`s). The vendored naga refuses each with an error that names the id or the global
/// (vendor/patches/naga/0003, 0004); a binary has no lines, so the error names the file, as
/// every error of naga's SPIR-V reader does.
#[test]
fn former_naga_spirv_panics_are_errors_naming_the_id() {
    let cases = [
        (
            "contained_naga_spv_branch_target_twice.spv",
            "invalid SPIR-V: unsupported control flow %81",
        ),
        (
            "contained_naga_spv_call_undefined.spv",
            "invalid SPIR-V: invalid id %4121",
        ),
        (
            "contained_naga_spv_sampler_from_output.spv",
            "invalid SPIR-V: invalid global var GlobalVariable(",
        ),
    ];
    for (name, message) in cases {
        let bytes = read(name);
        for target in [WGSL, SPV, MSL] {
            let errors = translate(name, &bytes, target, &FrontOptions::default())
                .expect_err("a module naga cannot read translated");
            let first = &errors.0[0];
            assert!(!tools::caught_panic(first), "{name}: {first:?}");
            assert!(first.message.starts_with(message), "{name}: {first:?}");
            assert_eq!(first.file, name, "{name}: {first:?}");
        }
    }
}
