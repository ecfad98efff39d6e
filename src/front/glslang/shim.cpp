// The two entry-point setters that glslang 12.0.0's C interface lacks (glslang 13 added
// `glslang_shader_set_entry_point` and `glslang_shader_set_source_entry_point`). Without them
// glslang compiles HLSL to an empty `main`, silently: the HLSL front end needs to be told which
// function is the entry point.
//
// Compiled by halfway's build.rs, only when the linked glslang is Debian's 12.0.0 (the
// `flavor` metadata in .cargo/config.toml), against Debian's /usr/include/glslang headers.
//
// Layout assumption, the one thing this file relies on beyond the public C++ API:
// glslang's C interface (glslang/CInterface/glslang_c_interface.cpp) defines
//     typedef struct glslang_shader_s { glslang::TShader* shader; std::string preprocessedGLSL; ... }
// i.e. the TShader* is the FIRST member, so a `glslang_shader_t*` points at a `TShader*`.
// That definition is private to the .cpp, so it is checked against the binary instead:
// Debian's libglslang.a disassembles `glslang_shader_set_preamble` as
//     mov (%rdi),%rax ; mov %rsi,0x50(%rax) ; ret
// (load the first member, store into TShader::preamble), and the 16.x sources glslang-sys
// vendors define the struct the same way.

#include <glslang/Public/ShaderLang.h>

namespace {
// The public prefix of glslang's private `glslang_shader_s`.
struct ShaderPrefix {
    glslang::TShader* shader;
};
} // namespace

extern "C" {

// The name the SPIR-V entry point gets (glslang's `-e`). TShader copies the string.
void halfway_glslang_shader_set_entry_point(void* shader, const char* name)
{
    static_cast<ShaderPrefix*>(shader)->shader->setEntryPoint(name);
}

// The HLSL function that is the entry point (glslang's `--source-entrypoint`). TShader copies
// the string into a std::string member.
void halfway_glslang_shader_set_source_entry_point(void* shader, const char* name)
{
    static_cast<ShaderPrefix*>(shader)->shader->setSourceEntryPoint(name);
}

} // extern "C"
