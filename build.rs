//! Build script: the glslang shim, and nothing else.
//!
//! With the `glslang` feature on and the linked glslang being Debian's 12.0.0 (the `flavor`
//! metadata that `.cargo/config.toml`'s override of glslang-sys's build script carries, read
//! here as `DEP_GLSLANG_FLAVOR`), it compiles `src/front/glslang/shim.cpp`, the entry-point
//! setters 12.0.0's C interface lacks, and sets `cfg(halfway_glslang_shim)` so that the Rust
//! side calls them. Without the metadata (glslang-sys's own 16.x build, which has the real
//! setters) it compiles nothing. With the feature off (the default) it does nothing at all: a
//! build script that depends on halfway compiles no C++.

use std::env;

fn main() {
    println!("cargo:rerun-if-changed=build.rs");
    println!("cargo:rustc-check-cfg=cfg(halfway_glslang_shim)");
    if env::var_os("CARGO_FEATURE_GLSLANG").is_none() {
        return;
    }
    glslang();
}

#[cfg(feature = "glslang")]
fn glslang() {
    println!("cargo:rerun-if-changed=src/front/glslang/shim.cpp");
    println!("cargo:rerun-if-env-changed=DEP_GLSLANG_FLAVOR");
    println!("cargo:rerun-if-env-changed=DEP_GLSLANG_INCLUDE");
    let Ok(flavor) = env::var("DEP_GLSLANG_FLAVOR") else {
        // glslang-sys built its vendored glslang: its C interface is complete.
        println!("cargo:rustc-env=HALFWAY_GLSLANG_FLAVOR=");
        return;
    };
    let include = env::var("DEP_GLSLANG_INCLUDE").unwrap_or_else(|_| "/usr/include".to_owned());
    cc::Build::new()
        .cpp(true)
        .std("c++17")
        .include(&include)
        .file("src/front/glslang/shim.cpp")
        .warnings(true)
        // libstdc++ is linked by the override in .cargo/config.toml (statically, see there).
        .cpp_link_stdlib(None)
        .compile("halfway_glslang_shim");
    println!("cargo:rustc-cfg=halfway_glslang_shim");
    println!("cargo:rustc-env=HALFWAY_GLSLANG_FLAVOR={flavor}");
}

// `cc` is an optional build-dependency, present only with the feature.
#[cfg(not(feature = "glslang"))]
fn glslang() {}
